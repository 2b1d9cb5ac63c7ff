#pragma once
// The whole-body controller's tick outside the QP: configuration check,
// contact ramps, variable layout, model terms and contact force maps, and
// the outputs (or the documented safe output) from the solution.
#include <algorithm>
#include <cmath>

#include "control/wbc/whole_body_controller.hpp"

namespace wbc::whole_body {

template <class Model, int kMaxContactsT>
WholeBodyController<Model, kMaxContactsT>::WholeBodyController(const ControllerConfig& config) : config_(config) {
  Validate();
  for (int c = 0; c < config_.num_contacts && c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    contact_target_[cu] = config_.contacts[cu].active_at_start;
    ramp_[cu] = contact_target_[cu] ? 1.0 : 0.0;
    LocalWrenchMap(config_.contacts[cu], ctx_.L[cu]);
    ctx_.min_normal_force[cu] = config_.contacts[cu].min_normal_force;
  }
  outputs_.status = config_ok_ ? SolveStatus::kNoState : SolveStatus::kConfigError;
}

template <class Model, int kMaxContactsT>
auto WholeBodyController<Model, kMaxContactsT>::Solve() -> const Outputs& {
  if (!PrepareTick()) return outputs_;
  UpdateModel();
  Finish(SolveProblem());
  return outputs_;
}

template <class Model, int kMaxContactsT>
bool WholeBodyController<Model, kMaxContactsT>::PrepareTick() {
  outputs_.hierarchy_truncated = false;
  outputs_.joint_limits_relaxed = false;
  outputs_.joint_limit_relaxation_level = 0;
  solved_relaxation_ = 0;
  outputs_.iterations = 0;
  outputs_.levels = 0;
  // This tick's "previous" τ and wrenches are the last solved tick's (the
  // last good output); they stay what this tick used until the next one
  // starts (ForEachCostTerm).
  tau_previous_ = last_good_tau_;
  wrench_local_previous_ = last_good_wrench_local_;
  AdvanceRamps();
  if (!config_ok_) return Fail(SolveStatus::kConfigError);
  if (!has_state_) return Fail(SolveStatus::kNoState);
  if (!state_valid_) return Fail(SolveStatus::kInvalidState);
  return true;
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::UpdateModel() {
  LayoutVariables();
  UpdateModelTerms(data_, q_, v_, terms_);
  ContactForceMaps();
  InitialiseReferences();
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::Validate() {
  config_ok_ = true;
  if (config_.num_contacts < 0 || config_.num_contacts > kMaxContacts) return SetError("num_contacts out of range");
  if (config_.num_tasks < 0 || config_.num_tasks > kMaxTasks) return SetError("num_tasks out of range");
  if (!(config_.dt > 0.0)) return SetError("dt must be positive");
  if (!(config_.position_limit_horizon > 0.0)) return SetError("position_limit_horizon must be positive");
  if (!(config_.joint_limit_soft_weight > 0.0 && std::isfinite(config_.joint_limit_soft_weight)))
    return SetError("joint_limit_soft_weight must be positive and finite");
  if (!(config_.safe_decay >= 0.0 && config_.safe_decay <= 1.0)) return SetError("safe_decay outside [0, 1]");
  for (int c = 0; c < config_.num_contacts; ++c) {
    const ContactConfig& k = config_.contacts[static_cast<std::size_t>(c)];
    if (k.frame < 0 || k.frame >= Model::kNumFrames) return SetError("contact frame index out of range");
    if (k.num_corners < 1 || k.num_corners > kMaxCorners) return SetError("contact corners: 1..4");
    if (k.model == ContactModel::kSurface && k.num_corners < 3) return SetError("a surface contact needs >= 3 corners");
    if (!(k.friction > 0.0)) return SetError("friction must be positive");
    if (!(k.min_normal_force >= 0.0 && k.max_normal_force >= k.min_normal_force))
      return SetError("normal force bounds: 0 <= min <= max");
    if (!(k.ramp_time >= 0.0)) return SetError("ramp_time must be >= 0");
  }
  for (int i = 0; i < config_.num_tasks; ++i) {
    const TaskConfig& t = config_.tasks[static_cast<std::size_t>(i)];
    if (!(t.weight >= 0.0)) return SetError("task weight must be >= 0");
    if (t.level < 0 || t.level >= kMaxLevels) return SetError("task level out of range");
    if (IsFrameTask(t.type) && (t.frame < 0 || t.frame >= Model::kNumFrames))
      return SetError("frame task without a valid frame");
    if ((t.type == TaskType::kCop || t.type == TaskType::kContactNoAcceleration ||
         t.type == TaskType::kWeightDistribution) && (t.contact < 0 || t.contact >= config_.num_contacts))
      return SetError("contact task without a valid contact");
    if (t.type == TaskType::kWeightDistribution && (t.contact_b < 0 || t.contact_b >= config_.num_contacts))
      return SetError("weight distribution without a valid contact_b");
  }
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::SafeOutput() {
  ++outputs_.failed_ticks_in_row;
  last_good_scale_ *= config_ok_ ? config_.safe_decay : 0.0;
  outputs_.safe_output = true;
  outputs_.tau = last_good_tau_ * last_good_scale_;
  outputs_.qdd.setZero();
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    outputs_.wrench_W[cu] = last_good_wrench_W_[cu] * last_good_scale_;
    outputs_.wrench_local[cu] = last_good_wrench_local_[cu] * last_good_scale_;
    outputs_.cop[cu] = last_good_cop_[cu];
  }
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::AdvanceRamps() {
  for (int c = 0; c < config_.num_contacts && c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    outputs_.ramp[cu] = ramp_[cu];
    if (external_ramp_[cu]) continue;
    const double T = config_.contacts[cu].ramp_time;
    const double step = T > 0.0 ? config_.dt / T : 1.0;
    const double target = contact_target_[cu] ? 1.0 : 0.0;
    if (ramp_[cu] < target) ramp_[cu] = std::min(target, ramp_[cu] + step);
    if (ramp_[cu] > target) ramp_[cu] = std::max(target, ramp_[cu] - step);
    outputs_.ramp[cu] = ramp_[cu];
  }
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::LayoutVariables() {
  int rho = 0;
  int slots = 0;
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    const bool active = c < config_.num_contacts && (contact_target_[cu] || ramp_[cu] > 0.0);
    ctx_.active[cu] = active;
    outputs_.active[cu] = active;
    ctx_.num_vars[cu] = active ? ContactNumVars(config_.contacts[cu]) : 0;
    ctx_.rho_column[cu] = kNv + kNj + rho;
    rho += ctx_.num_vars[cu];
    ctx_.frame_slot[cu] = -1;
    if (c < config_.num_contacts) {
      terms_.frames[static_cast<std::size_t>(slots)].frame = config_.contacts[cu].frame;
      ctx_.frame_slot[cu] = slots++;
    }
  }
  ctx_.num_rho = rho;
  for (int i = 0; i < config_.num_tasks; ++i) {
    const TaskConfig& t = config_.tasks[static_cast<std::size_t>(i)];
    task_slot_[static_cast<std::size_t>(i)] = -1;
    if (IsFrameTask(t.type)) {
      terms_.frames[static_cast<std::size_t>(slots)].frame = t.frame;
      task_slot_[static_cast<std::size_t>(i)] = slots++;
    }
  }
  terms_.num_frames = slots;
  ctx_.terms = &terms_;
  ctx_.q = &q_;
  ctx_.v = &v_;
  ctx_.tau_previous = &tau_previous_;
  ctx_.wrench_previous = &wrench_local_previous_;
  nx_ = Reduced() ? kNv + ctx_.num_rho : ctx_.Nz();
  // The solver's warm-start memory refers to constraint positions: a new
  // layout (contact set, formulation) starts cold.
  int signature = (Reduced() ? 1 : 0) + 2 * ctx_.num_rho;
  for (int c = 0; c < kMaxContacts; ++c) signature = 3 * signature + (ctx_.active[static_cast<std::size_t>(c)] ? 1 : 0);
  // A pivoting contact has 5 or 6 equality rows instead of 6 (pivot_line.hpp).
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    signature = 3 * signature + (!pivot_set_[cu] ? 0 : pivot_line_[cu].hold_rotation ? 2 : 1);
  }
  if (signature != layout_signature_) workspace_.ClearWarmStart();
  layout_signature_ = signature;
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::ContactForceMaps() {
  G_.setZero();
  W_com_.setZero();
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    if (!ctx_.active[cu]) continue;
    const FrameTerms<Model>& f = terms_.frames[static_cast<std::size_t>(ctx_.frame_slot[cu])];
    const int n = ctx_.num_vars[cu];
    const int col = ctx_.rho_column[cu] - kNv - kNj;
    Eigen::Matrix<double, 6, kMaxContactVars> W;  // world-aligned wrench at the sole origin
    W.template topRows<3>().noalias() = f.R_WF * ctx_.L[cu].template topRows<3>();
    W.template bottomRows<3>().noalias() = f.R_WF * ctx_.L[cu].template bottomRows<3>();
    W_world_[cu] = W;
    G_.block(0, col, kNv, n).noalias() = f.J.transpose() * W.leftCols(n);
    const Eigen::Vector3d r = f.p_WF - terms_.p_WCom;
    W_com_.block(0, col, 3, n) = W.topRows(3).leftCols(n);
    for (int k = 0; k < n; ++k) {
      W_com_.template block<3, 1>(3, col + k) =
          W.template block<3, 1>(3, k) + r.cross(W.template block<3, 1>(0, k));
    }
  }
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::InitialiseReferences() {
  for (int i = 0; i < config_.num_tasks; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    Reference& r = refs_[iu];
    if (r.initialised) continue;
    const TaskConfig& t = config_.tasks[iu];
    if (IsFrameTask(t.type)) {
      const FrameTerms<Model>& f = terms_.frames[static_cast<std::size_t>(task_slot_[iu])];
      r.R_WD = f.R_WF;
      r.p_WD = f.p_WF;
    } else if (t.type == TaskType::kCenterOfMass) {
      r.p_WD = terms_.p_WCom;
    } else if (t.type == TaskType::kPosture) {
      r.q_d = q_.template tail<kNj>();
    }
    r.initialised = true;
  }
}

template <class Model, int kMaxContactsT>
void WholeBodyController<Model, kMaxContactsT>::Finish(bool ok) {
  if (!ok) {
    Fail(SolveStatus::kQpFailed);
    return;
  }
  const auto x = solution_.x.head(nx_);
  const int rho_x = Reduced() ? kNv : kNv + kNj;
  const int nrho = ctx_.num_rho;
  qdd_work_ = x.head(kNv);
  rho_work_.head(nrho) = x.segment(rho_x, nrho);
  if (!Reduced()) {
    tau_work_ = x.segment(kNv, kNj);
  } else {
    // Hopkins (18): the lower rows of the equations of motion.
    tau_work_.noalias() = terms_.M.template bottomRows<kNj>() * qdd_work_;
    tau_work_ += terms_.h.template tail<kNj>();
    tau_work_.noalias() -= G_.block(kB, 0, kNj, nrho) * rho_work_.head(nrho);
  }
  bool finite = qdd_work_.allFinite() && tau_work_.allFinite() && rho_work_.head(nrho).allFinite();
  std::array<Vector6, kMaxContacts> local{}, world{};
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    local[cu].setZero();
    world[cu].setZero();
    if (!ctx_.active[cu]) continue;
    const int n = ctx_.num_vars[cu];
    const int col = ctx_.rho_column[cu] - kNv - kNj;
    local[cu].noalias() = ctx_.L[cu].leftCols(n) * rho_work_.segment(col, n);
    world[cu].noalias() = W_world_[cu].leftCols(n) * rho_work_.segment(col, n);
  }
  if (!finite) {
    Fail(SolveStatus::kNonFiniteOutput);
    return;
  }
  outputs_.status = SolveStatus::kOk;
  outputs_.safe_output = false;
  // Counted only here, once the relaxed solve's output is known to be used.
  outputs_.joint_limit_relaxation_level = solved_relaxation_;
  outputs_.joint_limits_relaxed = solved_relaxation_ > 0;
  if (solved_relaxation_ > 0) ++outputs_.joint_limit_relaxations;
  outputs_.failed_ticks_in_row = 0;
  outputs_.tau = tau_work_;
  outputs_.qdd = qdd_work_;
  for (int c = 0; c < kMaxContacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    outputs_.wrench_local[cu] = local[cu];
    outputs_.wrench_W[cu] = world[cu];
    const double fz = local[cu](2);
    // Feng III-A.2: p = [-My / Fz, Mx / Fz] in the sole frame.
    outputs_.cop[cu] = fz > 1e-6 ? Eigen::Vector2d(-local[cu](4) / fz, local[cu](3) / fz) : Eigen::Vector2d::Zero();
    last_good_wrench_W_[cu] = world[cu];
    last_good_wrench_local_[cu] = local[cu];
    last_good_cop_[cu] = outputs_.cop[cu];
  }
  last_good_tau_ = tau_work_;
  last_good_scale_ = 1.0;
}

}  // namespace wbc::whole_body
