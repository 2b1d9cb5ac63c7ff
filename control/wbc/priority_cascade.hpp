#pragma once
// Priorities of the whole-body controller: one weighted QP, or the strict
// cascade of QPs (one per level), each level's optimum kept for the levels
// below it as an equality or a slack-bounded inequality (Ivaldi's stack of
// tasks; LQP's hierarchy).
#include <algorithm>
#include <cmath>

#include "control/wbc/whole_body_controller.hpp"

namespace wbc::whole_body {

// The joint acceleration bounds (Hopkins (14) and the velocity limits) are
// hard, and so are the sole contacts: with both feet held, the legs' joint
// accelerations follow from the base's, and a joint near its limit with its
// velocity towards it can ask for a deceleration that the contacts, the
// torque limits and the other bounds cannot give. Such a QP is certified
// infeasible; rather than the safe output (decaying torques), the tick is
// solved again with the bounds that exclude q̈ = 0 (the joints that must
// decelerate) turned into soft rows and the others kept hard, so no other
// joint slides past its limit meanwhile; if that is still infeasible, with
// no joint bound hard, so the tick fails only if the contacts and torque
// limits alone are infeasible. Level 1 is skipped when no bound excludes
// q̈ = 0 (it would be the failed QP again). The tick is flagged and counted
// once its output is used (Finish: Outputs::joint_limits_relaxed,
// joint_limit_relaxation_level, joint_limit_relaxations); iterations and
// levels add up over the solves of the tick.
template <class Model, int kMaxContactsT>
bool WholeBodyController<Model, kMaxContactsT>::SolveProblem() {
  joint_limit_relaxation_ = 0;
  // The lines the contact rows of this solve use, set here and not at the
  // tick's layout: the references between the two may set or clear a line.
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    outputs_.pivoting[cu] = ctx_.active[cu] && pivot_set_[cu];
  }
  if (SolveOnce()) return true;
  const bool bounded = config_.relax_joint_limits && (config_.position_limits || config_.velocity_limits);
  bool ok = false;
  // Only an infeasible first solve is relaxed; a relaxed solve that fails for
  // any reason goes on to the next level (level 1 keeps the other bounds
  // hard, so it can be nearly infeasible itself: on aarch64 the knee test's
  // level-1 QP ended in numerical_failure where x86-64 solved it).
  if (outputs_.qp_status != qp::Status::kInfeasible) return false;
  for (int level = 1; level <= 2 && bounded && !ok; ++level) {
    if (level == 1 && joints_demanding_acceleration_ == 0) continue;
    joint_limit_relaxation_ = level;
    // The failed solve's working set belongs to the other problem.
    workspace_.ClearWarmStart();
    ok = SolveOnce();
    if (ok) solved_relaxation_ = level;
  }
  joint_limit_relaxation_ = 0;
  return ok;
}

template <class Model, int kMaxContactsT>
bool WholeBodyController<Model, kMaxContactsT>::SolveOnce() {
  hierarchy_rows_used_ = 0;
  outputs_.hierarchy_truncated = false;  // a failed solve's cascade is not this one's
  qp_options_.max_iterations = config_.max_qp_iterations;
  qp_options_.warm_start = config_.warm_start;
  if (config_.priorities == Priorities::kWeighted) {
    BuildConstraints();
    BuildCost(-1);
    if (!RunQp(/*clear_warm=*/false)) return false;
    return true;
  }
  // Strict: levels 0..L-1 in order, each a QP whose cost is its own tasks
  // (plus the regularisation), constrained by the optimum of every level above.
  int last_level = -1;
  for (int i = 0; i < config_.num_tasks; ++i) {
    const TaskConfig& t = config_.tasks[static_cast<std::size_t>(i)];
    if (t.enabled && !IsRegularization(t.type) && t.level > last_level) last_level = t.level;
  }
  BuildConstraints();
  if (last_level < 0) {
    BuildCost(-1);
    return RunQp(false);
  }
  for (int level = 0; level <= last_level; ++level) {
    if (!LevelHasTasks(level)) continue;
    BuildCost(level);
    // The warm-start memory belongs to the previous level's problem.
    if (!RunQp(/*clear_warm=*/true)) return false;
    if (level < last_level) KeepLevelOptimum(level);
  }
  return true;
}

template <class Model, int kMaxContactsT>
bool WholeBodyController<Model, kMaxContactsT>::LevelHasTasks(int level) const {
  for (int i = 0; i < config_.num_tasks; ++i) {
    const TaskConfig& t = config_.tasks[static_cast<std::size_t>(i)];
    if (t.enabled && t.weight > 0.0 && !IsRegularization(t.type) && t.level == level) return true;
  }
  return false;
}

template <class Model, int kMaxContactsT>
bool WholeBodyController<Model, kMaxContactsT>::RunQp(bool clear_warm) {
  if (clear_warm) workspace_.ClearWarmStart();
  const qp::Status s = workspace_.Solve(problem_, qp_options_, solution_);
  outputs_.qp_status = s;
  outputs_.iterations += solution_.iterations;
  ++outputs_.levels;
  return s == qp::Status::kOptimal;
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::KeepLevelOptimum(int level) {
  const auto x = solution_.x.head(nx_);
  for (int i = 0; i < config_.num_tasks; ++i) {
    const TaskConfig& t = config_.tasks[static_cast<std::size_t>(i)];
    if (!t.enabled || !(t.weight > 0.0) || IsRegularization(t.type) || t.level != level) continue;
    const int r = TaskRowsX(i);
    for (int k = 0; k < r; ++k) {
      const double achieved = rows_x_.row(k).head(nx_).dot(x);
      if (config_.strict_mode == StrictMode::kEquality) {
        if (problem_.num_eq >= kMaxEq || hierarchy_rows_used_ >= kMaxHierarchyRows) {
          outputs_.hierarchy_truncated = true;
          continue;
        }
        problem_.A_eq.row(problem_.num_eq).head(nx_) = rows_x_.row(k).head(nx_);
        problem_.b_eq(problem_.num_eq) = achieved;
        ++problem_.num_eq;
        ++hierarchy_rows_used_;
      } else {
        if (problem_.num_ineq >= kMaxIneq) {
          outputs_.hierarchy_truncated = true;
          continue;
        }
        const double slack = std::abs(achieved - b_x_(k)) + config_.slack_tolerance;
        problem_.C.row(problem_.num_ineq).head(nx_) = rows_x_.row(k).head(nx_);
        problem_.c_lower(problem_.num_ineq) = b_x_(k) - slack;
        problem_.c_upper(problem_.num_ineq) = b_x_(k) + slack;
        ++problem_.num_ineq;
      }
    }
  }
  eq_rows_written_ = std::max(eq_rows_written_, problem_.num_eq);
  ineq_rows_written_ = std::max(ineq_rows_written_, problem_.num_ineq);
}

}  // namespace wbc::whole_body
