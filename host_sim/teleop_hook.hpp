#pragma once
// Teleoperation in the simulator (control/teleop, docs/teleoperation.md):
// wraps the whole-body controller the factory builds in a decorator that,
// every central cycle and before the pipeline computes, feeds the operator's
// stream into a TeleopSession (recorded: the motion file's samples become
// authenticated messages at their recorded times, the same path a live
// stream takes; live: datagrams from a UDP port), ticks it with the robot's
// feet and CoM, and hands its references to the controller (posture, CoM
// offset, CoM height, task sets, footstep plans). The controller's other
// hooks (keyframes, trace, statistics) are forwarded to the inner
// controller; summary.json gets a "teleop" object (channel counters,
// tracking errors, ZMP statistics, states, steps).
#include <string>

#include "host_sim/simulation.hpp"

namespace wbc::sim {

struct TeleopRunOptions {
  std::string motion_file;       ///< recorded motion (empty with listen_port)
  int listen_port = 0;           ///< > 0: a live stream on 127.0.0.1:port (the run is paced to the wall clock)
  std::string key = "wbc-teleop-demo-key";
  std::string config_file;       ///< teleop_controller.yaml
  int zmp_correction = -1;       ///< -1: the file's; 0 off, 1 on
  bool inject_bad_input = false; ///< recorded: also wrong key, replay, out-of-range, NaN, oversized messages
  double stop_at_s = -1.0;       ///< recorded: the stream stops here ...
  double stop_for_s = 0.0;       ///< ... for this long (the robot must hold)
  double start_delay_s = 1.0;    ///< the stream starts after the robot has settled
};

/// Needs options.controller_factory of UseWholeBodyController; throws
/// std::runtime_error (naming the file) on a bad motion or config file.
void UseTeleop(SimulationOptions& options, const TeleopRunOptions& teleop);

}  // namespace wbc::sim
