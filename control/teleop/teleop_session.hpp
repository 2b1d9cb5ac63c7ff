#pragma once
// One teleoperation session on the robot side: the channel's accepted
// frames -> retargeting -> ZMP correction of the commanded CoM -> the state
// machine and its task set -> the references the whole-body pipeline takes
// (posture, CoM offset from the middle of the feet, waist height) and, once
// the operator's steps are counted, a footstep plan for the walker.
//
// Safety: until the first valid frame, and in idle, the robot keeps its
// start posture. When the stream goes stale the command blends from the
// last retargeted values to the safe posture (the start posture, CoM
// between the feet, nominal height) over hold_blend_s, and stays there;
// when the stream comes back the retargeting restarts from the operator's
// pose then (no jump). Bad messages never reach this class's output: only
// the channel's accepted frames are read. Tick does not allocate.
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "control/behaviour/footstep_plan.hpp"
#include "control/teleop/channel.hpp"
#include "control/teleop/retargeting.hpp"
#include "control/teleop/step_retargeting.hpp"
#include "control/teleop/teleop_state_machine.hpp"
#include "control/teleop/zmp_correction.hpp"

namespace wbc::teleop {

struct TeleopSessionConfig {
  ChannelConfig channel{};
  RetargetConfig retarget{};
  StepRetargetConfig steps{};
  ZmpCorrectionConfig zmp{};
  bool zmp_correction = true;   ///< off: the retargeted CoM goes to the robot as it is
  TeleopTaskSets task_sets{};
  double hold_blend_s = 1.0;
};

/// The robot's side of each tick.
struct RobotFeedback {
  std::array<Eigen::Vector2d, kMaxPolygonPoints> support_points{};  ///< contact corners in W (xy)
  int num_support_points = 0;
  Eigen::Vector2d p_W_mid_soles = Eigen::Vector2d::Zero();
  double feet_yaw_rad = 0.0;
  double com_height_m = 0.0;   ///< above the soles; 0: unknown
  WalkerPhase walker = WalkerPhase::kStanding;
  double swing_progress = 0.0;
};

struct TeleopCommand {
  TeleopState state = TeleopState::kIdle;
  bool state_changed = false;
  bool holding = false;
  bool streaming = false;  ///< posture and CoM come from the operator this tick
  std::array<double, kMaxRobotJoints> posture_rad{};
  std::array<bool, kMaxRobotJoints> mapped{};
  Eigen::Vector2d com_offset_W = Eigen::Vector2d::Zero();   ///< from the middle of the soles
  Eigen::Vector2d com_desired_W = Eigen::Vector2d::Zero();  ///< retargeted, before the correction
  double base_height_offset_m = 0.0;
  ZmpCorrectionOutput zmp{};
  bool walk_ready = false;  ///< TakeWalkPlan has a plan
};

struct TeleopSessionStatistics {
  uint64_t ticks = 0;
  uint64_t streaming_ticks = 0;
  uint64_t joint_clamps = 0;
  uint64_t joint_rate_limits = 0;
  uint64_t restarts = 0;      ///< retargeting (re)started from the operator's pose
  uint64_t walks_planned = 0;
  uint64_t steps_planned = 0;
  uint64_t support_polygon_failures = 0;
};

class TeleopSession {
 public:
  TeleopSession(const TeleopSessionConfig& config, const uint8_t* key, std::size_t key_size);
  /// False with a reason when the retargeting configuration is refused.
  bool ConfigOk(const char** error) const;
  /// The robot's start (and safe) posture and geometry.
  void Begin(const RobotStart& robot);

  Verdict Receive(const uint8_t* bytes, std::size_t size, double now_s) { return channel_.Receive(bytes, size, now_s); }
  void Tick(double now_s, double dt, const RobotFeedback& robot, TeleopCommand& out);
  /// The retargeted steps as a plan (frame of the middle of the feet); marks them consumed.
  bool TakeWalkPlan(double half_width_m, behaviour::FootstepPlan& plan);

  const TeleopChannel& Channel() const { return channel_; }
  const TeleopStateMachine& StateMachine() const { return machine_; }
  const ZmpCorrection& Zmp() const { return zmp_; }
  const StepRetargeter& Steps() const { return steps_; }
  const TeleopSessionStatistics& Statistics() const { return stats_; }
  const TeleopSessionConfig& Config() const { return config_; }
  const TaskSet& CurrentTaskSet() const { return config_.task_sets.For(machine_.State()); }

 private:
  void Restart(const RobotFeedback& robot);

  TeleopSessionConfig config_;
  TeleopChannel channel_;
  Retargeter retargeter_;
  const char* config_error_ = nullptr;
  StepRetargeter steps_;
  ZmpCorrection zmp_;
  TeleopStateMachine machine_;
  RobotStart robot_{};
  RetargetOutput retarget_{};
  std::array<double, kMaxRobotJoints> held_posture_{};
  Eigen::Vector2d held_offset_ = Eigen::Vector2d::Zero();
  /// The middle of the feet and their heading, taken when standing starts:
  /// the frame of the CoM command (the measured feet carry estimator noise,
  /// which the LIPM's second difference would amplify into the ZMP).
  Eigen::Vector2d anchor_mid_ = Eigen::Vector2d::Zero();
  double anchor_yaw_ = 0.0;
  bool anchored_ = false;
  bool walked_ = false;
  double held_height_ = 0.0;
  double hold_alpha_ = 0.0;
  bool was_holding_ = false;
  bool need_restart_ = true;
  TeleopCommand last_{};
  TeleopSessionStatistics stats_{};
};

}  // namespace wbc::teleop
