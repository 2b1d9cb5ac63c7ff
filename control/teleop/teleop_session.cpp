#include "control/teleop/teleop_session.hpp"

#include <algorithm>
#include <cmath>

namespace wbc::teleop {

TeleopSession::TeleopSession(const TeleopSessionConfig& config, const uint8_t* key, std::size_t key_size)
    : config_(config), channel_(config.channel, key, key_size) {
  if (!retargeter_.Configure(config.retarget, &config_error_) && config_error_ == nullptr) {
    config_error_ = "bad retargeting configuration";
  }
  steps_.Configure(config.steps);
  zmp_.Configure(config.zmp);
}

bool TeleopSession::ConfigOk(const char** error) const {
  if (error != nullptr) *error = config_error_;
  return config_error_ == nullptr;
}

void TeleopSession::Begin(const RobotStart& robot) {
  robot_ = robot;
  for (int j = 0; j < config_.retarget.num_robot_joints; ++j) {
    last_.posture_rad[static_cast<std::size_t>(j)] = robot.posture_rad[static_cast<std::size_t>(j)];
  }
  need_restart_ = true;
}

void TeleopSession::Restart(const RobotFeedback& robot) {
  RobotStart start = robot_;
  // Restart from what the robot is commanded now, so nothing jumps.
  for (int j = 0; j < config_.retarget.num_robot_joints; ++j) start.posture_rad[j] = last_.posture_rad[j];
  retargeter_.Start(channel_.Latest(), start);
  steps_.Start(channel_.Latest());
  if (!anchored_) {
    anchor_mid_ = robot.p_W_mid_soles;
    anchor_yaw_ = robot.feet_yaw_rad;
    anchored_ = true;
  }
  zmp_.Reset(anchor_mid_ + last_.com_offset_W);
  need_restart_ = false;
  ++stats_.restarts;
}

void TeleopSession::Tick(double now_s, double dt, const RobotFeedback& robot, TeleopCommand& out) {
  ++stats_.ticks;
  channel_.Update(now_s);
  const bool fresh = channel_.Fresh() && channel_.HasFrame() && config_error_ == nullptr;
  TeleopStateInputs in;
  in.stream_fresh = fresh;
  in.walker = robot.walker;
  in.swing_progress = robot.swing_progress;
  const TeleopState state = machine_.Tick(in);
  out = last_;
  out.state = state;
  out.state_changed = machine_.Changed();
  out.holding = machine_.Holding();
  out.streaming = false;
  out.walk_ready = false;
  const int nj = config_.retarget.num_robot_joints;
  if (state == TeleopState::kIdle) {
    last_ = out;
    return;
  }
  // Standing again after a walk: the CoM command's frame is the new feet.
  if (anchored_ && robot.walker == WalkerPhase::kStanding && walked_) {
    anchored_ = false;
    walked_ = false;
  }
  if (!anchored_ && robot.walker == WalkerPhase::kStanding && retargeter_.Started()) {
    anchor_mid_ = robot.p_W_mid_soles;
    anchor_yaw_ = robot.feet_yaw_rad;
    anchored_ = true;
    zmp_.Reset(anchor_mid_);
  }
  if (fresh) {
    if (need_restart_ || !retargeter_.Started()) Restart(robot);
    was_holding_ = false;
    hold_alpha_ = 0.0;
    const HumanMotionFrame& frame = channel_.Latest();
    retargeter_.Update(frame, dt, retarget_);
    steps_.Update(frame);
    stats_.joint_clamps += retarget_.clamped_to_limits;
    stats_.joint_rate_limits += retarget_.rate_limited;
    ++stats_.streaming_ticks;
    out.streaming = true;
    for (int j = 0; j < nj; ++j) {
      out.posture_rad[j] = retarget_.posture_rad[j];
      out.mapped[j] = retarget_.mapped[j];
    }
    out.base_height_offset_m = retarget_.base_height_offset_m;
    const double c = std::cos(anchor_yaw_), s = std::sin(anchor_yaw_);
    const Eigen::Vector2d offset_W(c * retarget_.com_offset_m.x() - s * retarget_.com_offset_m.y(),
                                   s * retarget_.com_offset_m.x() + c * retarget_.com_offset_m.y());
    // While the operator walks (and until the robot has walked the counted
    // steps) the CoM stays between the feet, as the slides' double support.
    out.com_desired_W = steps_.WalkingDetected() || steps_.StepsCounted() > 0 ? anchor_mid_ : anchor_mid_ + offset_W;
  } else {
    // Stale: blend to the safe posture, the CoM back between the feet.
    if (!was_holding_) {
      was_holding_ = true;
      hold_alpha_ = 0.0;
      held_posture_ = last_.posture_rad;
      held_offset_ = last_.com_offset_W;
      held_height_ = last_.base_height_offset_m;
      need_restart_ = true;
    }
    hold_alpha_ = std::min(1.0, hold_alpha_ + (config_.hold_blend_s > 0.0 ? dt / config_.hold_blend_s : 1.0));
    for (int j = 0; j < nj; ++j) {
      out.posture_rad[j] = (1.0 - hold_alpha_) * held_posture_[j] + hold_alpha_ * robot_.posture_rad[j];
    }
    out.base_height_offset_m = (1.0 - hold_alpha_) * held_height_;
    out.com_desired_W = anchor_mid_ + (1.0 - hold_alpha_) * held_offset_;
  }
  // The walker owns the CoM and the feet while it walks.
  if (robot.walker == WalkerPhase::kStanding) {
    SupportPolygon polygon;
    const bool have_polygon = BuildSupportPolygon(robot.support_points.data(), robot.num_support_points, polygon);
    if (!have_polygon) ++stats_.support_polygon_failures;
    Eigen::Vector2d p_cmd = out.com_desired_W;
    if (have_polygon && zmp_.Update(out.com_desired_W, polygon, dt, robot.com_height_m, out.zmp) &&
        config_.zmp_correction) {
      p_cmd = out.zmp.p_com;
    } else if (config_.zmp_correction) {
      p_cmd = anchor_mid_ + last_.com_offset_W;  // no correction possible: hold the last command
    }
    out.com_offset_W = p_cmd - anchor_mid_;
  } else {
    // Walking: the walker owns the CoM; the next standing re-anchors.
    walked_ = true;
    out.com_offset_W.setZero();
  }
  if (fresh && steps_.WalkReady() && robot.walker == WalkerPhase::kStanding) out.walk_ready = true;
  last_ = out;
}

bool TeleopSession::TakeWalkPlan(double half_width_m, behaviour::FootstepPlan& plan) {
  if (!steps_.WalkReady() || !steps_.BuildPlan(half_width_m, plan)) return false;
  steps_.ConsumeWalk();
  ++stats_.walks_planned;
  stats_.steps_planned += static_cast<uint64_t>(plan.num_steps);
  return true;
}

}  // namespace wbc::teleop
