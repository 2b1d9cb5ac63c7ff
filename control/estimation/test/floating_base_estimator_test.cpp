// The floating-base estimator (Hopkins et al. 2015, V) on the default robot.
// Ground truth: a trajectory in which the left sole stays fixed in the world
// while the joints move; the base pose follows from the model's forward
// kinematics (X_WB = X_WF X_BF(q)^-1), velocities and the IMU's specific
// force from finite differences of the exact poses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "control/estimation/default_robot_estimator.hpp"
#include "control/estimation/hal_imu.hpp"
#include "control/math/so3.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::estimation {
namespace {

using Model = wbc::robots::default_robot::Model;
using Estimator = DefaultRobotEstimator;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
constexpr double kDt = 0.002;
constexpr int kImuFrame = Model::kFrame_imu;

Estimator::JointVector JointsAt(double t) {
  Estimator::JointVector q = Estimator::JointVector::Zero();
  // A squat-and-sway on the left leg, arms and waist swinging.
  q(2) = -0.4 + 0.15 * std::sin(2.0 * t);          // l_hip_pitch
  q(3) = 0.8 - 0.25 * std::sin(2.0 * t + 0.3);     // l_knee_pitch
  q(4) = -0.4 + 0.1 * std::sin(2.0 * t + 0.6);     // l_ankle_pitch
  q(1) = 0.05 * std::sin(1.3 * t);                 // l_hip_roll
  q(5) = -0.05 * std::sin(1.3 * t);                // l_ankle_roll
  q(0) = 0.1 * std::sin(0.7 * t);                  // l_hip_yaw
  q(8) = -0.3 + 0.3 * std::sin(1.7 * t);           // r_hip_pitch (swing leg)
  q(9) = 0.6 + 0.3 * std::sin(1.7 * t + 1.0);      // r_knee_pitch
  q(12) = 0.2 * std::sin(1.1 * t);                 // waist_yaw
  q(16) = 0.5 * std::sin(2.5 * t);                 // l_shoulder_pitch
  q(23) = -0.5 * std::sin(2.5 * t);                // r_shoulder_pitch
  return q;
}

Estimator::JointVector JointRatesAt(double t) {
  const double h = 1e-6;
  return (JointsAt(t + h) - JointsAt(t - h)) / (2 * h);
}

/// Base pose with the left sole held at p = (0, 0.1, 0), R = Rz(0.3).
void BasePoseAt(double t, Mat3& R_WB, Vec3& p_WB) {
  Estimator::Config q = Estimator::Config::Zero();
  q(6) = 1.0;
  q.tail<Model::kNumJoints>() = JointsAt(t);
  wbc::model::Data<Model, double> data;
  wbc::model::ForwardKinematics(data, q);
  Mat3 R_BF;
  Vec3 p_BF;
  wbc::model::FramePose(data, Model::kFrame_l_sole, R_BF, p_BF);
  const Mat3 R_WF = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 p_WF(0.0, 0.1, 0.0);
  R_WB = R_WF * R_BF.transpose();
  p_WB = p_WF - R_WB * p_BF;
}

struct Truth {
  Mat3 R_WB;
  Vec3 p_WB, v_WB, w_B;
  Estimator::JointVector q, qd;
  ImuMeasurement imu;
};

Truth TruthAt(double t) {
  Truth s;
  BasePoseAt(t, s.R_WB, s.p_WB);
  const double h = 1e-5;
  Mat3 Rp, Rm;
  Vec3 pp, pm;
  BasePoseAt(t + h, Rp, pp);
  BasePoseAt(t - h, Rm, pm);
  s.v_WB = (pp - pm) / (2 * h);
  s.w_B = s.R_WB.transpose() * (math::Log<double>(Rp * Rm.transpose()) / (2 * h));
  s.q = JointsAt(t);
  s.qd = JointRatesAt(t);
  // IMU on the base: its own point's acceleration by a second difference.
  const wbc::model::FrameData& f = Model::kFrames[kImuFrame];
  const Mat3 R_BI = wbc::model::detail::Mat<double>(f.R_BF);
  const Vec3 p_BI = wbc::model::detail::Vec<double>(f.p_BF);
  const double H = 1e-4;
  auto p_WI = [&](double tt) {
    Mat3 R;
    Vec3 p;
    BasePoseAt(tt, R, p);
    return Vec3(p + R * p_BI);
  };
  const Vec3 a_WI = (p_WI(t + H) - 2 * p_WI(t) + p_WI(t - H)) / (H * H);
  const Mat3 R_WI = s.R_WB * R_BI;
  s.imu.specific_force_I = R_WI.transpose() * (a_WI - Vec3(0, 0, -wbc::model::kStandardGravity));
  s.imu.angular_velocity_I = R_BI.transpose() * s.w_B;
  const Eigen::Quaterniond quat(R_WI);
  s.imu.orientation_WI_xyzw = Eigen::Vector4d(quat.x(), quat.y(), quat.z(), quat.w());
  s.imu.valid = true;
  return s;
}

Estimator::Options DefaultOptions() {
  Estimator::Options o;
  o.dt = kDt;
  o.imu_frame = kImuFrame;
  return o;
}

struct Errors {
  double position = 0, velocity = 0, orientation = 0, angular_velocity = 0;
};

Errors RunTrajectory(double seconds, std::mt19937* rng, double noise_scale) {
  Estimator est(DefaultOptions());
  EXPECT_TRUE(est.configured());
  const int left = est.AddContactFrame(Model::kFrame_l_sole);
  est.AddContactFrame(Model::kFrame_r_sole);
  const Truth s0 = TruthAt(0.0);
  EXPECT_TRUE(est.Initialize(s0.p_WB, s0.imu, s0.q, s0.v_WB));
  Estimator::ContactInput contacts;
  contacts.in_contact[static_cast<std::size_t>(left)] = true;  // right foot swings
  std::normal_distribution<double> normal(0.0, 1.0);
  auto noise = [&](int n) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    if (rng) {
      for (int i = 0; i < n; ++i) e(i) = noise_scale * normal(*rng);
    }
    return e;
  };
  Errors worst;
  const int ticks = static_cast<int>(seconds / kDt);
  for (int k = 1; k <= ticks; ++k) {
    Truth s = TruthAt(k * kDt);
    ImuMeasurement imu = s.imu;
    imu.angular_velocity_I += 0.01 * noise(3);  // rad/s
    imu.specific_force_I += 0.2 * noise(3);     // m/s^2
    const Vec3 tilt = 0.003 * noise(3);          // rad, the AHRS's own error
    const Mat3 R_WI_noisy = math::Exp<double>(tilt) *
                            Eigen::Quaterniond(imu.orientation_WI_xyzw(3), imu.orientation_WI_xyzw(0),
                                               imu.orientation_WI_xyzw(1), imu.orientation_WI_xyzw(2))
                                .toRotationMatrix();
    const Eigen::Quaterniond qn(R_WI_noisy);
    imu.orientation_WI_xyzw = Eigen::Vector4d(qn.x(), qn.y(), qn.z(), qn.w());
    const Estimator::JointVector qj = s.q + 2e-4 * noise(Model::kNumJoints);
    const Estimator::JointVector qdj = s.qd + 0.01 * noise(Model::kNumJoints);
    EXPECT_EQ(est.Update(imu, qj, qdj, contacts), EstimatorStatus::kOk);
    const Estimator::Config q = est.q();
    const Estimator::Tangent v = est.v();
    EXPECT_TRUE(q.allFinite() && v.allFinite());
    const Mat3 R_est = Eigen::Quaterniond(q(6), q(3), q(4), q(5)).toRotationMatrix();
    worst.position = std::max(worst.position, (q.head<3>() - s.p_WB).norm());
    worst.orientation = std::max(worst.orientation, math::Log<double>(R_est * s.R_WB.transpose()).norm());
    // v in the base frame (codegen/CONVENTIONS.md).
    worst.velocity = std::max(worst.velocity, (v.head<3>() - s.R_WB.transpose() * s.v_WB).norm());
    worst.angular_velocity = std::max(worst.angular_velocity, (v.segment<3>(3) - s.w_B).norm());
  }
  std::printf("worst errors over %.1f s (noise x%.1f): position %.3g m, orientation %.3g rad, "
              "velocity %.3g m/s, angular velocity %.3g rad/s\n",
              seconds, noise_scale, worst.position, worst.orientation, worst.velocity, worst.angular_velocity);
  return worst;
}

TEST(estimation_floating_base, RecoversPoseAndVelocityFromExactData) {
  const Errors e = RunTrajectory(3.0, nullptr, 0.0);
  // Measured: 1e-6 m and 1e-5 m/s, from the one-tick lag of the angular
  // acceleration (backward difference of the gyro) in the lever-arm term and
  // the finite differences of the ground truth; orientation and rate are exact.
  EXPECT_LT(e.position, 3e-6);
  EXPECT_LT(e.orientation, 1e-9);
  EXPECT_LT(e.velocity, 3e-5);
  EXPECT_LT(e.angular_velocity, 1e-8);
}

TEST(estimation_floating_base, BoundedErrorWithNoise) {
  std::mt19937 rng(7);
  const Errors e = RunTrajectory(3.0, &rng, 1.0);
  // Noise: gyro 0.01 rad/s, accelerometer 0.2 m/s^2, AHRS 3 mrad, encoders
  // 0.2 mrad, joint rates 0.01 rad/s (1 sigma).
  EXPECT_LT(e.position, 5e-3);
  EXPECT_LT(e.orientation, 0.02);
  EXPECT_LT(e.velocity, 0.05);
  EXPECT_LT(e.angular_velocity, 0.06);
  EXPECT_GT(e.position, 0.0);
}

/// Standing still on both feet at the squat pose of t = 0 (joints frozen).
struct Standing {
  Estimator est{DefaultOptions()};
  int left = -1, right = -1;
  ImuMeasurement imu;
  Estimator::JointVector q;
  Vec3 p_WB;
};

void SetUpStanding(Standing& st) {
  Estimator::Config q = Estimator::Config::Zero();
  q(6) = 1.0;
  wbc::model::Data<Model, double> data;
  wbc::model::ForwardKinematics(data, q);
  Mat3 R;
  Vec3 p;
  wbc::model::FramePose(data, Model::kFrame_l_sole, R, p);
  st.p_WB = Vec3(0, 0, -p.z());
  st.q = Estimator::JointVector::Zero();
  st.imu.valid = true;
  st.imu.specific_force_I = Vec3(0, 0, wbc::model::kStandardGravity);
  st.left = st.est.AddContactFrame(Model::kFrame_l_sole);
  st.right = st.est.AddContactFrame(Model::kFrame_r_sole);
  ASSERT_TRUE(st.est.Initialize(st.p_WB, st.imu, st.q));
}

TEST(estimation_floating_base, ContactSwitchingWithoutJumps) {
  Standing st;
  SetUpStanding(st);
  // The right leg's kinematics is off by 0.02 rad at the knee (calibration
  // error): the right foot alone puts the base ~5 mm elsewhere than the left.
  Estimator::JointVector q_meas = st.q;
  q_meas(9) += 0.02;
  Estimator::ContactInput c;
  const bool phases[][2] = {{true, false}, {true, true}, {false, true}, {true, true}, {true, false}};
  Vec3 previous = st.est.p_WB();
  double worst_step = 0.0;
  for (const auto& phase : phases) {
    c.in_contact[static_cast<std::size_t>(st.left)] = phase[0];
    c.in_contact[static_cast<std::size_t>(st.right)] = phase[1];
    for (int k = 0; k < 250; ++k) {
      ASSERT_EQ(st.est.Update(st.imu, q_meas, Estimator::JointVector::Zero(), c), EstimatorStatus::kOk);
      worst_step = std::max(worst_step, (st.est.p_WB() - previous).norm());
      previous = st.est.p_WB();
    }
  }
  EXPECT_EQ(st.est.counters().contact_switches, 5u);
  // The per-foot disagreement is millimetres; across the switches the estimate moves by
  // under a micrometre per tick.
  EXPECT_LT(worst_step, 1e-6);
  EXPECT_LT((st.est.p_WB() - st.p_WB).norm(), 1e-6);
}

TEST(estimation_floating_base, ContactFromForceWithHysteresis) {
  Estimator::Options o = DefaultOptions();
  o.contact_source = ContactSource::kForce;
  o.contact_on_force_N = 60.0;
  o.contact_off_force_N = 25.0;
  Estimator est(o);
  const int left = est.AddContactFrame(Model::kFrame_l_sole);
  ImuMeasurement imu;
  imu.valid = true;
  imu.specific_force_I = Vec3(0, 0, wbc::model::kStandardGravity);
  ASSERT_TRUE(est.Initialize(Vec3(0, 0, 1), imu, Estimator::JointVector::Zero()));
  Estimator::ContactInput c;
  const Estimator::JointVector z = Estimator::JointVector::Zero();
  const double forces[] = {0, 50, 61, 40, 26, 24, 59, 61};
  const bool expected[] = {false, false, true, true, true, false, false, true};
  for (int k = 0; k < 8; ++k) {
    c.normal_force_N[static_cast<std::size_t>(left)] = forces[k];
    est.Update(imu, z, z, c);
    EXPECT_EQ(est.contact_active(left), expected[k]) << "force " << forces[k];
  }
  c.normal_force_N[static_cast<std::size_t>(left)] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(est.Update(imu, z, z, c), EstimatorStatus::kInputRejected);
  EXPECT_EQ(est.counters().input_rejected, 1u);
}

TEST(estimation_floating_base, InvalidImuSampleIsRejectedCountedAndHeld) {
  Standing st;
  SetUpStanding(st);
  Estimator::ContactInput c;
  c.in_contact[0] = c.in_contact[1] = true;
  // A tilted, turning sample first, so "held" means something.
  ImuMeasurement good = st.imu;
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.1, Vec3::UnitX()));
  good.orientation_WI_xyzw = Eigen::Vector4d(tilt.x(), tilt.y(), tilt.z(), tilt.w());
  good.angular_velocity_I = Vec3(0.2, 0.0, 0.1);
  ASSERT_EQ(st.est.Update(good, st.q, Estimator::JointVector::Zero(), c), EstimatorStatus::kOk);
  const Mat3 R_before = st.est.R_WB();
  const Vec3 w_before = st.est.w_B();

  const double nan = std::numeric_limits<double>::quiet_NaN();
  ImuMeasurement bad_nan = good;
  bad_nan.angular_velocity_I.x() = nan;
  ImuMeasurement bad_invalid = good;
  bad_invalid.valid = false;
  ImuMeasurement bad_quat = good;
  bad_quat.orientation_WI_xyzw *= 2.0;
  ImuMeasurement bad_inf = good;
  bad_inf.specific_force_I.z() = std::numeric_limits<double>::infinity();
  ImuMeasurement bad_rate = good;
  bad_rate.angular_velocity_I = Vec3(100.0, 0, 0);
  int n = 0;
  for (const ImuMeasurement* bad : {&bad_nan, &bad_invalid, &bad_quat, &bad_inf, &bad_rate}) {
    ++n;
    EXPECT_EQ(st.est.Update(*bad, st.q, Estimator::JointVector::Zero(), c), EstimatorStatus::kImuRejected);
    EXPECT_EQ(st.est.counters().imu_rejected, static_cast<uint32_t>(n));
    EXPECT_EQ(st.est.R_WB(), R_before);  // held exactly
    EXPECT_EQ(st.est.w_B(), w_before);
    EXPECT_TRUE(st.est.q().allFinite());
    EXPECT_TRUE(st.est.v().allFinite());
  }
  // Through the HAL struct as well.
  hal::ImuSample raw;
  raw.valid = true;
  raw.angular_velocity_I_rad_per_s[1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(st.est.Update(FromHal(raw), st.q, Estimator::JointVector::Zero(), c),
            EstimatorStatus::kImuRejected);
  EXPECT_EQ(st.est.counters().imu_rejected, 6u);
  // Non-finite joint data: nothing changes.
  const Estimator::Config q_before = st.est.q();
  Estimator::JointVector q_bad = st.q;
  q_bad(3) = nan;
  EXPECT_EQ(st.est.Update(good, q_bad, Estimator::JointVector::Zero(), c), EstimatorStatus::kInputRejected);
  EXPECT_EQ(st.est.q(), q_before);
  // A good sample is taken again.
  EXPECT_EQ(st.est.Update(good, st.q, Estimator::JointVector::Zero(), c), EstimatorStatus::kOk);
}

TEST(estimation_floating_base, FromHalConvertsTheSample) {
  hal::ImuSample raw;
  raw.valid = true;
  raw.angular_velocity_I_rad_per_s[2] = 0.5f;
  raw.specific_force_I_m_per_s2[0] = 1.25f;
  raw.orientation_WI_xyzw[0] = 1.0f;
  raw.orientation_WI_xyzw[3] = 0.0f;
  const ImuMeasurement m = FromHal(raw);
  EXPECT_TRUE(m.valid);
  EXPECT_EQ(m.angular_velocity_I, Vec3(0, 0, 0.5));
  EXPECT_EQ(m.specific_force_I, Vec3(1.25, 0, 0));
  EXPECT_EQ(m.orientation_WI_xyzw, Eigen::Vector4d(1, 0, 0, 0));
}

TEST(estimation_floating_base, ImuOffTheBaseIsRefused) {
  Estimator::Options o = DefaultOptions();
  o.imu_frame = Model::kFrame_head_camera;  // on the head, not the base
  Estimator est(o);
  EXPECT_FALSE(est.configured());
  ImuMeasurement imu;
  imu.valid = true;
  EXPECT_FALSE(est.Initialize(Vec3::Zero(), imu, Estimator::JointVector::Zero()));
}

TEST(estimation_floating_base, UpdateAllocatesNothing) {
  Standing st;
  SetUpStanding(st);
  Estimator::ContactInput c;
  c.in_contact[0] = c.in_contact[1] = true;
  st.est.Update(st.imu, st.q, Estimator::JointVector::Zero(), c);
  wbc::testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    c.in_contact[1] = (k / 10) % 2 == 0;
    st.est.Update(st.imu, st.q, Estimator::JointVector::Zero(), c);
  }
  EXPECT_EQ(counter.Count(), 0u);
}

}  // namespace
}  // namespace wbc::estimation
