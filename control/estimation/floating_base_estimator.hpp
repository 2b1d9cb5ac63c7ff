#pragma once
// Floating-base state estimator from the IMU and leg kinematics (Hopkins et
// al. 2015, section V: "a simple state estimator ... estimate[s] the
// floating-base pose and twist using a combination of leg kinematics and
// inertial measurements"), for a generated model.
//
// Orientation and angular velocity: from the IMU alone. The unit's own
// orientation estimate R_WI (Hopkins' AHRS) gives R_WB = R_WI R_IB, the gyro
// gives w_B = R_BI w_I; the IMU must sit on the base body (checked).
//
// Position and linear velocity: a complementary filter per world axis.
//   predict  a_W = R_WI f_I + g_W - (alpha x r + w x (w x r))   (IMU at r from the base origin)
//            p += v dt + a dt^2 / 2,  v += a dt
//   correct  p += k_p (p_kin - p),  v += k_v (v_kin - v),  k = 1 - exp(-dt / T)
// p_kin, v_kin: leg kinematics of the feet in contact, each foot assumed
// still at the world point where its contact began (its anchor):
//   p_kin = mean_c (p_WC_anchor - r_BC_W(q)),   v_kin = mean_c -(J_c [0; w_B; q_dot])
// with r_BC_W the foot position relative to the base in world axes and J_c
// the foot's linear Jacobian (the contact velocity J v = 0 solved for the
// base velocity).
//
// Why a complementary filter and not a Kalman filter: the two sources have
// complementary spectra (kinematics: drift-free but noisy and stepwise when
// the contact set changes; accelerometer: smooth but its double integral
// drifts), which is exactly what a fixed-crossover complementary filter
// separates; it is the steady-state form of the 2-state Kalman filter per
// axis, with its gains set by two time constants instead of noise
// covariances nobody knows for this robot, deterministic, a few dozen flops
// and nothing to diverge. With no foot in contact (flight) it dead-reckons on
// the IMU alone.
//
// Contact: from a given flag per foot or from the foot's normal force with
// hysteresis (on above contact_on_force_N, off below contact_off_force_N).
// Contact switching without jumps: a foot that touches down is anchored at
// the position the current estimate gives it, so p_kin is continuous across
// a switch.
//
// Bad input (documented behaviour): an IMU sample that is not valid, holds a
// NaN/Inf, a quaternion of norm off 1 by more than max_quaternion_norm_error,
// or a rate / specific force beyond the plausibility limits is rejected and
// counted; orientation and angular velocity hold their last accepted values,
// the translational filter predicts with zero acceleration and still takes
// the kinematic correction. Non-finite joint data or contact forces reject
// the whole update (counted): the estimate holds unchanged. Nothing
// non-finite ever reaches q() or v().
//
// Real-time rules: compile-time dimensions, all storage in the object, no
// heap, no exceptions in Update.
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>

#include "codegen/fixed/jacobian.hpp"

namespace wbc::estimation {

/// One IMU reading in plain Eigen types (hal_imu.hpp converts hal::ImuSample).
struct ImuMeasurement {
  Eigen::Vector3d angular_velocity_I = Eigen::Vector3d::Zero();  ///< w_WI in I, rad/s
  Eigen::Vector3d specific_force_I = Eigen::Vector3d::Zero();    ///< accelerometer in I, m/s^2
  Eigen::Vector4d orientation_WI_xyzw = Eigen::Vector4d(0, 0, 0, 1);
  bool valid = false;
};

enum class ContactSource : uint8_t { kFlag, kForce };

enum class EstimatorStatus : uint8_t {
  kOk,
  kImuRejected,       ///< IMU sample refused: orientation held (see above)
  kInputRejected,     ///< joint data / forces non-finite: estimate held unchanged
  kNotInitialized,
};

template <class Model>
class FloatingBaseEstimator {
 public:
  static_assert(Model::kFloatingBase, "the estimator is for floating-base models");
  static constexpr int kNq = Model::kNq;
  static constexpr int kNv = Model::kNv;
  static constexpr int kNj = Model::kNumJoints;
  static constexpr int kMaxContacts = 4;
  using Vec3 = Eigen::Vector3d;
  using Mat3 = Eigen::Matrix3d;
  using Config = Eigen::Matrix<double, kNq, 1>;
  using Tangent = Eigen::Matrix<double, kNv, 1>;
  using JointVector = Eigen::Matrix<double, kNj, 1>;

  struct Options {
    double dt = 0.002;
    int imu_frame = 0;                     ///< a frame on the base body
    double position_time_constant_s = 0.1;  ///< crossover of the kinematic position correction
    double velocity_time_constant_s = 0.02; ///< crossover of the kinematic velocity correction
    ContactSource contact_source = ContactSource::kFlag;
    double contact_on_force_N = 60.0;
    double contact_off_force_N = 25.0;
    double max_quaternion_norm_error = 0.01;
    double max_angular_rate_rad_s = 35.0;     ///< plausibility limits of a sample
    double max_specific_force_m_s2 = 160.0;
  };

  /// Per-foot inputs of one tick.
  struct ContactInput {
    std::array<bool, kMaxContacts> in_contact{};     ///< read when contact_source == kFlag
    std::array<double, kMaxContacts> normal_force_N{};  ///< read when kForce
  };

  struct Counters {
    uint32_t imu_rejected = 0;
    uint32_t input_rejected = 0;
    uint32_t contact_switches = 0;
  };

  FloatingBaseEstimator() : FloatingBaseEstimator(Options{}) {}
  explicit FloatingBaseEstimator(const Options& options) : options_(options) {
    configured_ = options_.imu_frame >= 0 && options_.imu_frame < Model::kNumFrames &&
                  Model::kFrames[static_cast<std::size_t>(options_.imu_frame)].body == 0 &&
                  options_.dt > 0.0;
    if (configured_) {
      const wbc::model::FrameData& f = Model::kFrames[static_cast<std::size_t>(options_.imu_frame)];
      R_BI_ = wbc::model::detail::Mat<double>(f.R_BF);
      p_BI_ = wbc::model::detail::Vec<double>(f.p_BF);
    }
    k_p_ = Gain(options_.position_time_constant_s);
    k_v_ = Gain(options_.velocity_time_constant_s);
  }

  /// False when the IMU frame is not on the base body (or dt <= 0).
  bool configured() const { return configured_; }

  /// Registers a foot (a sole frame); returns its index or -1.
  int AddContactFrame(int frame) {
    if (num_contacts_ >= kMaxContacts || frame < 0 || frame >= Model::kNumFrames) return -1;
    contacts_[static_cast<std::size_t>(num_contacts_)] = Contact{frame, false, Vec3::Zero()};
    return num_contacts_++;
  }

  /// Starts the estimate at a known base position (and world velocity, zero
  /// when standing), the IMU's orientation and the measured joints. Returns
  /// false on bad input.
  bool Initialize(const Vec3& p_WB, const ImuMeasurement& imu, const JointVector& q_joints,
                  const Vec3& v_WB = Vec3::Zero()) {
    if (!configured_ || !p_WB.allFinite() || !v_WB.allFinite() || !q_joints.allFinite() ||
        !AcceptImu(imu)) {
      return false;
    }
    p_WB_ = p_WB;
    v_WB_ = v_WB;
    q_j_ = q_joints;
    qd_j_.setZero();
    have_previous_rate_ = false;
    for (Contact& c : contacts_) c.active = false;
    initialized_ = true;
    return true;
  }

  /// One estimator tick.
  EstimatorStatus Update(const ImuMeasurement& imu, const JointVector& q_joints,
                         const JointVector& qd_joints, const ContactInput& contact_input);

  // ---- Outputs in the model's conventions (codegen/CONVENTIONS.md) ----
  /// q = [p_WB, quaternion xyzw of R_WB, joints].
  Config q() const {
    Config q;
    q.template head<3>() = p_WB_;
    const Eigen::Quaterniond quat(R_WB_);
    q(3) = quat.x();
    q(4) = quat.y();
    q(5) = quat.z();
    q(6) = quat.w();
    q.template tail<kNj>() = q_j_;
    return q;
  }
  /// v = [v_B (base frame), w_B (base frame), joint rates].
  Tangent v() const {
    Tangent v;
    v.template head<3>() = R_WB_.transpose() * v_WB_;
    v.template segment<3>(3) = w_B_;
    v.template tail<kNj>() = qd_j_;
    return v;
  }
  const Vec3& p_WB() const { return p_WB_; }
  const Vec3& v_WB() const { return v_WB_; }  ///< base origin velocity, world axes
  const Mat3& R_WB() const { return R_WB_; }
  const Vec3& w_B() const { return w_B_; }
  bool contact_active(int k) const { return contacts_[static_cast<std::size_t>(k)].active; }
  int num_active_contacts() const {
    int n = 0;
    for (int k = 0; k < num_contacts_; ++k) n += contacts_[static_cast<std::size_t>(k)].active ? 1 : 0;
    return n;
  }
  const Counters& counters() const { return counters_; }

 private:
  struct Contact {
    int frame = 0;
    bool active = false;
    Vec3 p_W_anchor = Vec3::Zero();
  };

  double Gain(double time_constant) const {
    return time_constant > 0.0 ? 1.0 - std::exp(-options_.dt / time_constant) : 1.0;
  }

  /// Validates a sample; on success stores R_WB, w_B and the IMU's specific force.
  bool AcceptImu(const ImuMeasurement& imu) {
    if (!imu.valid || !imu.angular_velocity_I.allFinite() || !imu.specific_force_I.allFinite() ||
        !imu.orientation_WI_xyzw.allFinite()) {
      return false;
    }
    const double n = imu.orientation_WI_xyzw.norm();
    if (!(std::abs(n - 1.0) <= options_.max_quaternion_norm_error) ||
        !(imu.angular_velocity_I.norm() <= options_.max_angular_rate_rad_s) ||
        !(imu.specific_force_I.norm() <= options_.max_specific_force_m_s2)) {
      return false;
    }
    const Eigen::Vector4d q = imu.orientation_WI_xyzw / n;
    const Mat3 R_WI = Eigen::Quaterniond(q(3), q(0), q(1), q(2)).toRotationMatrix();
    R_WB_ = R_WI * R_BI_.transpose();
    w_B_ = R_BI_ * imu.angular_velocity_I;
    f_I_ = imu.specific_force_I;
    R_WI_ = R_WI;
    return true;
  }

  Options options_;
  bool configured_ = false;
  bool initialized_ = false;
  double k_p_ = 0.0, k_v_ = 0.0;
  Mat3 R_BI_ = Mat3::Identity();
  Vec3 p_BI_ = Vec3::Zero();

  Vec3 p_WB_ = Vec3::Zero(), v_WB_ = Vec3::Zero();
  Mat3 R_WB_ = Mat3::Identity(), R_WI_ = Mat3::Identity();
  Vec3 w_B_ = Vec3::Zero(), w_B_prev_ = Vec3::Zero(), f_I_ = Vec3::Zero();
  bool have_previous_rate_ = false;
  JointVector q_j_ = JointVector::Zero(), qd_j_ = JointVector::Zero();

  std::array<Contact, kMaxContacts> contacts_{};
  int num_contacts_ = 0;
  Counters counters_{};

  // Scratch.
  wbc::model::Data<Model, double> data_{};
  wbc::model::JacobianMatrix<Model, double> J_;
  Config q_kin_ = Config::Zero();
  Tangent v_kin_ = Tangent::Zero();
};

template <class Model>
EstimatorStatus FloatingBaseEstimator<Model>::Update(const ImuMeasurement& imu,
                                                     const JointVector& q_joints,
                                                     const JointVector& qd_joints,
                                                     const ContactInput& contact_input) {
  if (!initialized_) return EstimatorStatus::kNotInitialized;
  bool forces_finite = true;
  if (options_.contact_source == ContactSource::kForce) {
    for (int k = 0; k < num_contacts_; ++k) {
      forces_finite = forces_finite && std::isfinite(contact_input.normal_force_N[static_cast<std::size_t>(k)]);
    }
  }
  if (!q_joints.allFinite() || !qd_joints.allFinite() || !forces_finite) {
    ++counters_.input_rejected;
    return EstimatorStatus::kInputRejected;
  }
  const double dt = options_.dt;
  const bool imu_ok = AcceptImu(imu);
  if (!imu_ok) ++counters_.imu_rejected;
  q_j_ = q_joints;
  qd_j_ = qd_joints;

  // Predict with the IMU (Hopkins V: inertial measurements). The accelerometer
  // measures the IMU point; move it to the base origin with the rigid-body
  // terms (angular acceleration from the gyro difference).
  Vec3 a_W = Vec3::Zero();
  if (imu_ok) {
    const Vec3 alpha_B = have_previous_rate_ ? Vec3((w_B_ - w_B_prev_) / dt) : Vec3::Zero();
    const Vec3 lever_B = alpha_B.cross(p_BI_) + w_B_.cross(w_B_.cross(p_BI_));
    a_W = R_WI_ * f_I_ + Vec3(0.0, 0.0, -wbc::model::kStandardGravity) - R_WB_ * lever_B;
    w_B_prev_ = w_B_;
    have_previous_rate_ = true;
  } else {
    have_previous_rate_ = false;
  }
  p_WB_ += v_WB_ * dt + 0.5 * a_W * dt * dt;
  v_WB_ += a_W * dt;

  // Leg kinematics relative to the base, in world axes: the model at the
  // estimated orientation with the base at the origin.
  q_kin_.template head<3>().setZero();
  const Eigen::Quaterniond quat(R_WB_);
  q_kin_(3) = quat.x();
  q_kin_(4) = quat.y();
  q_kin_(5) = quat.z();
  q_kin_(6) = quat.w();
  q_kin_.template tail<kNj>() = q_j_;
  v_kin_.template head<3>().setZero();  // base linear velocity excluded: it is the unknown
  v_kin_.template segment<3>(3) = w_B_;
  v_kin_.template tail<kNj>() = qd_j_;
  wbc::model::ForwardKinematics(data_, q_kin_);

  Vec3 p_sum = Vec3::Zero(), v_sum = Vec3::Zero();
  int n = 0;
  for (int k = 0; k < num_contacts_; ++k) {
    Contact& c = contacts_[static_cast<std::size_t>(k)];
    bool now = c.active;
    if (options_.contact_source == ContactSource::kFlag) {
      now = contact_input.in_contact[static_cast<std::size_t>(k)];
    } else {
      const double f = contact_input.normal_force_N[static_cast<std::size_t>(k)];
      now = c.active ? f > options_.contact_off_force_N : f > options_.contact_on_force_N;
    }
    Mat3 R_WF;
    Vec3 r_W;  // foot relative to the base origin, world axes
    wbc::model::FramePose(data_, c.frame, R_WF, r_W);
    if (now && !c.active) {
      // Touch-down: anchor at the estimated foot position (no jump in p_kin).
      c.p_W_anchor = p_WB_ + r_W;
    }
    if (now != c.active) ++counters_.contact_switches;
    c.active = now;
    if (!now) continue;
    wbc::model::FrameJacobian(data_, c.frame, J_);
    p_sum += c.p_W_anchor - r_W;
    // The foot is still: 0 = v_WB + J_lin [0; w_B; q_dot].
    v_sum -= J_.template topRows<3>() * v_kin_;
    ++n;
  }
  if (n > 0) {
    const double inv = 1.0 / n;
    p_WB_ += k_p_ * (p_sum * inv - p_WB_);
    v_WB_ += k_v_ * (v_sum * inv - v_WB_);
  }
  return imu_ok ? EstimatorStatus::kOk : EstimatorStatus::kImuRejected;
}

}  // namespace wbc::estimation
