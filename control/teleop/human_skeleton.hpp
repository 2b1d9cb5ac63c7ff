#pragma once
// The human side of teleoperation: a motion-capture skeleton with the 22
// spherical joints of Xsens MVN's 23-segment model (Ivaldi 2019 slides,
// Penco et al. 2018: the operator wears an Xsens MVN suit), the pelvis pose,
// the feet and the whole-body CoM, all in the capture's world frame W
// (x forward, y left, z up, like the robot's).
//
// A joint's rotation is the child segment's orientation in its parent's
// frame. Angles are read from it as the Y-X-Z Euler sequence
// R = Ry(pitch) Rx(roll) Rz(yaw), the order of the robot's shoulder chain
// (pitch, roll, yaw), so a single-axis joint reads back exactly and a
// shoulder's three angles read back as long as |roll| < pi/2.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace wbc::teleop {

enum class HumanJoint : int {
  kL5S1, kL4L3, kL1T12, kT9T8, kT1C7, kC1Head,
  kRightT4Shoulder, kRightShoulder, kRightElbow, kRightWrist,
  kLeftT4Shoulder, kLeftShoulder, kLeftElbow, kLeftWrist,
  kRightHip, kRightKnee, kRightAnkle, kRightBallFoot,
  kLeftHip, kLeftKnee, kLeftAnkle, kLeftBallFoot,
};
inline constexpr int kNumHumanJoints = 22;

inline constexpr std::array<const char*, kNumHumanJoints> kHumanJointNames = {
    "jL5S1", "jL4L3", "jL1T12", "jT9T8", "jT1C7", "jC1Head",
    "jRightT4Shoulder", "jRightShoulder", "jRightElbow", "jRightWrist",
    "jLeftT4Shoulder", "jLeftShoulder", "jLeftElbow", "jLeftWrist",
    "jRightHip", "jRightKnee", "jRightAnkle", "jRightBallFoot",
    "jLeftHip", "jLeftKnee", "jLeftAnkle", "jLeftBallFoot"};

constexpr int Index(HumanJoint j) { return static_cast<int>(j); }

/// One sample of the human motion stream.
struct HumanMotionFrame {
  double time_s = 0.0;  ///< sender's sample time
  std::array<Eigen::Quaterniond, kNumHumanJoints> q_parent_child{};
  Eigen::Quaterniond q_W_pelvis = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_W_pelvis = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_left_foot = Eigen::Vector3d::Zero();   ///< ankle point above the sole
  Eigen::Vector3d p_W_right_foot = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_com = Eigen::Vector3d::Zero();

  HumanMotionFrame() {
    for (auto& q : q_parent_child) q = Eigen::Quaterniond::Identity();
  }
};

/// (pitch about y, roll about x, yaw about z) with R = Ry Rx Rz.
inline Eigen::Vector3d EulerYxz(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const double s_roll = std::fmax(-1.0, std::fmin(1.0, -R(1, 2)));
  return {std::atan2(R(0, 2), R(2, 2)), std::asin(s_roll), std::atan2(R(1, 0), R(1, 1))};
}

inline Eigen::Quaterniond QuaternionFromEulerYxz(double pitch, double roll, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

}  // namespace wbc::teleop
