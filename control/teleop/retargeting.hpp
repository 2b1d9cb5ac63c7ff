#pragma once
// Retargeting of the human motion onto the robot (Penco et al. 2018, in
// Ivaldi 2019's slides), joint space only, as the paper argues (limb ratios
// and the suit's drifting global frame make Cartesian retargeting fragile):
//
//  * joint mapping: a robot joint follows one Euler angle (pitch, roll or
//    yaw of human_skeleton.hpp's Y-X-Z reading) of one or several human
//    joints, summed; the robot torso follows the sum of the vertebra joints
//    (L5S1 + L4L3 + L1T12 + T9T8), the neck the sum of T1C7 + C1Head;
//  * variation from a starting posture: q_R = q_R,start + gain (theta_H -
//    theta_H,start), so the operator need not match the robot's pose at the
//    start; clamped inside the joint limits (margin) and rate-limited to the
//    joint's velocity limit;
//  * waist height: Delta base_R = alpha Delta base_H with alpha = h_base,R /
//    h_base,H, the ratio of the robot's base height to the human pelvis
//    height at the start ((8)-(11));
//  * CoM ground projection by normalised offset (Fig. 4): the human CoM's
//    offset from the middle of the feet, divided by half the feet distance
//    (lateral) and half the foot length (forward), times the robot's.
//
// Plain-data configuration; Update does no allocation and reads only
// finite data (the channel refused the rest).
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "control/teleop/human_skeleton.hpp"

namespace wbc::teleop {

inline constexpr int kMaxRobotJoints = 48;
inline constexpr int kMaxJointMap = 32;
inline constexpr int kMaxHumanJointsPerRobotJoint = 6;

/// The upper-body postural subtasks of the slides: headsub, torsosub, lArmsub, rArmsub.
enum class UpperBodyGroup : std::uint8_t { kHead, kTorso, kLeftArm, kRightArm };
inline constexpr int kNumUpperBodyGroups = 4;
const char* ToString(UpperBodyGroup group);

enum class EulerAxis : std::uint8_t { kPitch = 0, kRoll = 1, kYaw = 2 };

struct JointMapEntry {
  int robot_joint = -1;
  std::array<int, kMaxHumanJointsPerRobotJoint> human_joints{};
  int num_human_joints = 0;
  EulerAxis axis = EulerAxis::kPitch;
  double gain = 1.0;
  UpperBodyGroup group = UpperBodyGroup::kTorso;
};

struct RetargetConfig {
  int num_robot_joints = 0;
  std::array<double, kMaxRobotJoints> lower_rad{};
  std::array<double, kMaxRobotJoints> upper_rad{};
  std::array<double, kMaxRobotJoints> velocity_limit_rps{};
  double limit_margin_rad = 0.05;
  std::array<JointMapEntry, kMaxJointMap> map{};
  int num_map = 0;
  // CoM normalised offset.
  double human_half_foot_length_m = 0.13;
  double robot_half_sole_length_m = 0.12;
  // Waist height: the retargeted change is clamped to this band.
  double base_height_min_offset_m = -0.15;
  double base_height_max_offset_m = 0.02;
};

/// The robot at the start of teleoperation.
struct RobotStart {
  std::array<double, kMaxRobotJoints> posture_rad{};
  double base_height_m = 0.9;          ///< base (pelvis) height above the soles
  double half_sole_distance_m = 0.1;   ///< half the lateral distance of the sole centres
};

struct RetargetOutput {
  std::array<double, kMaxRobotJoints> posture_rad{};  ///< mapped joints retargeted, others from the start
  std::array<bool, kMaxRobotJoints> mapped{};
  /// Normalised CoM offset of the human: x by half the foot length, y by half the feet distance.
  Eigen::Vector2d com_offset_normalised = Eigen::Vector2d::Zero();
  /// The same offset on the robot, in the robot's feet frame (m).
  Eigen::Vector2d com_offset_m = Eigen::Vector2d::Zero();
  double base_height_offset_m = 0.0;
  Eigen::Vector3d base_rpy_change = Eigen::Vector3d::Zero();  ///< human pelvis roll, pitch, yaw since the start
  uint64_t clamped_to_limits = 0;  ///< joint values clamped this call
  uint64_t rate_limited = 0;       ///< joint values slowed this call
};

class Retargeter {
 public:
  /// False (with a reason) for a bad configuration: joint index out of
  /// range, no human joints in an entry, limits not ordered.
  bool Configure(const RetargetConfig& config, const char** error);
  /// Records the starting posture of both; Update may be called afterwards.
  void Start(const HumanMotionFrame& human, const RobotStart& robot);
  bool Started() const { return started_; }
  /// One sample; dt bounds the joint rate. Output keeps the last values when not started.
  void Update(const HumanMotionFrame& human, double dt, RetargetOutput& out);
  /// The human angle an entry reads (sum over its joints), for tests and logs.
  double HumanAngle(const HumanMotionFrame& human, int entry) const;
  const RetargetConfig& Config() const { return config_; }

 private:
  RetargetConfig config_{};
  RobotStart robot_start_{};
  std::array<double, kMaxJointMap> human_start_{};
  double human_pelvis_start_m_ = 0.0;
  Eigen::Quaterniond q_W_pelvis_start_ = Eigen::Quaterniond::Identity();
  std::array<double, kMaxRobotJoints> last_{};
  bool started_ = false;
};

}  // namespace wbc::teleop
