#include "control/teleop/retargeting.hpp"

#include <algorithm>
#include <cmath>

namespace wbc::teleop {

const char* ToString(UpperBodyGroup group) {
  switch (group) {
    case UpperBodyGroup::kHead: return "head";
    case UpperBodyGroup::kTorso: return "torso";
    case UpperBodyGroup::kLeftArm: return "left_arm";
    case UpperBodyGroup::kRightArm: return "right_arm";
  }
  return "unknown";
}

bool Retargeter::Configure(const RetargetConfig& config, const char** error) {
  const auto fail = [&](const char* why) {
    if (error != nullptr) *error = why;
    started_ = false;
    return false;
  };
  if (config.num_robot_joints <= 0 || config.num_robot_joints > kMaxRobotJoints) return fail("num_robot_joints out of range");
  if (config.num_map < 0 || config.num_map > kMaxJointMap) return fail("too many joint map entries");
  for (int j = 0; j < config.num_robot_joints; ++j) {
    if (!(config.lower_rad[j] < config.upper_rad[j]) || !(config.velocity_limit_rps[j] > 0.0)) {
      return fail("joint limits must satisfy lower < upper and velocity limit > 0");
    }
  }
  for (int e = 0; e < config.num_map; ++e) {
    const JointMapEntry& m = config.map[e];
    if (m.robot_joint < 0 || m.robot_joint >= config.num_robot_joints) return fail("joint map: robot joint out of range");
    if (m.num_human_joints < 1 || m.num_human_joints > kMaxHumanJointsPerRobotJoint) {
      return fail("joint map: an entry needs 1 to 6 human joints");
    }
    for (int h = 0; h < m.num_human_joints; ++h) {
      if (m.human_joints[h] < 0 || m.human_joints[h] >= kNumHumanJoints) return fail("joint map: human joint out of range");
    }
    if (!std::isfinite(m.gain)) return fail("joint map: gain not finite");
  }
  if (!(config.human_half_foot_length_m > 0.0) || !(config.robot_half_sole_length_m > 0.0)) {
    return fail("foot lengths must be positive");
  }
  config_ = config;
  started_ = false;
  return true;
}

double Retargeter::HumanAngle(const HumanMotionFrame& human, int entry) const {
  const JointMapEntry& m = config_.map[static_cast<std::size_t>(entry)];
  double sum = 0.0;
  for (int h = 0; h < m.num_human_joints; ++h) {
    sum += EulerYxz(human.q_parent_child[static_cast<std::size_t>(m.human_joints[h])])[static_cast<int>(m.axis)];
  }
  return sum;
}

void Retargeter::Start(const HumanMotionFrame& human, const RobotStart& robot) {
  robot_start_ = robot;
  for (int e = 0; e < config_.num_map; ++e) human_start_[e] = HumanAngle(human, e);
  human_pelvis_start_m_ = human.p_W_pelvis.z() - 0.5 * (human.p_W_left_foot.z() + human.p_W_right_foot.z());
  q_W_pelvis_start_ = human.q_W_pelvis;
  for (int j = 0; j < config_.num_robot_joints; ++j) last_[j] = robot.posture_rad[j];
  started_ = human_pelvis_start_m_ > 0.05;
}

void Retargeter::Update(const HumanMotionFrame& human, double dt, RetargetOutput& out) {
  out.clamped_to_limits = 0;
  out.rate_limited = 0;
  const int nj = config_.num_robot_joints;
  if (!started_) {
    for (int j = 0; j < nj; ++j) out.posture_rad[j] = last_[j];
    return;
  }
  std::array<double, kMaxRobotJoints> target{};
  for (int j = 0; j < nj; ++j) {
    target[j] = robot_start_.posture_rad[j];
    out.mapped[j] = false;
  }
  for (int e = 0; e < config_.num_map; ++e) {
    const JointMapEntry& m = config_.map[e];
    target[m.robot_joint] += m.gain * (HumanAngle(human, e) - human_start_[e]);
    out.mapped[m.robot_joint] = true;
  }
  for (int j = 0; j < nj; ++j) {
    const double lo = config_.lower_rad[j] + config_.limit_margin_rad;
    const double hi = config_.upper_rad[j] - config_.limit_margin_rad;
    double q = target[j];
    if (q < lo || q > hi) {
      q = std::clamp(q, lo, hi);
      ++out.clamped_to_limits;
    }
    const double step = config_.velocity_limit_rps[j] * dt;
    if (std::fabs(q - last_[j]) > step) {
      q = last_[j] + std::copysign(step, q - last_[j]);
      ++out.rate_limited;
    }
    last_[j] = q;
    out.posture_rad[j] = q;
  }
  // Waist height (8)-(11).
  const double robot_ratio = robot_start_.base_height_m / human_pelvis_start_m_;
  const double human_height =
      human.p_W_pelvis.z() - 0.5 * (human.p_W_left_foot.z() + human.p_W_right_foot.z());
  out.base_height_offset_m = std::clamp(robot_ratio * (human_height - human_pelvis_start_m_),
                                        config_.base_height_min_offset_m, config_.base_height_max_offset_m);
  // Base orientation change, as roll pitch yaw of q_start^-1 q.
  const Eigen::Matrix3d R = (q_W_pelvis_start_.conjugate() * human.q_W_pelvis).toRotationMatrix();
  out.base_rpy_change = {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                         std::atan2(R(1, 0), R(0, 0))};
  // CoM normalised offset (Fig. 4), in the human feet frame: y towards the left foot.
  const Eigen::Vector2d left = human.p_W_left_foot.head<2>(), right = human.p_W_right_foot.head<2>();
  const Eigen::Vector2d mid = 0.5 * (left + right);
  const Eigen::Vector2d across = left - right;
  const double half_distance = 0.5 * across.norm();
  if (half_distance > 0.02) {
    const Eigen::Vector2d y_axis = across / (2.0 * half_distance);
    const Eigen::Vector2d x_axis(y_axis.y(), -y_axis.x());
    const Eigen::Vector2d d = human.p_W_com.head<2>() - mid;
    out.com_offset_normalised = {d.dot(x_axis) / config_.human_half_foot_length_m, d.dot(y_axis) / half_distance};
    out.com_offset_m = {out.com_offset_normalised.x() * config_.robot_half_sole_length_m,
                        out.com_offset_normalised.y() * robot_start_.half_sole_distance_m};
  }
}

}  // namespace wbc::teleop
