#pragma once
// Velocity-level inverse kinematics QP on the IK's own integrated state q_ik
// (Feng et al. 2014, section IV), for a generated model.
//
// Each tick solves, over X = q_dot (nv),
//   min  sum_i w_i |A_i q_dot - b_i|^2                      (Feng eq. (2), IV-A)
//   s.t. q^- <= q_ik + q_dot dt <= q^+                       (IV-B, joint limits)
//        x^- <= x_ik + J_x(q_ik) q_dot dt <= x^+             (IV-B, Cartesian limits)
// with tasks A = J(q_ik), b = x_dot* = Kp (x*_d - x_ik) + x_dot*_d (IV-A.1:
// frame pose, position, orientation, CoM), posture A = [0 I], b = Kp (q* - q)
// + q_dot* (IV-A.2), regularisation A = I, b = 0 (IV-A.2) and the change in
// velocity A = I, b = q_dot_prev (IV-A.3). Then q_ik is integrated by q_dot dt
// and q_d = q_ik, q_dot_d = q_dot are the outputs.
//
// Contacts are tasks whose targets are anchored to the measured contact
// poses with the leaky integrator of Feng eq. (3),
//   x*_contact_d <- alpha x_contact + (1 - alpha) x*_contact_d,
// initialised to the IK's own value when the contact is established; alpha
// = 1 - exp(-dt / T) so the anchor approaches the measurement with the time
// constant T (T <= 0 disables the leak: Feng V-B.1 "no anchoring"). The
// orientation leaks along the geodesic by the same alpha (an extension; Feng
// anchors positions).
//
// Why the IK runs on q_ik and not on the measured state: Feng IV: the IK
// state is set to the robot state only at initialisation; the anchors are
// the only feedback, so an IK that keeps its own state does not inherit the
// estimator's noise, and the leak ties its root to reality over time.
//
// Real-time rules: every dimension is a compile-time constant of the model,
// all storage lives in this object (large: keep it static or in a long-lived
// owner), Tick never allocates and never throws, NaN/Inf inputs are refused
// and counted and never reach q_d / q_dot_d. A failed QP (infeasible limits,
// numerical failure) yields the safe output q_dot_d = 0, q_d = q_ik held, and
// Status::kSolveFailed; a failure is counted.
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>

#include "codegen/fixed/centroidal.hpp"
#include "codegen/fixed/jacobian.hpp"
#include "control/math/so3.hpp"
#include "control/qp/dual_active_set.hpp"
#include "control/qp/least_squares_cost.hpp"

namespace wbc::ik {

/// Which rows of a frame task are used.
enum class FrameTaskKind : uint8_t {
  kPose,         ///< 6 rows [linear; angular]
  kPosition,     ///< 3 rows, linear
  kOrientation,  ///< 3 rows, angular
};

enum class IkStatus : uint8_t {
  kOk,
  kNotInitialized,  ///< Initialize was never called (or got a bad q): no output change
  kSolveFailed,     ///< QP not optimal or non-finite: q_dot_d = 0, q_d held
};

template <class Model>
class VelocityIk {
 public:
  static constexpr int kNq = Model::kNq;
  static constexpr int kNv = Model::kNv;
  static constexpr int kNj = Model::kNumJoints;
  static constexpr int kB = Model::kFloatingBase ? 6 : 0;  // base velocity columns
  static constexpr int kMaxFrameTasks = 8;
  static constexpr int kMaxContacts = 4;
  static constexpr int kMaxCartesianLimits = 4;
  static_assert(kNv == kB + kNj, "model without mimic joints expected (nv = base + joints)");

  using Vec3 = Eigen::Vector3d;
  using Mat3 = Eigen::Matrix3d;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Config = Eigen::Matrix<double, kNq, 1>;
  using Tangent = Eigen::Matrix<double, kNv, 1>;
  using JointVector = Eigen::Matrix<double, kNj, 1>;
  using Cap = qp::Capacity<double, kNv, 1, 3 * kMaxCartesianLimits>;

  struct Options {
    double dt = 0.002;                     ///< tick period, s
    double regularization_weight = 1e-6;   ///< w |q_dot|^2 (Feng IV-A.2, q_dot* = 0)
    double velocity_change_weight = 0.0;   ///< w |q_dot - q_dot_prev|^2 (Feng IV-A.3)
    /// Joint velocity bound as a fraction of the model's velocity limit (0 = none).
    double velocity_limit_scale = 1.0;
  };

  struct Counters {
    uint32_t rejected_inputs = 0;  ///< setter calls with NaN/Inf or bad indices, not applied
    uint32_t solve_failures = 0;   ///< ticks with the safe output
  };

  VelocityIk() : VelocityIk(Options{}) {}
  /// Negative or non-finite weights are taken as 0; a dt that is not
  /// positive and finite leaves the IK unable to initialise (configured() false).
  explicit VelocityIk(const Options& options) : options_(options) {
    auto weight = [](double w) { return std::isfinite(w) && w > 0.0 ? w : 0.0; };
    options_.regularization_weight = weight(options_.regularization_weight);
    options_.velocity_change_weight = weight(options_.velocity_change_weight);
    options_.velocity_limit_scale = weight(options_.velocity_limit_scale);
    configured_ = std::isfinite(options_.dt) && options_.dt > 0.0;
  }

  bool configured() const { return configured_; }

  const Options& options() const { return options_; }

  /// Sets q_ik to the measured state (Feng IV: "the internal states are set to
  /// the real robot states in the initialization stage") and releases every
  /// contact (re-establish them with SetContactActive, which anchors them at
  /// the new q_ik). Returns false and changes nothing for a non-finite q or a
  /// quaternion whose norm is off 1 by 1e-3 or more.
  bool Initialize(const Config& q_measured) {
    if (!configured_ || !q_measured.allFinite()) return Reject();
    q_ik_ = q_measured;
    if constexpr (Model::kFloatingBase) {
      const double n = q_ik_.template segment<4>(3).norm();
      if (!(std::abs(n - 1.0) < 1e-3)) return Reject();
      q_ik_.template segment<4>(3) /= n;
    }
    qd_ik_.setZero();
    initialized_ = true;
    UpdateKinematics();
    for (Contact& c : contacts_) c.active = false;
    return true;
  }

  // ---- Tasks (set up at start-up, targets changed every tick) ----

  /// Adds a frame task; returns its handle or -1 when full / bad frame.
  int AddFrameTask(int frame, FrameTaskKind kind, double weight, double kp) {
    if (num_frame_tasks_ >= kMaxFrameTasks || frame < 0 || frame >= Model::kNumFrames ||
        !(weight >= 0.0) || !std::isfinite(kp)) {
      Reject();
      return -1;
    }
    FrameTask& t = frame_tasks_[static_cast<std::size_t>(num_frame_tasks_)];
    t = FrameTask{};
    t.frame = frame;
    t.kind = kind;
    t.weight = weight;
    t.kp = kp;
    if (initialized_) FramePoseOf(frame, t.R_d, t.p_d);
    return num_frame_tasks_++;
  }

  /// Target pose (and feed-forward twist [linear; angular], world axes).
  bool SetFrameTarget(int task, const Vec3& p_WD, const Mat3& R_WD, const Vec6& V_WD = Vec6::Zero()) {
    if (task < 0 || task >= num_frame_tasks_ || !p_WD.allFinite() || !R_WD.allFinite() ||
        !V_WD.allFinite()) {
      return Reject();
    }
    FrameTask& t = frame_tasks_[static_cast<std::size_t>(task)];
    t.p_d = p_WD;
    t.R_d = R_WD;
    t.V_d = V_WD;
    return true;
  }
  bool SetFrameTaskWeight(int task, double weight) {
    if (task < 0 || task >= num_frame_tasks_ || !(weight >= 0.0) || !std::isfinite(weight)) return Reject();
    frame_tasks_[static_cast<std::size_t>(task)].weight = weight;
    return true;
  }

  /// CoM task (3 rows, world); weight 0 disables it.
  bool SetComTask(double weight, double kp) {
    if (!(weight >= 0.0) || !std::isfinite(weight) || !std::isfinite(kp)) return Reject();
    com_weight_ = weight;
    com_kp_ = kp;
    return true;
  }
  bool SetComTarget(const Vec3& p_WCom_d, const Vec3& v_WCom_d = Vec3::Zero()) {
    if (!p_WCom_d.allFinite() || !v_WCom_d.allFinite()) return Reject();
    p_com_d_ = p_WCom_d;
    v_com_d_ = v_WCom_d;
    return true;
  }

  /// Posture task on the joints (Feng IV-A.2): b = kp (q* - q_ik) + q_dot*.
  bool SetPostureTask(double weight, double kp, const JointVector& q_ref,
                      const JointVector& qd_ref = JointVector::Zero()) {
    if (!(weight >= 0.0) || !std::isfinite(weight) || !std::isfinite(kp) || !q_ref.allFinite() ||
        !qd_ref.allFinite()) {
      return Reject();
    }
    posture_weight_ = weight;
    posture_kp_ = kp;
    q_posture_ = q_ref;
    qd_posture_ = qd_ref;
    return true;
  }

  /// Bounds on a frame's world position (Feng IV-B); infinite sides allowed.
  int AddCartesianLimit(int frame, const Vec3& lower, const Vec3& upper) {
    if (num_cart_limits_ >= kMaxCartesianLimits || frame < 0 || frame >= Model::kNumFrames ||
        lower.hasNaN() || upper.hasNaN() || (lower.array() > upper.array()).any()) {
      Reject();
      return -1;
    }
    cart_limits_[static_cast<std::size_t>(num_cart_limits_)] = CartesianLimit{frame, lower, upper};
    return num_cart_limits_++;
  }

  // ---- Contacts: anchored frame pose tasks (Feng eq. (3)) ----

  /// anchor_time_constant_s <= 0: no leak (the target stays where contact began).
  int AddContact(int frame, double weight, double kp, double anchor_time_constant_s) {
    if (num_contacts_ >= kMaxContacts || frame < 0 || frame >= Model::kNumFrames ||
        !(weight >= 0.0) || !std::isfinite(kp) || std::isnan(anchor_time_constant_s)) {
      Reject();
      return -1;
    }
    Contact& c = contacts_[static_cast<std::size_t>(num_contacts_)];
    c = Contact{};
    c.frame = frame;
    c.weight = weight;
    c.kp = kp;
    c.alpha = anchor_time_constant_s > 0.0 ? 1.0 - std::exp(-options_.dt / anchor_time_constant_s) : 0.0;
    return num_contacts_++;
  }

  /// Establishes or releases a contact. On establishing, the anchor starts
  /// at the IK's own pose of the frame (Feng: "initialized to the IK's
  /// internal value upon establishing the contact").
  bool SetContactActive(int contact, bool active) {
    if (contact < 0 || contact >= num_contacts_ || !initialized_) return Reject();
    Contact& c = contacts_[static_cast<std::size_t>(contact)];
    if (active && !c.active) {
      FramePoseOf(c.frame, c.R_anchor, c.p_anchor);
      c.has_measurement = false;
    }
    c.active = active;
    return true;
  }

  /// The measured contact pose (state estimator + forward kinematics of the
  /// measured q), fed into eq. (3) at the next tick.
  bool SetMeasuredContact(int contact, const Vec3& p_WC, const Mat3& R_WC) {
    if (contact < 0 || contact >= num_contacts_ || !p_WC.allFinite() || !R_WC.allFinite()) {
      return Reject();
    }
    Contact& c = contacts_[static_cast<std::size_t>(contact)];
    c.p_meas = p_WC;
    c.R_meas = R_WC;
    c.has_measurement = true;
    return true;
  }

  /// The anchored target x*_contact_d of eq. (3).
  const Vec3& ContactAnchorPosition(int contact) const {
    return contacts_[static_cast<std::size_t>(contact)].p_anchor;
  }
  const Mat3& ContactAnchorRotation(int contact) const {
    return contacts_[static_cast<std::size_t>(contact)].R_anchor;
  }

  // ---- The tick ----

  /// One IK step: eq. (3) leak, QP build and solve, integration of q_ik.
  IkStatus Tick();

  // ---- Outputs ----
  const Config& q_d() const { return q_ik_; }        ///< q_ik after the step
  const Tangent& qd_d() const { return qd_ik_; }     ///< the QP's q_dot
  auto joint_positions() const { return q_ik_.template tail<kNj>(); }
  auto joint_velocities() const { return qd_ik_.template tail<kNj>(); }
  bool initialized() const { return initialized_; }
  const Counters& counters() const { return counters_; }
  qp::Status last_qp_status() const { return last_qp_status_; }
  int last_iterations() const { return last_iterations_; }
  /// Proximal rounds of the last solve (0: the cost's Hessian was positive definite).
  int last_proximal_iterations() const { return last_proximal_iterations_; }

  /// Pose of a frame at q_ik (valid after Initialize / Tick).
  void FramePoseOf(int frame, Mat3& R_WF, Vec3& p_WF) const {
    wbc::model::FramePose(data_, frame, R_WF, p_WF);
  }
  /// CoM at q_ik.
  Vec3 CenterOfMass() const { return wbc::model::CenterOfMass(data_); }

 private:
  struct FrameTask {
    int frame = 0;
    FrameTaskKind kind = FrameTaskKind::kPose;
    double weight = 0.0;
    double kp = 0.0;
    Vec3 p_d = Vec3::Zero();
    Mat3 R_d = Mat3::Identity();
    Vec6 V_d = Vec6::Zero();
  };
  struct Contact {
    int frame = 0;
    double weight = 0.0;
    double kp = 0.0;
    double alpha = 0.0;
    bool active = false;
    bool has_measurement = false;
    Vec3 p_anchor = Vec3::Zero();
    Mat3 R_anchor = Mat3::Identity();
    Vec3 p_meas = Vec3::Zero();
    Mat3 R_meas = Mat3::Identity();
  };
  struct CartesianLimit {
    int frame = 0;
    Vec3 lower = Vec3::Zero();
    Vec3 upper = Vec3::Zero();
  };

  bool Reject() {
    ++counters_.rejected_inputs;
    return false;
  }

  void UpdateKinematics() { wbc::model::ForwardKinematics(data_, q_ik_); }

  /// Feng IV-A.1: A = J(q_ik), b = x_dot* = Kp (x*_d - x_ik) + x_dot*_d.
  void AddPoseRows(int frame, FrameTaskKind kind, double weight, double kp, const Vec3& p_d,
                   const Mat3& R_d, const Vec6& V_d) {
    wbc::model::FrameJacobian(data_, frame, J_);
    FramePoseOf(frame, R_tmp_, p_tmp_);
    if (kind != FrameTaskKind::kOrientation) {
      b3_ = kp * (p_d - p_tmp_) + V_d.template head<3>();
      qp::AddLeastSquaresTask(problem_, J_.template topRows<3>(), b3_, weight, scratch_);
    }
    if (kind != FrameTaskKind::kPosition) {
      b3_ = kp * math::OrientationError<double>(R_d, R_tmp_) + V_d.template tail<3>();
      qp::AddLeastSquaresTask(problem_, J_.template bottomRows<3>(), b3_, weight, scratch_);
    }
  }

  /// q_ik <- q_ik (+) q_dot dt on the configuration manifold: the base twist
  /// is in the base frame (codegen/CONVENTIONS.md), so p += R_WB v_B dt and
  /// R_WB <- R_WB Exp(w_B dt).
  void Integrate(const Tangent& v, double dt) {
    if constexpr (Model::kFloatingBase) {
      const Eigen::Quaterniond quat(q_ik_(6), q_ik_(3), q_ik_(4), q_ik_(5));
      const Mat3 R_WB = quat.toRotationMatrix();
      q_ik_.template head<3>() += R_WB * v.template head<3>() * dt;
      const Vec3 w_dt = v.template segment<3>(3) * dt;
      Eigen::Quaterniond next(R_WB * math::Exp<double>(w_dt));
      next.normalize();
      q_ik_(3) = next.x();
      q_ik_(4) = next.y();
      q_ik_(5) = next.z();
      q_ik_(6) = next.w();
    }
    q_ik_.template tail<kNj>() += v.template tail<kNj>() * dt;
  }

  Options options_;
  bool configured_ = false;
  qp::Options<double> qp_options_{};
  bool initialized_ = false;
  Config q_ik_ = Config::Zero();
  Tangent qd_ik_ = Tangent::Zero();
  Counters counters_{};
  qp::Status last_qp_status_ = qp::Status::kInvalidInput;
  int last_iterations_ = 0;
  int last_proximal_iterations_ = 0;

  std::array<FrameTask, kMaxFrameTasks> frame_tasks_{};
  int num_frame_tasks_ = 0;
  std::array<Contact, kMaxContacts> contacts_{};
  int num_contacts_ = 0;
  std::array<CartesianLimit, kMaxCartesianLimits> cart_limits_{};
  int num_cart_limits_ = 0;
  double com_weight_ = 0.0, com_kp_ = 0.0;
  Vec3 p_com_d_ = Vec3::Zero(), v_com_d_ = Vec3::Zero();
  double posture_weight_ = 0.0, posture_kp_ = 0.0;
  JointVector q_posture_ = JointVector::Zero(), qd_posture_ = JointVector::Zero();

  // Scratch (members, not stack: the tick's stack stays small).
  wbc::model::Data<Model, double> data_{};
  wbc::model::JacobianMatrix<Model, double> J_;
  Eigen::Matrix<double, 3, kNv> J_com_;
  Vec3 b3_, p_com_, p_tmp_;
  Mat3 R_tmp_;
  typename Cap::VectorN scratch_;
  qp::Problem<Cap> problem_;
  qp::Workspace<Cap> workspace_;
  qp::Solution<Cap> solution_;
};

template <class Model>
IkStatus VelocityIk<Model>::Tick() {
  if (!initialized_) return IkStatus::kNotInitialized;
  const double dt = options_.dt;
  // Feng eq. (3): leak the contact anchors toward the measured poses.
  for (int k = 0; k < num_contacts_; ++k) {
    Contact& c = contacts_[static_cast<std::size_t>(k)];
    if (!c.active || !c.has_measurement || c.alpha <= 0.0) continue;
    c.p_anchor = c.alpha * c.p_meas + (1.0 - c.alpha) * c.p_anchor;
    const Vec3 e = math::OrientationError<double>(c.R_meas, c.R_anchor);
    c.R_anchor = math::Exp<double>((c.alpha * e).eval()) * c.R_anchor;
  }

  // UpdateKinematics ran at the end of the previous tick (or Initialize).
  problem_.Reset(kNv, 0, 3 * num_cart_limits_);
  qp::BeginLeastSquaresCost(problem_);
  // The one-variable tasks first, straight into the still empty factor:
  // posture (Feng IV-A.2, rows of [0 I], b = Kp (q* - q_ik) + q_dot*),
  // regularisation (IV-A.2, b = 0) and change in velocity (IV-A.3,
  // b = q_dot_prev). On variable i they sum to W_i (x_i - c_i)^2 + const with
  // W_i = sum w, c_i = sum w b / W_i, i.e. factor row sqrt(2 W_i) e_i and
  // right-hand side sqrt(2 W_i) c_i: the same cost as folding each row with
  // Givens (AddLeastSquaresTask), at O(n) instead of O(n^2) per row.
  for (int i = 0; i < kNv; ++i) {
    double W = options_.regularization_weight;
    double wb = 0.0;
    if (options_.velocity_change_weight > 0.0) {
      W += options_.velocity_change_weight;
      wb += options_.velocity_change_weight * qd_ik_(i);
    }
    if (posture_weight_ > 0.0 && i >= kB) {
      const int j = i - kB;
      W += posture_weight_;
      wb += posture_weight_ * (posture_kp_ * (q_posture_(j) - q_ik_(kNq - kNj + j)) + qd_posture_(j));
    }
    if (W > 0.0) {
      const double root = std::sqrt(2.0 * W);
      problem_.R(i, i) = root;
      problem_.factor_rhs(i) = root * (wb / W);
      problem_.g(i) = -2.0 * wb;
    }
  }
  for (int k = 0; k < num_frame_tasks_; ++k) {
    const FrameTask& t = frame_tasks_[static_cast<std::size_t>(k)];
    if (t.weight > 0.0) AddPoseRows(t.frame, t.kind, t.weight, t.kp, t.p_d, t.R_d, t.V_d);
  }
  for (int k = 0; k < num_contacts_; ++k) {
    const Contact& c = contacts_[static_cast<std::size_t>(k)];
    if (c.active && c.weight > 0.0) {
      AddPoseRows(c.frame, FrameTaskKind::kPose, c.weight, c.kp, c.p_anchor, c.R_anchor, Vec6::Zero());
    }
  }
  if (com_weight_ > 0.0) {
    // Feng IV-A.1 with x = CoM: A = J_com(q_ik), b = Kp (x*_d - x_ik) + x_dot*_d.
    wbc::model::CenterOfMassJacobian(data_, q_ik_, J_com_, p_com_);
    b3_ = com_kp_ * (p_com_d_ - p_com_) + v_com_d_;
    qp::AddLeastSquaresTask(problem_, J_com_, b3_, com_weight_, scratch_);
  }
  // Feng IV-B: q^- <= q_ik + q_dot dt <= q^+ as bounds on q_dot, met with the model's
  // velocity limit. A q_ik already past a limit may only move back.
  for (int j = 0; j < kNj; ++j) {
    const wbc::model::JointData& jd = Model::kJoints[static_cast<std::size_t>(j)];
    const double qj = q_ik_(kNq - kNj + j);
    double lo = -qp::Problem<Cap>::kInfinity, hi = qp::Problem<Cap>::kInfinity;
    if (jd.lower <= jd.upper) {
      lo = (jd.lower - qj) / dt;
      hi = (jd.upper - qj) / dt;
    }
    if (options_.velocity_limit_scale > 0.0 && jd.velocity_limit > 0.0) {
      const double vmax = options_.velocity_limit_scale * jd.velocity_limit;
      lo = std::max(lo, -vmax);
      hi = std::min(hi, vmax);
    }
    if (lo > hi) {
      // Outside a position limit by more than one step at full speed: back
      // toward the range at exactly the velocity limit (below the lower
      // limit lo > 0 and hi = vmax; above the upper one hi < 0 and lo = -vmax).
      if (lo > 0.0) {
        lo = hi;
      } else {
        hi = lo;
      }
    }
    problem_.x_lower(kB + j) = lo;
    problem_.x_upper(kB + j) = hi;
  }
  // Feng IV-B: x^- <= x_ik + J q_dot dt <= x^+, rows of C = J_lin.
  for (int k = 0; k < num_cart_limits_; ++k) {
    const CartesianLimit& l = cart_limits_[static_cast<std::size_t>(k)];
    wbc::model::FrameJacobian(data_, l.frame, J_);
    FramePoseOf(l.frame, R_tmp_, p_tmp_);
    for (int r = 0; r < 3; ++r) {
      problem_.C.row(3 * k + r).head(kNv) = J_.row(r);
      problem_.c_lower(3 * k + r) = (l.lower(r) - p_tmp_(r)) / dt;
      problem_.c_upper(3 * k + r) = (l.upper(r) - p_tmp_(r)) / dt;
    }
  }

  const qp::Status status = workspace_.Solve(problem_, qp_options_, solution_);
  last_qp_status_ = status;
  last_iterations_ = solution_.iterations;
last_proximal_iterations_ = solution_.proximal_iterations;
  if (status != qp::Status::kOptimal || !solution_.x.allFinite()) {
    // Safe output: hold q_ik, zero velocity; the next solve starts cold.
    ++counters_.solve_failures;
    qd_ik_.setZero();
    workspace_.ClearWarmStart();
    return IkStatus::kSolveFailed;
  }
  qd_ik_ = solution_.x.head(kNv);
  Integrate(qd_ik_, dt);
  UpdateKinematics();
  return IkStatus::kOk;
}

}  // namespace wbc::ik
