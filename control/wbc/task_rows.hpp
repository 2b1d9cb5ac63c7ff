#pragma once
// Every task as weighted least-squares rows  a' Z = b  over the full variable
// vector Z = [q̈ (nv), τ (nj), ρ (contact variables)] (Feng III, Eq. 2: "the
// objectives plugged into the rows"). The controller maps these rows onto
// the formulation's own X (X = Z for kFull; τ eliminated by Hopkins (18) for
// kReduced), so one task object serves both formulations.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "control/math/so3.hpp"
#include "control/wbc/contact_model.hpp"
#include "control/wbc/controller_config.hpp"
#include "control/wbc/model_terms.hpp"

namespace wbc::whole_body {

/// A task's reference: the desired value, velocity and feed-forward
/// acceleration (frame, CoM), momentum and its rate, joint targets, CoP, share.
template <class Model>
struct TaskReference {
  using JointVector = Eigen::Matrix<double, Model::kNumJoints, 1>;
  Eigen::Matrix3d R_WD = Eigen::Matrix3d::Identity();  ///< desired orientation
  Eigen::Vector3d p_WD = Eigen::Vector3d::Zero();      ///< desired position / CoM / momentum
  model::Vector6<double> velocity = model::Vector6<double>::Zero();      ///< [v; ω] desired
  model::Vector6<double> acceleration = model::Vector6<double>::Zero();  ///< feed-forward
  JointVector q_d = JointVector::Zero();
  JointVector qd_d = JointVector::Zero();
  JointVector qdd_d = JointVector::Zero();
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();  ///< desired CoP in the sole frame
  double share = 0.5;                             ///< weight distribution w* of contact a
  bool initialised = false;  ///< frame/CoM/posture: false holds the measured value at first use
};

/// What the row builders read besides the task: the tick's model terms, the
/// state, and where each contact's variables sit in Z.
template <class Model, int kMaxContacts, int kSlots>
struct TaskContext {
  static constexpr int kNv = Model::kNv;
  static constexpr int kNj = Model::kNumJoints;
  const ModelTerms<Model, kSlots>* terms = nullptr;
  const model::ConfigVector<Model, double>* q = nullptr;
  const model::TangentVector<Model, double>* v = nullptr;
  const Eigen::Matrix<double, kNj, 1>* tau_previous = nullptr;
  /// The previous tick's contact wrenches in their sole frames (zero for a
  /// contact that was off).
  const std::array<model::Vector6<double>, kMaxContacts>* wrench_previous = nullptr;
  /// Each contact's min_normal_force (N): the least load kFrictionUse divides by.
  std::array<double, kMaxContacts> min_normal_force{};
  std::array<bool, kMaxContacts> active{};
  std::array<int, kMaxContacts> rho_column{};  ///< first column of the contact's ρ in Z
  std::array<int, kMaxContacts> num_vars{};
  std::array<int, kMaxContacts> frame_slot{};  ///< index into terms->frames
  std::array<LocalWrenchMatrix, kMaxContacts> L;
  int num_rho = 0;
  int Nz() const { return kNv + kNj + num_rho; }
};

namespace internal {

/// ẍ* = a_d + K_d (v_d - v) + K_p e, one axis (Feng III-A.1; Hopkins (21); LQP (6)).
inline double PdAxis(const TaskConfig& t, int axis, double error, double velocity_error, double ff) {
  const auto a = static_cast<std::size_t>(axis);
  return ff + t.kd[a] * velocity_error + t.kp[a] * error;
}

/// An orthonormal pair spanning the plane normal to the unit axis a.
inline void NormalPlane(const Eigen::Vector3d& a, Eigen::Vector3d& u, Eigen::Vector3d& w) {
  const Eigen::Vector3d helper =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = a.cross(helper).normalized();
  w = a.cross(u);
}

}  // namespace internal

/// Writes the task's rows (rows x Nz, top-left of `rows`, zeroed first) and
/// right-hand sides; returns the row count (0 when the task has nothing to
/// do this tick, e.g. a CoP task of a contact that is off). frame_slot: the
/// task's frame in ctx.terms->frames (frame tasks). touches_tau: a row has a
/// τ part (the reduced formulation must map it through Hopkins (18)).
template <class Model, int kMaxContacts, int kSlots, class MatZ, class VecB>
int BuildTaskRows(const TaskConfig& task, const TaskReference<Model>& ref,
                  const TaskContext<Model, kMaxContacts, kSlots>& ctx, int frame_slot, MatZ& rows,
                  VecB& b, bool& touches_tau) {
  constexpr int kNv = Model::kNv;
  constexpr int kNj = Model::kNumJoints;
  constexpr int kB = kNv - kNj;
  const ModelTerms<Model, kSlots>& T = *ctx.terms;
  const int nz = ctx.Nz();
  touches_tau = false;
  int r = 0;
  auto zero_rows = [&](int count) { rows.topLeftCorner(count, nz).setZero(); };

  switch (task.type) {
    case TaskType::kFramePose:
    case TaskType::kFramePosition:
    case TaskType::kFrameOrientation: {
      const FrameTerms<Model>& f = T.frames[static_cast<std::size_t>(frame_slot)];
      const bool linear = task.type != TaskType::kFrameOrientation;
      const bool angular = task.type != TaskType::kFramePosition;
      zero_rows(6);
      if (linear) {
        const Eigen::Vector3d e = ref.p_WD - f.p_WF;
        for (int a = 0; a < 3; ++a) {
          if (!task.axes[static_cast<std::size_t>(a)]) continue;
          rows.row(r).head(kNv) = f.J.row(a);
          b(r) = internal::PdAxis(task, a, e(a), ref.velocity(a) - f.velocity(a), ref.acceleration(a)) -
                 f.bias(a);
          ++r;
        }
      }
      if (angular) {
        const Eigen::Vector3d e = math::OrientationError<double>(ref.R_WD, f.R_WF);
        Eigen::Vector3d acc;
        for (int a = 0; a < 3; ++a) {
          acc(a) = internal::PdAxis(task, 3 + a, e(a), ref.velocity(3 + a) - f.velocity(3 + a),
                                    ref.acceleration(3 + a)) - f.bias(3 + a);
        }
        if (task.free_axis) {
          // Feng V-B.2: rotate the orientation rows into a basis containing the
          // free axis and drop that one.
          const Eigen::Vector3d axis =
              (ref.R_WD * Eigen::Vector3d(task.free_axis_D[0], task.free_axis_D[1], task.free_axis_D[2]))
                  .normalized();
          Eigen::Vector3d u, w;
          internal::NormalPlane(axis, u, w);
          for (const Eigen::Vector3d* n : {&u, &w}) {
            rows.row(r).head(kNv) = n->transpose() * f.J.template bottomRows<3>();
            b(r) = n->dot(acc);
            ++r;
          }
        } else {
          for (int a = 0; a < 3; ++a) {
            if (!task.axes[static_cast<std::size_t>(3 + a)]) continue;
            rows.row(r).head(kNv) = f.J.row(3 + a);
            b(r) = acc(a);
            ++r;
          }
        }
      }
      return r;
    }
    case TaskType::kCenterOfMass: {
      // c̈ = (A_lin q̈ + Ȧv_lin) / m.
      const double m = Model::kTotalMass;
      const Eigen::Vector3d e = ref.p_WD - T.p_WCom;
      const Eigen::Vector3d com_velocity = T.momentum.template head<3>() / m;
      zero_rows(3);
      for (int a = 0; a < 3; ++a) {
        if (!task.axes[static_cast<std::size_t>(a)]) continue;
        rows.row(r).head(kNv) = T.A.row(a) / m;
        b(r) = internal::PdAxis(task, a, e(a), ref.velocity(a) - com_velocity(a), ref.acceleration(a)) -
               T.A_dot_v(a) / m;
        ++r;
      }
      return r;
    }
    case TaskType::kLinearMomentumRate:
    case TaskType::kAngularMomentumRate: {
      // Hopkins (19): ḣ = A q̈ + Ȧv tracks ḣ_d (the acceleration field) plus
      // kd (h_d - h) with h_d in the velocity field.
      const int off = task.type == TaskType::kLinearMomentumRate ? 0 : 3;
      zero_rows(3);
      for (int a = 0; a < 3; ++a) {
        if (!task.axes[static_cast<std::size_t>(off + a)]) continue;
        rows.row(r).head(kNv) = T.A.row(off + a);
        b(r) = ref.acceleration(off + a) +
               task.kd[static_cast<std::size_t>(off + a)] * (ref.velocity(off + a) - T.momentum(off + a)) -
               T.A_dot_v(off + a);
        ++r;
      }
      return r;
    }
    case TaskType::kPosture: {
      // LQP (7), Hopkins (20): q̈_d = q̈_r + kq (q_r - q) + bq (q̇_r - q̇), per joint.
      zero_rows(kNj);
      const auto& q = *ctx.q;
      const auto& v = *ctx.v;
      for (int j = 0; j < kNj; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        const double s = ju < task.joint_gain_scale.size() ? task.joint_gain_scale[ju] : 1.0;
        const double w = std::sqrt(ju < task.joint_weight.size() ? task.joint_weight[ju] : 1.0);
        const int qi = Model::kNq - kNj + j;
        rows(r, kB + j) = w;
        b(r) = w * (ref.qdd_d(j) + s * task.kd[0] * (ref.qd_d(j) - v(kB + j)) +
                    s * task.kp[0] * (ref.q_d(j) - q(qi)));
        ++r;
      }
      return r;
    }
    case TaskType::kCop: {
      // Feng III-A.2: p* fz + my = 0 (x) and p* fz - mx = 0 (y), sole axes.
      const int c = task.contact;
      if (c < 0 || c >= kMaxContacts || !ctx.active[static_cast<std::size_t>(c)]) return 0;
      const auto cu = static_cast<std::size_t>(c);
      zero_rows(2);
      Eigen::Matrix<double, 1, 6> sx, sy;
      sx << 0, 0, ref.cop.x(), 0, 1, 0;
      sy << 0, 0, ref.cop.y(), -1, 0, 0;
      const int n = ctx.num_vars[cu];
      rows.row(0).segment(ctx.rho_column[cu], n) = sx * ctx.L[cu].leftCols(n);
      rows.row(1).segment(ctx.rho_column[cu], n) = sy * ctx.L[cu].leftCols(n);
      b(0) = 0.0;
      b(1) = 0.0;
      return 2;
    }
    case TaskType::kWeightDistribution: {
      // Feng III-A.3: (1 - w*) Fz_a - w* Fz_b = 0 (normal forces, sole axes).
      const int ca = task.contact, cb = task.contact_b;
      if (ca < 0 || cb < 0 || ca >= kMaxContacts || cb >= kMaxContacts) return 0;
      const auto a = static_cast<std::size_t>(ca), bb = static_cast<std::size_t>(cb);
      if (!ctx.active[a] || !ctx.active[bb]) return 0;
      zero_rows(1);
      rows.row(0).segment(ctx.rho_column[a], ctx.num_vars[a]) =
          (1.0 - ref.share) * ctx.L[a].row(2).head(ctx.num_vars[a]);
      rows.row(0).segment(ctx.rho_column[bb], ctx.num_vars[bb]) =
          -ref.share * ctx.L[bb].row(2).head(ctx.num_vars[bb]);
      b(0) = 0.0;
      return 1;
    }
    case TaskType::kContactNoAcceleration: {
      // Feng III-A.1 with ẍ* = 0, LQP (3): J q̈ = -J̇v, as a soft task.
      const int c = task.contact;
      if (c < 0 || c >= kMaxContacts || !ctx.active[static_cast<std::size_t>(c)]) return 0;
      const FrameTerms<Model>& f = T.frames[static_cast<std::size_t>(ctx.frame_slot[static_cast<std::size_t>(c)])];
      zero_rows(6);
      rows.topLeftCorner(6, kNv) = f.J;
      b.head(6) = -f.bias;
      return 6;
    }
    case TaskType::kRegularizeAcceleration:
      zero_rows(kNv);
      rows.topLeftCorner(kNv, kNv).setIdentity();
      b.head(kNv).setZero();
      return kNv;
    case TaskType::kRegularizeTorque:
    case TaskType::kTorqueChange:
      zero_rows(kNj);
      rows.block(0, kNv, kNj, kNj).setIdentity();
      if (task.type == TaskType::kTorqueChange) {
        b.head(kNj) = *ctx.tau_previous;  // Feng III-A.5: b = τ_prev
      } else {
        b.head(kNj).setZero();
      }
      touches_tau = true;
      return kNj;
    case TaskType::kWrenchChange:
      for (int c = 0; c < kMaxContacts; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        if (!ctx.active[cu]) continue;
        const int n = ctx.num_vars[cu];
        rows.block(r, 0, 6, nz).setZero();
        rows.block(r, ctx.rho_column[cu], 6, n) = ctx.L[cu].leftCols(n);
        b.segment(r, 6) = (*ctx.wrench_previous)[cu];
        rows.block(r + 3, ctx.rho_column[cu], 3, n) /= kWrenchChangeMomentArmM;
        b.segment(r + 3, 3) /= kWrenchChangeMomentArmM;
        r += 6;
      }
      return r;
    case TaskType::kFrictionUse:
      for (int c = 0; c < kMaxContacts; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        if (!ctx.active[cu]) continue;
        const int n = ctx.num_vars[cu];
        const double load = std::max({(*ctx.wrench_previous)[cu](2), ctx.min_normal_force[cu], 1.0});
        rows.block(r, 0, 2, nz).setZero();
        rows.block(r, ctx.rho_column[cu], 2, n) = ctx.L[cu].topRows(2).leftCols(n) / std::sqrt(load);
        b.segment(r, 2).setZero();
        r += 2;
      }
      return r;
    case TaskType::kRegularizeForce:
      if (ctx.num_rho == 0) return 0;
      zero_rows(ctx.num_rho);
      rows.block(0, kNv + kNj, ctx.num_rho, ctx.num_rho).setIdentity();
      b.head(ctx.num_rho).setZero();
      return ctx.num_rho;
  }
  return 0;
}

constexpr bool IsRegularization(TaskType t) {
  return t == TaskType::kRegularizeAcceleration || t == TaskType::kRegularizeTorque ||
         t == TaskType::kRegularizeForce || t == TaskType::kTorqueChange || t == TaskType::kWrenchChange ||
         t == TaskType::kFrictionUse;
}

constexpr bool IsFrameTask(TaskType t) {
  return t == TaskType::kFramePose || t == TaskType::kFramePosition || t == TaskType::kFrameOrientation;
}

}  // namespace wbc::whole_body
