#include "control/teleop/step_retargeting.hpp"

#include <algorithm>
#include <cmath>

namespace wbc::teleop {
namespace {
Eigen::Vector3d FootPosition(const HumanMotionFrame& h, int foot) {
  return foot == 0 ? h.p_W_left_foot : h.p_W_right_foot;
}
}  // namespace

void StepRetargeter::Start(const HumanMotionFrame& human) {
  for (int f = 0; f < 2; ++f) {
    ground_z_[f] = FootPosition(human, f).z();
    lifted_[f] = false;
    open_step_[f] = -1;
  }
  const Eigen::Vector2d across = (human.p_W_left_foot - human.p_W_right_foot).head<2>();
  if (across.norm() > 0.02) forward_ = Eigen::Vector2d(across.y(), -across.x()).normalized();
  count_ = 0;
  walking_ = false;
  consumed_ = false;
  still_s_ = 0.0;
  last_time_s_ = human.time_s;
  started_ = true;
}

double StepRetargeter::RetargetLength(double human_displacement_m) const {
  const double span_h = config_.human_max_step_m - config_.human_min_step_m;
  const double o = span_h > 0.0 ? std::clamp((std::fabs(human_displacement_m) - config_.human_min_step_m) / span_h, 0.0, 1.0)
                                 : 0.0;
  const double x_r = o * (config_.robot_max_step_m - config_.robot_min_step_m) + config_.robot_min_step_m;
  return std::copysign(x_r, human_displacement_m);
}

void StepRetargeter::Update(const HumanMotionFrame& human) {
  if (!started_) return;
  const double dt = std::max(0.0, human.time_s - last_time_s_);
  last_time_s_ = human.time_s;
  bool any_lifted = false;
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d p = FootPosition(human, f);
    const double along = p.head<2>().dot(forward_);
    if (!lifted_[f] && p.z() >= ground_z_[f] + config_.land_threshold_m) open_step_[f] = -1;
    if (!lifted_[f] && p.z() > ground_z_[f] + config_.lift_threshold_m) {
      lifted_[f] = true;  // lift_x_ is where it last stood (detection lags the lift-off)
      open_step_[f] = -1;
    } else if (lifted_[f] && p.z() < ground_z_[f] + config_.land_threshold_m) {
      lifted_[f] = false;
      const double moved = along - lift_x_[f];
      landed_from_x_[f] = lift_x_[f];
      if (std::fabs(moved) >= config_.min_step_m && walking_) {
        if (consumed_) {  // a new walk after the last plan went out
          count_ = 0;
          consumed_ = false;
        }
        if (count_ < kMaxRetargetedSteps) {
          RetargetedStep& s = steps_[static_cast<std::size_t>(count_++)];
          s.foot = f == 0 ? behaviour::Foot::kLeft : behaviour::Foot::kRight;
          s.human_displacement_m = moved;
          s.robot_displacement_m = RetargetLength(moved);
          open_step_[f] = count_ - 1;
        }
      }
    }
    if (!lifted_[f] && p.z() < ground_z_[f] + config_.land_threshold_m) {
      // On the ground: where the next lift-off starts from, and (detection
      // lags the touch-down too) the final displacement of the step it ended.
      lift_x_[f] = along;
      if (open_step_[f] >= 0 && !consumed_) {  // closed once the foot rises again
        RetargetedStep& s = steps_[static_cast<std::size_t>(open_step_[f])];
        s.human_displacement_m = along - landed_from_x_[f];
        s.robot_displacement_m = RetargetLength(s.human_displacement_m);
      }
    } else if (lifted_[f]) {
      any_lifted = true;
      if (std::fabs(along - lift_x_[f]) > config_.activation_displacement_m) walking_ = true;
    }
  }
  still_s_ = any_lifted ? 0.0 : still_s_ + dt;
  if (!any_lifted && still_s_ >= config_.settle_s && (count_ == 0 || consumed_)) walking_ = false;
}

bool StepRetargeter::BuildPlan(double half_width_m, behaviour::FootstepPlan& plan) const {
  if (count_ <= 0 || consumed_) return false;
  plan = behaviour::FootstepPlan{};
  plan.final_transfer_duration_s = config_.timing.final_transfer_duration_s;
  std::array<double, 2> foot_x{0.0, 0.0};
  for (int k = 0; k < count_; ++k) {
    const RetargetedStep& s = steps_[static_cast<std::size_t>(k)];
    const int f = behaviour::Index(s.foot);
    const bool last = k == count_ - 1;
    // The last step lands beside the other foot.
    foot_x[f] = last ? foot_x[1 - f] : foot_x[f] + s.robot_displacement_m;
    behaviour::Footstep step;
    step.swing_foot = s.foot;
    step.target.p_W = Eigen::Vector3d(foot_x[f], f == 0 ? half_width_m : -half_width_m, 0.0);
    step.transfer_duration_s = config_.timing.transfer_duration_s;
    step.swing_duration_s = config_.timing.swing_duration_s;
    step.swing_apex_m = config_.timing.swing_apex_m;
    // The walker wants alternating feet: a foot stepping twice in a row
    // (the operator shuffled) is preceded by an in-place step of the other.
    if (plan.num_steps > 0 && plan[plan.num_steps - 1].swing_foot == s.foot) {
      behaviour::Footstep fill = plan[plan.num_steps - 1];
      fill.swing_foot = behaviour::Other(s.foot);
      fill.target.p_W = Eigen::Vector3d(foot_x[1 - f], f == 0 ? -half_width_m : half_width_m, 0.0);
      if (!plan.Push(fill)) return false;
    }
    if (!plan.Push(step)) return false;
  }
  return true;
}

void StepRetargeter::ConsumeWalk() { consumed_ = true; }

}  // namespace wbc::teleop
