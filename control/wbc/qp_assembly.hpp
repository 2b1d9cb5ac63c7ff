#pragma once
// QP assembly of the whole-body controller: the constraints (equations of
// motion in either formulation, hard contacts, joint position/velocity and
// torque limits, friction/CoP/normal force) and the least-squares cost of
// the weighted tasks, folded into the solver's factor row block by row block.
#include <algorithm>
#include <cmath>

#include "control/wbc/whole_body_controller.hpp"

namespace wbc::whole_body {

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::BuildOnly() {
  BuildConstraints();
  BuildCost(-1);
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::RowsToX(int r, bool touches_tau) {
  const int nz = ctx_.Nz();
  const int nrho = ctx_.num_rho;
  if (!Reduced()) {
    rows_x_.topLeftCorner(r, nz) = rows_z_.topLeftCorner(r, nz);
    b_x_.head(r) = b_z_.head(r);
    return;
  }
  rows_x_.topLeftCorner(r, kNv) = rows_z_.topLeftCorner(r, kNv);
  rows_x_.block(0, kNv, r, nrho) = rows_z_.block(0, kNv + kNj, r, nrho);
  b_x_.head(r) = b_z_.head(r);
  if (!touches_tau) return;
  // Coefficient-wise products (lazyProduct): a blocked GEMM here would put
  // its ~50 KiB packing buffers on the stack.
  const auto a_tau = rows_z_.block(0, kNv, r, kNj);
  rows_x_.topLeftCorner(r, kNv) += a_tau.lazyProduct(terms_.M.template bottomRows<kNj>());
  rows_x_.block(0, kNv, r, nrho) -= a_tau.lazyProduct(G_.block(kB, 0, kNj, nrho));
  b_x_.head(r).noalias() -= a_tau * terms_.h.template tail<kNj>();
}

template <class Model, int kMaxContactsT>
int WholeBodyController<Model, kMaxContactsT>::TaskRowsX(int i) {
  const auto iu = static_cast<std::size_t>(i);
  bool touches_tau = false;
  const int r = BuildTaskRows(config_.tasks[iu], refs_[iu], ctx_, task_slot_[iu], rows_z_, b_z_, touches_tau);
  if (r > 0) RowsToX(r, touches_tau);
  return r;
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::BuildConstraints() {
  const int n = nx_;
  const int nrho = ctx_.num_rho;
  problem_.ResetWrittenRows(n, eq_rows_written_, ineq_rows_written_);
  int eq = 0, ineq = 0;
  const int rho_x = Reduced() ? kNv : kNv + kNj;  // first ρ column in X
  auto& A = problem_.A_eq;
  if (!Reduced()) {
    // Feng III, Eq. 2: [M, -S, -Jᵀβ] X = -h.
    A.block(0, 0, kNv, kNv) = terms_.M;
    A.block(kB, kNv, kNj, kNj) = -Eigen::Matrix<double, kNj, kNj>::Identity();
    A.block(0, rho_x, kNv, nrho) = -G_.leftCols(nrho);
    problem_.b_eq.head(kNv) = -terms_.h;
    eq = kNv;
  } else {
    // Hopkins (13): A q̈ + Ȧv = Σ W_c ρ + w_g, w_g = [m g; 0].
    A.block(0, 0, 6, kNv) = terms_.A;
    A.block(0, rho_x, 6, nrho) = -W_com_.leftCols(nrho);
    problem_.b_eq.head(6) = -terms_.A_dot_v;
    problem_.b_eq(2) -= Model::kTotalMass * model::kStandardGravity;
    eq = 6;
  }
  contact_eq_row_.fill(-1);
  contact_ineq_row_.fill(-1);
  // Hard contacts: J_c q̈ + J̇_c v = 0 (LQP (3), Feng III-A.1 as a constraint).
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    if (!ctx_.active[cu] || !config_.contacts[cu].hard_no_acceleration) continue;
    contact_eq_row_[cu] = eq;
    const FrameTerms<Model>& f = terms_.frames[static_cast<std::size_t>(ctx_.frame_slot[cu])];
    if (pivot_set_[cu]) {  // the line held, the rotation about it free (pivot_line.hpp)
      eq += WritePivotAccelerationRows(f.R_WF, f.J, f.velocity, f.bias, pivot_frame_[cu], pivot_line_[cu], eq, A,
                                       problem_.b_eq);
      continue;
    }
    A.block(eq, 0, 6, kNv) = f.J;
    problem_.b_eq.segment(eq, 6) = -f.bias;
    eq += 6;
  }
  // Joint acceleration bounds: position limits through the horizon T,
  // q_min <= q + T q̇ + T² q̈ <= q_max (Hopkins (14)), and velocity limits
  // over one period, |q̇ + dt q̈| <= q̇_max. In the relaxed solves of a tick
  // whose first was infeasible (SolveProblem, priority_cascade.hpp) the bounds
  // that exclude q̈ = 0 (level 1), then all (level 2), are not imposed;
  // BuildCost turns the former into soft rows.
  const double T = config_.position_limit_horizon;
  joints_demanding_acceleration_ = 0;
  for (int j = 0; j < kNj; ++j) {
    const model::JointData& jd = Model::kJoints[static_cast<std::size_t>(j)];
    const double qj = q_(kNq - kNj + j), vj = v_(kB + j);
    double plo = -kInf, phi = kInf, vlo = -kInf, vhi = kInf;
    if (config_.position_limits && jd.lower <= jd.upper) {
      plo = (jd.lower - qj - T * vj) / (T * T);
      phi = (jd.upper - qj - T * vj) / (T * T);
    }
    if (config_.velocity_limits && jd.velocity_limit > 0.0) {
      const double vmax = jd.velocity_limit * config_.velocity_limit_scale;
      vlo = (-vmax - vj) / config_.dt;
      vhi = (vmax - vj) / config_.dt;
    }
    double lo = std::max(plo, vlo), hi = std::min(phi, vhi);
    // Outside a limit already (the two bounds disagree): the position bound
    // alone, which decelerates back into the range.
    if (lo > hi) {
      lo = plo;
      hi = phi;
    }
    joint_qdd_lower_(j) = lo;
    joint_qdd_upper_(j) = hi;
    const bool demands_acceleration = lo > 0.0 || hi < 0.0;
    if (demands_acceleration) ++joints_demanding_acceleration_;
    if (joint_limit_relaxation_ == 2 || (joint_limit_relaxation_ == 1 && demands_acceleration)) continue;
    problem_.x_lower(kB + j) = lo;
    problem_.x_upper(kB + j) = hi;
  }
  // Torque limits: bounds on τ (kFull) or rows τ(X) (kReduced).
  if (config_.torque_limits) {
    for (int j = 0; j < kNj; ++j) {
      const double tmax = Model::kJoints[static_cast<std::size_t>(j)].torque_limit * config_.torque_limit_scale;
      if (!(tmax > 0.0)) continue;
      if (!Reduced()) {
        problem_.x_lower(kNv + j) = -tmax;
        problem_.x_upper(kNv + j) = tmax;
      } else {
        problem_.C.block(ineq, 0, 1, kNv) = terms_.M.row(kB + j);
        problem_.C.block(ineq, rho_x, 1, nrho) = -G_.block(kB + j, 0, 1, nrho);
        problem_.c_lower(ineq) = -tmax - terms_.h(kB + j);
        problem_.c_upper(ineq) = tmax - terms_.h(kB + j);
        ++ineq;
      }
    }
  }
  // Contacts: friction, CoP, normal force within the ramped bound.
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    if (!ctx_.active[cu]) continue;
    const ContactConfig& k = config_.contacts[cu];
    const double fz_max = ramp_[cu] * k.max_normal_force;
    const double fz_min = std::min(k.min_normal_force, fz_max);
    const int col = RhoColumnInX(cu);
    contact_ineq_row_[cu] = ineq;
    ineq += WriteContactConstraints(k, fz_min, fz_max, col, ineq, problem_.C, problem_.c_lower,
                                    problem_.c_upper, problem_.x_lower, problem_.x_upper,
                                    cop_box_set_[cu] ? &cop_box_[cu] : nullptr,
                                    pivot_set_[cu] ? &pivot_frame_[cu] : nullptr);
  }
  problem_.num_eq = eq;
  problem_.num_ineq = ineq;
  eq_rows_written_ = std::max(eq_rows_written_, eq);
  ineq_rows_written_ = std::max(ineq_rows_written_, ineq);
}

// The fold order does not change the factor (R with a positive diagonal is
// unique), only its cost: rows that are diagonal in X (the regularisation,
// the posture) go first, each O(1) into the still empty factor rows; then
// the tasks; then, in kReduced, the τ tasks, whose rows are dense [M_j, -G_j]
// rows after the substitution (Hopkins (18)). Those are folded as ONE task:
// w_r |τ|² + w_c |τ - τ_prev|² = (w_r + w_c) |τ - w_c τ_prev / (w_r + w_c)|²
// + const, the same cost (g and R'R alike) with half the dense rows.
template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::BuildCost(int level) {
  qp::BeginLeastSquaresCost(problem_, cost_rows_);
  cost_built_ = true;
  cost_level_ = level;
  cost_relaxation_ = joint_limit_relaxation_;
  VisitCostTerms(level, joint_limit_relaxation_, [this](const CostTerm& term, const auto& A, const auto& b) {
    qp::AddLeastSquaresTask(problem_, A, b, term.weight, cost_rows_);
  });
  qp::EndLeastSquaresCost(problem_, cost_rows_);
}

template <class Model, int kMaxContactsT>
template <class Fold>
void WholeBodyController<Model, kMaxContactsT>::VisitCostTerms(int level, int joint_limit_relaxation, Fold&& fold) {
  const auto is_tau = [](TaskType type) {
    return type == TaskType::kRegularizeTorque || type == TaskType::kTorqueChange;
  };
  const auto emit = [&](const CostTerm& term, int r) {
    if (r > 0) fold(term, rows_x_.topLeftCorner(r, nx_), b_x_.head(r));
  };
  const bool merge_tau = Reduced();
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < config_.num_tasks; ++i) {
      const TaskConfig& t = config_.tasks[static_cast<std::size_t>(i)];
      if (!t.enabled || !(t.weight > 0.0)) continue;
      const bool reg = IsRegularization(t.type);
      if (level >= 0 && !reg && t.level != level) continue;
      if (merge_tau && is_tau(t.type)) continue;
      const bool diagonal = (reg && t.type != TaskType::kWrenchChange && t.type != TaskType::kFrictionUse) ||
                            t.type == TaskType::kPosture;
      if ((pass == 0) != diagonal) continue;
      emit({CostTerm::kTask, i, t.weight}, TaskRowsX(i));
    }
  }
  if (merge_tau) {
    double weight = 0.0;
    int first = -1;
    Eigen::Matrix<double, kNj, 1> weighted_target = Eigen::Matrix<double, kNj, 1>::Zero();
    for (int i = 0; i < config_.num_tasks; ++i) {
      const TaskConfig& t = config_.tasks[static_cast<std::size_t>(i)];
      if (!t.enabled || !(t.weight > 0.0) || !is_tau(t.type)) continue;
      weight += t.weight;
      if (t.type == TaskType::kTorqueChange) weighted_target += t.weight * tau_previous_;
      if (first < 0) first = i;
    }
    if (first >= 0) {
      const auto fu = static_cast<std::size_t>(first);
      bool touches_tau = false;
      const int r = BuildTaskRows(config_.tasks[fu], refs_[fu], ctx_, task_slot_[fu], rows_z_, b_z_, touches_tau);
      b_z_.head(kNj) = weighted_target / weight;
      RowsToX(r, touches_tau);
      emit({CostTerm::kMergedTorque, first, weight}, r);
    }
  }
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    if (!ctx_.active[cu] || config_.contacts[cu].hard_no_acceleration) continue;
    const FrameTerms<Model>& f = terms_.frames[static_cast<std::size_t>(ctx_.frame_slot[cu])];
    rows_x_.topLeftCorner(6, nx_).setZero();
    int r = 6;
    if (pivot_set_[cu]) {
      r = WritePivotAccelerationRows(f.R_WF, f.J, f.velocity, f.bias, pivot_frame_[cu], pivot_line_[cu], 0, rows_x_,
                                     b_x_);
    } else {
      rows_x_.topLeftCorner(6, kNv) = f.J;
      b_x_.head(6) = -f.bias;
    }
    emit({CostTerm::kContactNoAcceleration, c, config_.contacts[cu].no_acceleration_weight}, r);
  }
  // The relaxed solves: a joint whose bounds exclude q̈ = 0 (it is heading
  // into its limit faster than the horizon T allows) is pulled to the
  // nearest bound by a soft row, so it still decelerates as hard as the
  // contacts let it.
  if (joint_limit_relaxation > 0) {
    for (int j = 0; j < kNj; ++j) {
      const double lo = joint_qdd_lower_(j), hi = joint_qdd_upper_(j);
      if (!(lo > 0.0) && !(hi < 0.0)) continue;
      rows_x_.topLeftCorner(1, nx_).setZero();
      rows_x_(0, kB + j) = 1.0;
      b_x_(0) = lo > 0.0 ? lo : hi;
      emit({CostTerm::kSoftJointLimit, j, config_.joint_limit_soft_weight}, 1);
    }
  }
}

}  // namespace wbc::whole_body
