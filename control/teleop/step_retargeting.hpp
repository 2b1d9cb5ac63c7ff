#pragma once
// Footstep detection and retargeting (Penco et al., in Ivaldi 2019's
// slides, "Retargeting footsteps"): walking is detected when a human foot
// is lifted and has moved forward or backward over a threshold; one step
// is counted when that foot is back on the ground. The human foot's
// displacement over the step is mapped onto the robot's feasible range by
// the normalised offset (5)-(6):
//   o = (x_H - x_H,min) / (x_H,max - x_H,min),  x_R = o (x_R,max - x_R,min) + x_R,min
// (o clamped to [0, 1], the sign of the human step kept). The robot makes
// as many steps as the human, of the retargeted lengths, except the last
// one, which aligns the feet. The walk is not cut when the human stops: the
// steps are counted, and the robot's plan is built once the operator has
// stood still for settle_s (the walking controller takes a whole plan).
#include <array>
#include <cstdint>

#include "control/behaviour/footstep_plan.hpp"
#include "control/teleop/human_skeleton.hpp"

namespace wbc::teleop {

struct StepRetargetConfig {
  double lift_threshold_m = 0.025;         ///< foot this far above its ground height: lifted
  double land_threshold_m = 0.01;          ///< back within this: landed
  double activation_displacement_m = 0.04; ///< lifted and moved this far forward/back: walking
  double min_step_m = 0.04;                ///< a landing that moved less is no step
  double human_min_step_m = 0.1, human_max_step_m = 0.7;   ///< a human foot's displacement per step
  double robot_min_step_m = 0.05, robot_max_step_m = 0.30; ///< the robot's feasible range
  double settle_s = 1.0;                   ///< both feet down this long: the operator stopped
  behaviour::GaitTiming timing{};          ///< the robot steps' durations and apex
};

inline constexpr int kMaxRetargetedSteps = 32;

struct RetargetedStep {
  behaviour::Foot foot = behaviour::Foot::kLeft;
  double human_displacement_m = 0.0;  ///< along the human's forward axis at the start
  double robot_displacement_m = 0.0;
};

class StepRetargeter {
 public:
  void Configure(const StepRetargetConfig& config) { config_ = config; }
  /// The operator's feet in the N-pose give the ground heights and the forward axis.
  void Start(const HumanMotionFrame& human);
  void Update(const HumanMotionFrame& human);
  bool WalkingDetected() const { return walking_; }
  /// Steps counted and not yet handed to the walker.
  int StepsCounted() const { return consumed_ ? 0 : count_; }
  const RetargetedStep& Step(int i) const { return steps_[static_cast<std::size_t>(i)]; }
  /// Steps counted and the operator standing still for settle_s.
  bool WalkReady() const { return count_ > 0 && !consumed_ && still_s_ >= config_.settle_s; }
  /// The robot's plan, footholds in the frame of the middle of the robot's
  /// feet at the start of the walk (x forward), half_width_m the sole
  /// origins' lateral half distance. False when no step is ready.
  bool BuildPlan(double half_width_m, behaviour::FootstepPlan& plan) const;
  /// The plan went to the walker: the next steps start a new walk.
  void ConsumeWalk();
  double RetargetLength(double human_displacement_m) const;

 private:
  StepRetargetConfig config_{};
  std::array<double, 2> ground_z_{};
  std::array<bool, 2> lifted_{};
  std::array<double, 2> lift_x_{};
  std::array<double, 2> landed_from_x_{};
  std::array<int, 2> open_step_{-1, -1};  ///< the step each foot's last landing counted
  Eigen::Vector2d forward_ = Eigen::Vector2d::UnitX();
  std::array<RetargetedStep, kMaxRetargetedSteps> steps_{};
  int count_ = 0;
  bool walking_ = false;
  bool consumed_ = false;
  double still_s_ = 0.0;
  double last_time_s_ = 0.0;
  bool started_ = false;
};

}  // namespace wbc::teleop
