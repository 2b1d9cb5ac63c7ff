#pragma once
// Host-only: reads a ControllerConfig from YAML (yaml-cpp), resolving frame,
// joint and contact names against the generated model's tables. The firmware
// never parses YAML: it receives the plain ControllerConfig.
//
// Schema (boards/default_robot/controller.yaml is the reference; every key
// but the names is optional and defaults to ControllerConfig's values):
//   controller:
//     formulation: full | reduced          # Feng [q̈, τ, F] or Hopkins [q̈, ρ]
//     priorities: weighted | strict
//     strict_mode: equality | slack
//     slack_tolerance, dt, position_limit_horizon, torque_limit_scale,
//     velocity_limit_scale, safe_decay, joint_limit_soft_weight: numbers
//     position_limits, velocity_limits, torque_limits, relax_joint_limits,
//     warm_start: booleans
//     max_qp_iterations: integer
//     contacts:
//       - name: l_sole
//         frame: l_sole                    # a frame of the model
//         model: surface | points | pyramid
//         corners: [[x, y, z], ...]        # 1..4; default: the model's contact points of the frame
//         friction: 0.7
//         cop_margin: 0.01                  # m inside the corners' rectangle (surface model)
//         normal_force: [min, max]          # N
//         ramp_time: 0.1                    # s
//         hard_no_acceleration: true
//         no_acceleration_weight: 1000
//         active: true
//     tasks:
//       - name: com
//         type: frame_pose | frame_position | frame_orientation | com | linear_momentum_rate |
//               angular_momentum_rate | posture | cop | weight_distribution |
//               contact_no_acceleration | regularize_acceleration | regularize_torque |
//               regularize_force | torque_change |
//               wrench_change | friction_use
//         weight: 1.0
//         level: 0
//         enabled: true
//         frame: r_palm                     # frame tasks
//         contact: l_sole                   # cop, contact_no_acceleration, weight_distribution (a)
//         contact_b: r_sole                 # weight_distribution (b)
//         axes: [x, y, z, rx, ry, rz]        # rows kept (default all)
//         free_axis: [0, 0, 1]              # frame_orientation: free rotation axis in the desired frame
//         kp: 50 | [6 numbers]
//         kd: 14 | [6 numbers]
//         joint_gain_scale: {joint_name: scale, ...}   # posture
//         joint_weight: {joint_name: weight, ...}      # posture
// Errors name the file, the key path and the problem, e.g.
//   "controller.yaml: controller.tasks[2].frame: unknown frame 'r_plam'".
#include <array>
#include <string>
#include <vector>

#include "control/wbc/controller_config.hpp"

namespace wbc::whole_body {

/// The model's names, as the loader needs them.
struct ModelNames {
  std::vector<std::string> frames;  ///< index = frame index
  std::vector<std::string> joints;  ///< index = joint index
  struct Point {
    int frame;
    std::array<double, 3> p_FC;
  };
  std::vector<Point> contact_points;
};

template <class Model>
ModelNames ModelNamesOf() {
  ModelNames n;
  for (const auto& f : Model::kFrames) n.frames.emplace_back(f.name);
  for (const auto& j : Model::kJoints) n.joints.emplace_back(j.name);
  for (const auto& c : Model::kContactPoints) n.contact_points.push_back({c.frame, {c.p_FC[0], c.p_FC[1], c.p_FC[2]}});
  return n;
}

/// Parses and validates; false with `error` ("file: key: problem") on failure.
bool LoadControllerConfig(const std::string& path, const ModelNames& names, ControllerConfig& config,
                          std::string& error);
bool ParseControllerConfig(const std::string& yaml_text, const std::string& file_label, const ModelNames& names,
                           ControllerConfig& config, std::string& error);

}  // namespace wbc::whole_body
