#pragma once
// Whole-body inverse-dynamics QP controller on a generated model.
//
// Public API (what the behaviours, the simulator and the firmware call):
//
//   using Controller = wbc::whole_body::WholeBodyController<Model, 2>;  // Model: generated, 2 contacts max
//   static Controller controller(config);        // large (see Footprint): static or heap, once
//   if (!controller.ConfigOk()) ... controller.ConfigError();
//   int hand = controller.FindTask("r_hand");     // task and contact slots by name, once
//   // per tick:
//   controller.SetState(q, v);                    // model conventions (codegen/CONVENTIONS.md)
//   controller.SetContactActive(left, false);     // release / create: force ramps, never a jump
//   controller.SetFrameReference(hand, R_WD, p_WD, v_d, a_d);   // desired value, velocity, feed-forward
//   controller.SetComReference(com, p, v, a);  SetPostureReference(...);  SetCopReference(...);
//   controller.SetWeightDistribution(split, 0.7);  SetMomentumReference(...);
//   controller.SetTaskEnabled(hand, true);  SetTaskWeight(hand, 10);  SetTaskLevel(hand, 0);
//   const Outputs& out = controller.Solve();      // τ, q̈, contact wrenches, CoPs, status, iterations
//
// One tick = model update (model_terms.hpp) + QP build + solve, no heap, no
// exceptions, bounded loops; dimensions are compile-time constants from the
// model and the contact count. Formulations (ControllerConfig::formulation,
// switchable at run time, same tasks):
//   kFull     X = [q̈, τ, ρ], equality [M, -S, -Jᵀβ] X = -h (Feng III, Eq. 2);
//   kReduced  X = [q̈, ρ], equality A q̈ + Ȧv = Σ W_c β ρ + w_g (Hopkins (13),
//             centroidal rows), τ = M_j q̈ + h_j - J_jᵀ β ρ afterwards (Hopkins (18)).
// Priorities: kWeighted (one QP) or kStrict (a cascade of QPs, one per level;
// each level's optimum is kept as an equality or slack-bounded inequality for
// the next, Ivaldi's stack of tasks).
//
// Safe output (a failed tick: invalid state, QP not optimal, non-finite
// result): τ and the contact wrenches are the last good ones times
// safe_decay^k after k failed ticks in a row, q̈ = 0, Outputs::safe_output
// set and Outputs::status saying why. Before any good tick the last good
// torques are zero. Outputs never hold NaN or Inf.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "control/qp/dual_active_set.hpp"
#include "control/qp/least_squares_cost.hpp"
#include "control/wbc/contact_model.hpp"
#include "control/wbc/controller_config.hpp"
#include "control/wbc/model_terms.hpp"
#include "control/wbc/task_rows.hpp"

namespace wbc::whole_body {

enum class SolveStatus : std::uint8_t {
  kOk,
  kConfigError,       ///< the configuration was refused at construction
  kNoState,           ///< Solve before any SetState
  kInvalidState,      ///< NaN/Inf or a non-unit quaternion in the state
  kQpFailed,          ///< the QP (or one level of the cascade) was not solved to optimality
  kNonFiniteOutput,   ///< the solution held a non-finite value
};

constexpr const char* ToString(SolveStatus s) {
  switch (s) {
    case SolveStatus::kOk: return "ok";
    case SolveStatus::kConfigError: return "config_error";
    case SolveStatus::kNoState: return "no_state";
    case SolveStatus::kInvalidState: return "invalid_state";
    case SolveStatus::kQpFailed: return "qp_failed";
    case SolveStatus::kNonFiniteOutput: return "non_finite_output";
  }
  return "unknown";
}

template <class Model, int kMaxContactsT = 2>
class WholeBodyController {
 public:
  static_assert(Model::kFloatingBase, "the whole-body controller needs a floating base");
  static constexpr int kMaxContacts = kMaxContactsT;
  static_assert(kMaxContacts >= 1 && kMaxContacts <= kMaxConfigContacts, "1..4 contacts");
  static constexpr int kNv = Model::kNv;
  static constexpr int kNq = Model::kNq;
  static constexpr int kNj = Model::kNumJoints;
  static constexpr int kB = kNv - kNj;  // 6
  static_assert(kNj <= kMaxConfigJoints, "per-joint config arrays too short");
  static constexpr int kMaxRho = kMaxContactVars * kMaxContacts;
  static constexpr int kMaxZ = kNv + kNj + kMaxRho;
  /// Rows the strict cascade may carry from level to level.
  static constexpr int kMaxHierarchyRows = kNv + kNj;
  static constexpr int kMaxEq = kNv + 6 * kMaxContacts + kMaxHierarchyRows;
  static constexpr int kMaxIneq = kNj + (4 * kMaxCorners + 1) * kMaxContacts + kMaxHierarchyRows;
  static constexpr int kSlots = kMaxContacts + kMaxTasks;
  using Cap = qp::Capacity<double, kMaxZ, kMaxEq, kMaxIneq>;
  using ConfigVector = model::ConfigVector<Model, double>;
  using TangentVector = model::TangentVector<Model, double>;
  using JointVector = Eigen::Matrix<double, kNj, 1>;
  using Vector6 = model::Vector6<double>;
  using Reference = TaskReference<Model>;

  struct Outputs {
    JointVector tau = JointVector::Zero();        ///< joint torques
    TangentVector qdd = TangentVector::Zero();    ///< q̈ (base part in the base frame)
    std::array<Vector6, kMaxContacts> wrench_W{};      ///< [f; m] world axes at the sole origin
    std::array<Vector6, kMaxContacts> wrench_local{};  ///< the same in sole axes
    std::array<Eigen::Vector2d, kMaxContacts> cop{};   ///< CoP in the sole frame (0 when fz ~ 0)
    std::array<double, kMaxContacts> ramp{};           ///< 0..1: share of the normal force bound
    std::array<bool, kMaxContacts> active{};           ///< has variables this tick
    SolveStatus status = SolveStatus::kNoState;
    qp::Status qp_status = qp::Status::kInvalidInput;
    int iterations = 0;        ///< add/drop steps, over all levels
    int levels = 0;            ///< QPs solved this tick
    bool safe_output = false;  ///< τ etc. are the documented safe output
    bool hierarchy_truncated = false;  ///< a level's rows did not fit kMaxHierarchyRows
    int failed_ticks_in_row = 0;
    unsigned rejected_inputs = 0;  ///< states and references refused since construction
  };

  explicit WholeBodyController(const ControllerConfig& config) : config_(config) {
    Validate();
    for (int c = 0; c < config_.num_contacts && c < kMaxContacts; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      contact_target_[cu] = config_.contacts[cu].active_at_start;
      ramp_[cu] = contact_target_[cu] ? 1.0 : 0.0;
      LocalWrenchMap(config_.contacts[cu], ctx_.L[cu]);
    }
    outputs_.status = config_ok_ ? SolveStatus::kNoState : SolveStatus::kConfigError;
  }

  bool ConfigOk() const { return config_ok_; }
  const char* ConfigError() const { return config_error_; }
  const ControllerConfig& config() const { return config_; }

  int FindTask(const char* name) const {
    for (int i = 0; i < config_.num_tasks; ++i) {
      if (std::strncmp(config_.tasks[static_cast<std::size_t>(i)].name, name, kNameLength) == 0) return i;
    }
    return -1;
  }
  int FindContact(const char* name) const {
    for (int i = 0; i < config_.num_contacts; ++i) {
      if (std::strncmp(config_.contacts[static_cast<std::size_t>(i)].name, name, kNameLength) == 0) return i;
    }
    return -1;
  }

  // --- run-time switches (no reallocation: everything is fixed storage) ---
  void SetFormulation(Formulation f) { config_.formulation = f; }
  void SetPriorities(Priorities p) { config_.priorities = p; }
  void SetStrictMode(StrictMode m) { config_.strict_mode = m; }
  bool SetTaskEnabled(int task, bool enabled) {
    if (!ValidTask(task)) return false;
    Task(task).enabled = enabled;
    return true;
  }
  bool SetTaskWeight(int task, double weight) {
    if (!ValidTask(task) || !(weight >= 0.0) || !std::isfinite(weight)) return Reject();
    Task(task).weight = weight;
    return true;
  }
  bool SetTaskLevel(int task, int level) {
    if (!ValidTask(task) || level < 0 || level >= kMaxLevels) return Reject();
    Task(task).level = level;
    return true;
  }
  bool SetTaskGains(int task, const std::array<double, 6>& kp, const std::array<double, 6>& kd) {
    if (!ValidTask(task)) return Reject();
    for (int i = 0; i < 6; ++i) {
      if (!std::isfinite(kp[static_cast<std::size_t>(i)]) || !std::isfinite(kd[static_cast<std::size_t>(i)])) return Reject();
    }
    Task(task).kp = kp;
    Task(task).kd = kd;
    return true;
  }

  // --- per tick inputs ---
  /// The measured state. Refused (counted, kept out of the tick) when not
  /// finite or the base quaternion is not unit to 1e-6... 1e-3.
  bool SetState(const ConfigVector& q, const TangentVector& v) {
    state_valid_ = q.allFinite() && v.allFinite() &&
                   std::abs(q.template segment<4>(3).norm() - 1.0) < 1e-3;
    has_state_ = true;
    if (!state_valid_) return Reject();
    q_ = q;
    v_ = v;
    return true;
  }
  /// Contact creation (true) or release (false): the normal force bound
  /// ramps over ContactConfig::ramp_time; a released contact keeps its
  /// variables until the ramp reaches zero, then takes off (LQP (5)).
  bool SetContactActive(int contact, bool active) {
    if (contact < 0 || contact >= config_.num_contacts || contact >= kMaxContacts) return Reject();
    contact_target_[static_cast<std::size_t>(contact)] = active;
    return true;
  }
  bool SetFrameReference(int task, const Eigen::Matrix3d& R_WD, const Eigen::Vector3d& p_WD,
                         const Vector6& velocity = Vector6::Zero(), const Vector6& acceleration = Vector6::Zero()) {
    if (!ValidTask(task) || !R_WD.allFinite() || !p_WD.allFinite() || !velocity.allFinite() ||
        !acceleration.allFinite()) return Reject();
    Reference& r = Ref(task);
    r.R_WD = R_WD;
    r.p_WD = p_WD;
    r.velocity = velocity;
    r.acceleration = acceleration;
    r.initialised = true;
    return true;
  }
  bool SetComReference(int task, const Eigen::Vector3d& p, const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
                       const Eigen::Vector3d& a = Eigen::Vector3d::Zero()) {
    Vector6 v6 = Vector6::Zero(), a6 = Vector6::Zero();
    v6.head<3>() = v;
    a6.head<3>() = a;
    return SetFrameReference(task, Eigen::Matrix3d::Identity(), p, v6, a6);
  }
  /// Momentum-rate tasks: h_d (momentum) and ḣ_d (its rate, Hopkins (19)),
  /// 3-vectors of the task's part (linear or angular).
  bool SetMomentumReference(int task, const Eigen::Vector3d& h_d, const Eigen::Vector3d& h_dot_d) {
    if (!ValidTask(task) || !h_d.allFinite() || !h_dot_d.allFinite()) return Reject();
    Reference& r = Ref(task);
    const int off = Task(task).type == TaskType::kAngularMomentumRate ? 3 : 0;
    r.velocity.setZero();
    r.acceleration.setZero();
    r.velocity.template segment<3>(off) = h_d;
    r.acceleration.template segment<3>(off) = h_dot_d;
    r.initialised = true;
    return true;
  }
  bool SetPostureReference(int task, const JointVector& q_d, const JointVector& qd_d = JointVector::Zero(),
                           const JointVector& qdd_d = JointVector::Zero()) {
    if (!ValidTask(task) || !q_d.allFinite() || !qd_d.allFinite() || !qdd_d.allFinite()) return Reject();
    Reference& r = Ref(task);
    r.q_d = q_d;
    r.qd_d = qd_d;
    r.qdd_d = qdd_d;
    r.initialised = true;
    return true;
  }
  bool SetCopReference(int task, const Eigen::Vector2d& p_d) {
    if (!ValidTask(task) || !p_d.allFinite()) return Reject();
    Ref(task).cop = p_d;
    return true;
  }
  /// w* = Fz_a / (Fz_a + Fz_b) of a weight-distribution task, in [0, 1].
  bool SetWeightDistribution(int task, double share_a) {
    if (!ValidTask(task) || !(share_a >= 0.0 && share_a <= 1.0)) return Reject();
    Ref(task).share = share_a;
    return true;
  }
  const Reference& reference(int task) const { return refs_[static_cast<std::size_t>(task)]; }

  // --- the tick ---
  /// Model update + QP build + solve (the three stages below, in order).
  const Outputs& Solve() {
    if (!PrepareTick()) return outputs_;
    UpdateModel();
    Finish(SolveProblem());
    return outputs_;
  }
  const Outputs& outputs() const { return outputs_; }
  /// Benchmark only: the QP build of SolveProblem (weighted cost) without the solve.
  void BuildOnly() {
    BuildConstraints();
    BuildCost(-1);
  }
  /// The last stage: outputs from the solution (ok) or the safe output.
  void FinishTick(bool ok) { Finish(ok); }

  // Stages of Solve, public for the benchmark's time shares; call them in
  // this order, or just Solve.
  bool PrepareTick() {
    outputs_.hierarchy_truncated = false;
    outputs_.iterations = 0;
    outputs_.levels = 0;
    AdvanceRamps();
    if (!config_ok_) return Fail(SolveStatus::kConfigError);
    if (!has_state_) return Fail(SolveStatus::kNoState);
    if (!state_valid_) return Fail(SolveStatus::kInvalidState);
    return true;
  }
  void UpdateModel() {
    LayoutVariables();
    UpdateModelTerms(data_, q_, v_, terms_);
    ContactForceMaps();
    InitialiseReferences();
  }
  /// Builds and solves the QP (the cascade in strict mode); false on failure.
  bool SolveProblem() {
    hierarchy_rows_used_ = 0;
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

  // --- introspection (tests, benchmark) ---
  const qp::Problem<Cap>& problem() const { return problem_; }
  const qp::Solution<Cap>& solution() const { return solution_; }
  const ModelTerms<Model, kSlots>& terms() const { return terms_; }
  int NumVariables() const { return problem_.num_vars; }
  /// Byte sizes of the parts of this object (report of the static footprint).
  struct Footprint {
    std::size_t total, problem, workspace, solution, model_data, model_terms, scratch;
  };
  static Footprint MeasureFootprint() {
    return {sizeof(WholeBodyController), sizeof(qp::Problem<Cap>), sizeof(qp::Workspace<Cap>),
            sizeof(qp::Solution<Cap>), sizeof(model::Data<Model, double>), sizeof(ModelTerms<Model, kSlots>),
            2 * sizeof(RowMatrix)};
  }

 private:
  using RowMatrix = Eigen::Matrix<double, kMaxZ, kMaxZ>;
  using RowVector = Eigen::Matrix<double, kMaxZ, 1>;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  TaskConfig& Task(int i) { return config_.tasks[static_cast<std::size_t>(i)]; }
  Reference& Ref(int i) { return refs_[static_cast<std::size_t>(i)]; }
  bool ValidTask(int task) const { return task >= 0 && task < config_.num_tasks; }
  bool Reject() {
    ++outputs_.rejected_inputs;
    return false;
  }
  bool Reduced() const { return config_.formulation == Formulation::kReduced; }

  void SetError(const char* message) {
    config_ok_ = false;
    config_error_ = message;
  }
  void Validate() {
    config_ok_ = true;
    if (config_.num_contacts < 0 || config_.num_contacts > kMaxContacts) return SetError("num_contacts out of range");
    if (config_.num_tasks < 0 || config_.num_tasks > kMaxTasks) return SetError("num_tasks out of range");
    if (!(config_.dt > 0.0)) return SetError("dt must be positive");
    if (!(config_.position_limit_horizon > 0.0)) return SetError("position_limit_horizon must be positive");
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

  bool Fail(SolveStatus why) {
    outputs_.status = why;
    SafeOutput();
    return false;
  }
  /// The documented safe output (see the top of this file).
  void SafeOutput() {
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

  void AdvanceRamps() {
    for (int c = 0; c < config_.num_contacts && c < kMaxContacts; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      const double T = config_.contacts[cu].ramp_time;
      const double step = T > 0.0 ? config_.dt / T : 1.0;
      const double target = contact_target_[cu] ? 1.0 : 0.0;
      if (ramp_[cu] < target) ramp_[cu] = std::min(target, ramp_[cu] + step);
      if (ramp_[cu] > target) ramp_[cu] = std::max(target, ramp_[cu] - step);
      outputs_.ramp[cu] = ramp_[cu];
    }
  }

  /// Which contacts have variables (active or still ramping down) and where
  /// their ρ sit in Z; which frames the model update computes.
  void LayoutVariables() {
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
    nx_ = Reduced() ? kNv + ctx_.num_rho : ctx_.Nz();
    // The solver's warm-start memory refers to constraint positions: a new
    // layout (contact set, formulation) starts cold.
    int signature = (Reduced() ? 1 : 0) + 2 * ctx_.num_rho;
    for (int c = 0; c < kMaxContacts; ++c) signature = 3 * signature + (ctx_.active[static_cast<std::size_t>(c)] ? 1 : 0);
    if (signature != layout_signature_) workspace_.ClearWarmStart();
    layout_signature_ = signature;
  }

  /// G = Σ J_cᵀ blockdiag(R, R) L_c (nv x nρ): the generalised force of ρ;
  /// W_com: the contact wrenches about the CoM, world axes (Hopkins (13)).
  void ContactForceMaps() {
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

  /// A task without a reference holds the measured value at its first tick.
  void InitialiseReferences() {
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

  // ---------------- QP assembly ----------------
  /// Maps rows over Z = [q̈, τ, ρ] onto X (rowsX, bX). kFull: a copy. kReduced:
  /// τ = M_j q̈ + h_j - G_j ρ (Hopkins (18)) substituted.
  void RowsToX(int r, bool touches_tau) {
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

  int TaskRowsX(int i) {
    const auto iu = static_cast<std::size_t>(i);
    bool touches_tau = false;
    const int r = BuildTaskRows(config_.tasks[iu], refs_[iu], ctx_, task_slot_[iu], rows_z_, b_z_, touches_tau);
    if (r > 0) RowsToX(r, touches_tau);
    return r;
  }

  void BuildConstraints() {
    const int n = nx_;
    const int nrho = ctx_.num_rho;
    problem_.Reset(n, 0, 0);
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
    // Hard contacts: J_c q̈ + J̇_c v = 0 (LQP (3), Feng III-A.1 as a constraint).
    for (int c = 0; c < kMaxContacts; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      if (!ctx_.active[cu] || !config_.contacts[cu].hard_no_acceleration) continue;
      const FrameTerms<Model>& f = terms_.frames[static_cast<std::size_t>(ctx_.frame_slot[cu])];
      A.block(eq, 0, 6, kNv) = f.J;
      problem_.b_eq.segment(eq, 6) = -f.bias;
      eq += 6;
    }
    // Joint acceleration bounds: position limits through the horizon T,
    // q_min <= q + T q̇ + T² q̈ <= q_max (Hopkins (14)), and velocity limits
    // over one period, |q̇ + dt q̈| <= q̇_max.
    const double T = config_.position_limit_horizon;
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
      const int col = ctx_.rho_column[cu] - kNv - kNj + rho_x;
      ineq += WriteContactConstraints(k, fz_min, fz_max, col, ineq, problem_.C, problem_.c_lower,
                                      problem_.c_upper, problem_.x_lower, problem_.x_upper);
    }
    problem_.num_eq = eq;
    problem_.num_ineq = ineq;
  }

  bool LevelHasTasks(int level) const {
    for (int i = 0; i < config_.num_tasks; ++i) {
      const TaskConfig& t = config_.tasks[static_cast<std::size_t>(i)];
      if (t.enabled && t.weight > 0.0 && !IsRegularization(t.type) && t.level == level) return true;
    }
    return false;
  }

  /// level < 0: every enabled task (weighted priorities). Otherwise that
  /// level's tasks plus the regularisation tasks. The soft no-acceleration
  /// rows of non-hard contacts are part of every cost. Regularisation first:
  /// its unit rows fold into the empty factor in O(n) each.
  void BuildCost(int level) {
    qp::BeginLeastSquaresCost(problem_);
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i < config_.num_tasks; ++i) {
        const TaskConfig& t = config_.tasks[static_cast<std::size_t>(i)];
        if (!t.enabled || !(t.weight > 0.0)) continue;
        const bool reg = IsRegularization(t.type);
        if ((pass == 0) != reg) continue;
        if (level >= 0 && !reg && t.level != level) continue;
        const int r = TaskRowsX(i);
        if (r > 0) {
          qp::AddLeastSquaresTask(problem_, rows_x_.topLeftCorner(r, nx_), b_x_.head(r), t.weight, fold_scratch_);
        }
      }
    }
    for (int c = 0; c < kMaxContacts; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      if (!ctx_.active[cu] || config_.contacts[cu].hard_no_acceleration) continue;
      const FrameTerms<Model>& f = terms_.frames[static_cast<std::size_t>(ctx_.frame_slot[cu])];
      rows_x_.topLeftCorner(6, nx_).setZero();
      rows_x_.topLeftCorner(6, kNv) = f.J;
      b_x_.head(6) = -f.bias;
      qp::AddLeastSquaresTask(problem_, rows_x_.topLeftCorner(6, nx_), b_x_.head(6),
                              config_.contacts[cu].no_acceleration_weight, fold_scratch_);
    }
  }

  bool RunQp(bool clear_warm) {
    if (clear_warm) workspace_.ClearWarmStart();
    const qp::Status s = workspace_.Solve(problem_, qp_options_, solution_);
    outputs_.qp_status = s;
    outputs_.iterations += solution_.iterations;
    ++outputs_.levels;
    return s == qp::Status::kOptimal;
  }

  /// Ivaldi's stack of tasks: level k's achieved task values become
  /// constraints of the levels below it.
  void KeepLevelOptimum(int level) {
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
  }

  /// Outputs from the solution, or the safe output.
  void Finish(bool ok) {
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
    tau_previous_ = tau_work_;
  }

  ControllerConfig config_;
  bool config_ok_ = false;
  const char* config_error_ = "";
  bool has_state_ = false;
  bool state_valid_ = false;
  ConfigVector q_ = ConfigVector::Zero();
  TangentVector v_ = TangentVector::Zero();
  std::array<Reference, kMaxTasks> refs_{};
  std::array<int, kMaxTasks> task_slot_{};
  std::array<bool, kMaxContacts> contact_target_{};
  std::array<double, kMaxContacts> ramp_{};
  int nx_ = 0;
  int layout_signature_ = -1;
  int hierarchy_rows_used_ = 0;

  model::Data<Model, double> data_;
  ModelTerms<Model, kSlots> terms_;
  TaskContext<Model, kMaxContacts, kSlots> ctx_;
  Eigen::Matrix<double, kNv, kMaxRho> G_;
  Eigen::Matrix<double, 6, kMaxRho> W_com_;
  std::array<Eigen::Matrix<double, 6, kMaxContactVars>, kMaxContacts> W_world_{};
  RowMatrix rows_z_, rows_x_;
  RowVector b_z_, b_x_;
  typename Cap::VectorN fold_scratch_;

  qp::Options<double> qp_options_;
  qp::Problem<Cap> problem_;
  qp::Workspace<Cap> workspace_;
  qp::Solution<Cap> solution_;

  JointVector tau_work_ = JointVector::Zero();
  TangentVector qdd_work_ = TangentVector::Zero();
  Eigen::Matrix<double, kMaxRho, 1> rho_work_ = Eigen::Matrix<double, kMaxRho, 1>::Zero();
  JointVector tau_previous_ = JointVector::Zero();
  JointVector last_good_tau_ = JointVector::Zero();
  std::array<Vector6, kMaxContacts> last_good_wrench_W_{}, last_good_wrench_local_{};
  std::array<Eigen::Vector2d, kMaxContacts> last_good_cop_{};
  double last_good_scale_ = 1.0;
  Outputs outputs_;
};

}  // namespace wbc::whole_body
