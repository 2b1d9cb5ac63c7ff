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
//   controller.SetContactRamp(left, 0.4);         // or the caller's own ramp value in [0, 1]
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
// ControllerConfig::relax_joint_limits: a QP made infeasible by
// the joint position/velocity acceleration bounds (a joint at its limit with
// its velocity towards it, its deceleration contradicting the hard contacts)
// is solved again with those bounds soft (then, if still infeasible, with no
// joint bound hard); Outputs::joint_limits_relaxed flags the tick
// and Outputs::joint_limit_relaxations counts them.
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
#include "control/wbc/pivot_line.hpp"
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
  using ModelType = Model;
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
    std::array<bool, kMaxContacts> pivoting{};         ///< active and pivoting about its line (SetContactPivotLine)
    SolveStatus status = SolveStatus::kNoState;
    qp::Status qp_status = qp::Status::kInvalidInput;
    int iterations = 0;        ///< add/drop steps, over all levels and any relaxed re-solve
    int levels = 0;            ///< QPs solved this tick (a relaxed re-solve adds its own)
    bool safe_output = false;  ///< τ etc. are the documented safe output
    bool hierarchy_truncated = false;  ///< a level's rows did not fit kMaxHierarchyRows
    /// This tick's QP with the joint position/velocity acceleration bounds
    /// was infeasible (they contradicted the hard contacts); τ etc. come
    /// from a solve with them soft (priority_cascade.hpp).
    bool joint_limits_relaxed = false;
    /// 0: not relaxed; 1: the bounds that excluded q̈ = 0 were soft rows, the
    /// others hard; 2: no joint bound was hard.
    int joint_limit_relaxation_level = 0;
    unsigned joint_limit_relaxations = 0;  ///< such ticks since construction
    int failed_ticks_in_row = 0;
    unsigned rejected_inputs = 0;  ///< states and references refused since construction
  };

  explicit WholeBodyController(const ControllerConfig& config);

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
    if (!ValidContact(contact)) return Reject();
    contact_target_[static_cast<std::size_t>(contact)] = active;
    external_ramp_[static_cast<std::size_t>(contact)] = false;
    return true;
  }
  /// The caller's own force ramp (e.g. a step state machine's), instead of
  /// the built-in one: from the next tick the contact's normal force bound
  /// is value x max_normal_force, value in [0, 1]; at 0 the contact takes
  /// off. The caller owns continuity (a jump in value is a jump in the
  /// bound). SetContactActive hands the contact back to the built-in ramp.
  bool SetContactRamp(int contact, double value) {
    if (!ValidContact(contact) || !(value >= 0.0 && value <= 1.0)) return Reject();
    const auto cu = static_cast<std::size_t>(contact);
    external_ramp_[cu] = true;
    ramp_[cu] = value;
    contact_target_[cu] = value > 0.0;
    return true;
  }
  /// The CoP box of a surface contact (sole frame, within the rectangle of
  /// its corners): a sole resting on an edge is supported only on part of
  /// it (docs/balance-walking.md, "Partial footholds"). Refused (counted)
  /// unless finite, min <= max, and inside CopRectangleOf (the corners'
  /// rectangle less the contact's cop_margin); kept
  /// until the next call or ResetContactCopBox.
  bool SetContactCopBox(int contact, const SoleRectangle& box) {
    if (!ValidContact(contact)) return Reject();
    const SoleRectangle full = CopRectangleOf(config_.contacts[static_cast<std::size_t>(contact)]);
    const bool finite = std::isfinite(box.x_min) && std::isfinite(box.x_max) && std::isfinite(box.y_min) &&
                        std::isfinite(box.y_max);
    if (!finite || box.x_min > box.x_max || box.y_min > box.y_max || box.x_min < full.x_min - 1e-9 ||
        box.x_max > full.x_max + 1e-9 || box.y_min < full.y_min - 1e-9 || box.y_max > full.y_max + 1e-9)
      return Reject();
    cop_box_[static_cast<std::size_t>(contact)] = box;
    cop_box_set_[static_cast<std::size_t>(contact)] = true;
    return true;
  }
  /// The CoP box a surface contact's wrench rows use while it does not
  /// pivot: SetContactCopBox's, else CopRectangleOf (a point contact has
  /// one too, which its rows never use). NaN for a bad index.
  SoleRectangle ContactCopBox(int contact) const {
    if (!ValidContact(contact)) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return SoleRectangle{nan, nan, nan, nan};
    }
    const auto cu = static_cast<std::size_t>(contact);
    return cop_box_set_[cu] ? cop_box_[cu] : CopRectangleOf(config_.contacts[cu]);
  }
  /// Back to the contact's whole CoP box (CopRectangleOf).
  bool ResetContactCopBox(int contact) {
    if (!ValidContact(contact)) return Reject();
    cop_box_set_[static_cast<std::size_t>(contact)] = false;
    return true;
  }
  /// A surface contact pivoting about a line of its sole (a toe-off:
  /// pivot_line.hpp): from the next tick its no-acceleration rows hold the
  /// line, not the sole (the rotation about the line free, or damped to
  /// rest with hold_rotation), and its wrench rows put the CoP on the line
  /// (its CoP box is not used meanwhile). Refused (counted) for a contact
  /// that is not a surface contact, a line MakePivotFrame refuses, or end
  /// points outside the corners' rectangle (SoleRectangleOf); kept until
  /// the next call or ClearContactPivotLine.
  bool SetContactPivotLine(int contact, const PivotLine& line) {
    if (!ValidContact(contact)) return Reject();
    const auto cu = static_cast<std::size_t>(contact);
    const ContactConfig& c = config_.contacts[cu];
    PivotFrame frame;
    if (c.model != ContactModel::kSurface || !MakePivotFrame(line, frame)) return Reject();
    const SoleRectangle sole = SoleRectangleOf(c);
    for (const Eigen::Vector2d* p : {&line.a_S, &line.b_S}) {
      if (p->x() < sole.x_min - 1e-9 || p->x() > sole.x_max + 1e-9 || p->y() < sole.y_min - 1e-9 ||
          p->y() > sole.y_max + 1e-9)
        return Reject();
    }
    pivot_line_[cu] = line;
    pivot_frame_[cu] = frame;
    pivot_set_[cu] = true;
    return true;
  }
  /// Back to a flat contact (the whole sole held, its CoP box).
  bool ClearContactPivotLine(int contact) {
    if (!ValidContact(contact)) return Reject();
    pivot_set_[static_cast<std::size_t>(contact)] = false;
    return true;
  }
  bool ContactPivoting(int contact) const {
    return contact >= 0 && contact < kMaxContacts && pivot_set_[static_cast<std::size_t>(contact)];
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
  const Outputs& Solve();
  const Outputs& outputs() const { return outputs_; }
  /// Benchmark only: the QP build of SolveProblem (weighted cost) without the solve.
  void BuildOnly();
  /// The last stage: outputs from the solution (ok) or the safe output.
  void FinishTick(bool ok) { Finish(ok); }

  // Stages of Solve, public for the benchmark's time shares; call them in
  // this order, or just Solve.
  bool PrepareTick();
  void UpdateModel();
  /// Builds and solves the QP (the cascade in strict mode); false on failure.
  bool SolveProblem();

  // --- introspection (tests, benchmark, the simulator's QP report) ---
  /// One weighted least-squares term of the cost, w |A x - b|^2.
  struct CostTerm {
    enum Kind {
      kTask,                   ///< index: the task
      kMergedTorque,           ///< kReduced: the τ tasks folded as one (index: the first of them)
      kContactNoAcceleration,  ///< a soft contact's no-acceleration rows (index: the contact)
      kSoftJointLimit,         ///< a relaxed solve's pull to a joint's bound (index: the joint)
    };
    Kind kind;
    int index;
    double weight;
  };
  /// Calls visit(term, A, b) for every term of the cost the last tick built,
  /// in its fold order, A over X (NumVariables() columns). These are the very
  /// rows the tick folded (BuildCost goes through the same walk), so the
  /// terms' w |A x - b|^2 add up to the solver's objective plus a constant.
  /// Call it straight after the tick: the rows are rebuilt from the
  /// references, weights and contact lines as they are now, so a Set* call
  /// in between changes what it sees. It writes the row scratch only, which
  /// every tick rewrites before use. Nothing is visited before the first
  /// tick that built a QP (CostBuilt()).
  template <class Visitor>
  void ForEachCostTerm(Visitor&& visit) {
    if (!cost_built_) return;
    VisitCostTerms(cost_level_, cost_relaxation_, visit);
  }
  bool CostBuilt() const { return cost_built_; }
  /// Where a contact's rows and variables sit in the last tick's problem, -1
  /// where it had none: its first row of C (ContactNumRows rows, in
  /// WriteContactConstraints' order), its first A_eq row (hard contacts), its
  /// first column of X (ρ, in the contact model's variable order).
  int ContactFirstInequalityRow(int contact) const { return ContactLayoutOf(contact_ineq_row_, contact); }
  int ContactFirstEqualityRow(int contact) const { return ContactLayoutOf(contact_eq_row_, contact); }
  int ContactFirstColumn(int contact) const {
    if (contact < 0 || contact >= kMaxContacts || !ctx_.active[static_cast<std::size_t>(contact)]) return -1;
    return RhoColumnInX(static_cast<std::size_t>(contact));
  }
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
  bool ValidContact(int contact) const {
    return contact >= 0 && contact < config_.num_contacts && contact < kMaxContacts;
  }
  bool Reject() {
    ++outputs_.rejected_inputs;
    return false;
  }
  bool Reduced() const { return config_.formulation == Formulation::kReduced; }
  /// The first column of contact c's ρ in X (ctx_.rho_column is in Z = [q̈, τ, ρ]).
  int RhoColumnInX(std::size_t c) const { return ctx_.rho_column[c] - kNv - kNj + (Reduced() ? kNv : kNv + kNj); }
  static constexpr std::array<int, kMaxContacts> NoRows() {
    std::array<int, kMaxContacts> rows{};
    rows.fill(-1);
    return rows;
  }
  static int ContactLayoutOf(const std::array<int, kMaxContacts>& rows, int contact) {
    return contact >= 0 && contact < kMaxContacts ? rows[static_cast<std::size_t>(contact)] : -1;
  }

  void SetError(const char* message) {
    config_ok_ = false;
    config_error_ = message;
  }
  bool Fail(SolveStatus why) {
    outputs_.status = why;
    SafeOutput();
    return false;
  }

  // Stages of the tick (whole_body_controller_tick.hpp).
  void Validate();
  /// The documented safe output (see the top of this file).
  void SafeOutput();
  void AdvanceRamps();
  /// Which contacts have variables (active or still ramping down) and where
  /// their ρ sit in Z; which frames the model update computes.
  void LayoutVariables();
  /// G = Σ J_cᵀ blockdiag(R, R) L_c (nv x nρ): the generalised force of ρ;
  /// W_com: the contact wrenches about the CoM, world axes (Hopkins (13)).
  void ContactForceMaps();
  /// A task without a reference holds the measured value at its first tick.
  void InitialiseReferences();
  /// Outputs from the solution, or the safe output.
  void Finish(bool ok);

  // QP assembly (qp_assembly.hpp).
  /// Maps rows over Z = [q̈, τ, ρ] onto X (rows_x_, b_x_). kFull: a copy.
  /// kReduced: τ = M_j q̈ + h_j - G_j ρ (Hopkins (18)) substituted.
  void RowsToX(int r, bool touches_tau);
  /// Task i's rows over X; returns their number.
  int TaskRowsX(int i);
  /// Equations of motion, hard contacts, joint and torque limits, contact constraints.
  void BuildConstraints();
  /// level < 0: every enabled task (weighted priorities). Otherwise that
  /// level's tasks plus the regularisation tasks. The soft no-acceleration
  /// rows of non-hard contacts are part of every cost. Regularisation first:
  /// its unit rows fold into the empty factor in O(n) each.
  void BuildCost(int level);
  /// The walk of BuildCost over the cost's terms: fold(term, A, b) for each
  /// (A, b: blocks of rows_x_, b_x_).
  template <class Fold>
  void VisitCostTerms(int level, int joint_limit_relaxation, Fold&& fold);

  // The strict cascade (priority_cascade.hpp).
  /// One build and solve (the cascade in strict mode) at the relaxation
  /// level joint_limit_relaxation_.
  bool SolveOnce();
  bool LevelHasTasks(int level) const;
  bool RunQp(bool clear_warm);
  /// Ivaldi's stack of tasks: level k's achieved task values become
  /// constraints of the levels below it.
  void KeepLevelOptimum(int level);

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
  std::array<bool, kMaxContacts> external_ramp_{};  ///< ramp_ set by SetContactRamp
  std::array<SoleRectangle, kMaxContacts> cop_box_{};  ///< SetContactCopBox, used while cop_box_set_
  std::array<bool, kMaxContacts> cop_box_set_{};
  std::array<PivotLine, kMaxContacts> pivot_line_{};    ///< SetContactPivotLine, used while pivot_set_
  std::array<PivotFrame, kMaxContacts> pivot_frame_{};
  std::array<bool, kMaxContacts> pivot_set_{};
  int nx_ = 0;
  int layout_signature_ = -1;
  int hierarchy_rows_used_ = 0;
  /// 0: all joint acceleration bounds hard; 1: those that exclude q̈ = 0
  /// soft (rows in BuildCost), the others hard; 2: none hard.
  int joint_limit_relaxation_ = 0;
  int solved_relaxation_ = 0;               ///< the level this tick's used solve ran at
  int joints_demanding_acceleration_ = 0;   ///< joints whose bounds exclude q̈ = 0, this tick
  JointVector joint_qdd_lower_ = JointVector::Zero();  ///< this tick's joint acceleration bounds
  JointVector joint_qdd_upper_ = JointVector::Zero();
  // Rows of A_eq and C written since construction: the per-tick reset
  // zeroes only these (the rest were never written and are still zero).
  int eq_rows_written_ = 0;
  int ineq_rows_written_ = 0;
  // The last BuildCost's level (-1: every task) and joint-limit relaxation:
  // SolveProblem resets joint_limit_relaxation_ before it returns.
  bool cost_built_ = false;
  int cost_level_ = -1;
  int cost_relaxation_ = 0;
  std::array<int, kMaxContacts> contact_ineq_row_ = NoRows(), contact_eq_row_ = NoRows();  ///< -1: no rows (ContactFirst*Row)

  model::Data<Model, double> data_;
  ModelTerms<Model, kSlots> terms_;
  TaskContext<Model, kMaxContacts, kSlots> ctx_;
  Eigen::Matrix<double, kNv, kMaxRho> G_;
  Eigen::Matrix<double, 6, kMaxRho> W_com_;
  std::array<Eigen::Matrix<double, 6, kMaxContactVars>, kMaxContacts> W_world_{};
  RowMatrix rows_z_, rows_x_;
  RowVector b_z_, b_x_;
  qp::LeastSquaresRows<Cap> cost_rows_;  // the cost folded by rows (least_squares_cost.hpp)

  qp::Options<double> qp_options_;
  qp::Problem<Cap> problem_;
  qp::Workspace<Cap> workspace_;
  qp::Solution<Cap> solution_;

  JointVector tau_work_ = JointVector::Zero();
  TangentVector qdd_work_ = TangentVector::Zero();
  Eigen::Matrix<double, kMaxRho, 1> rho_work_ = Eigen::Matrix<double, kMaxRho, 1>::Zero();
  JointVector tau_previous_ = JointVector::Zero();                // kTorqueChange's target, this tick
  std::array<Vector6, kMaxContacts> wrench_local_previous_{};     // kWrenchChange's targets, kFrictionUse's loads
  JointVector last_good_tau_ = JointVector::Zero();
  std::array<Vector6, kMaxContacts> last_good_wrench_W_{}, last_good_wrench_local_{};
  std::array<Eigen::Vector2d, kMaxContacts> last_good_cop_{};
  double last_good_scale_ = 1.0;
  Outputs outputs_;
};

}  // namespace wbc::whole_body

// Member definitions, one file per stage. They are out of the class body so
// that a translation unit which sees an `extern template` of an
// instantiation (control/wbc/default_robot_controller.hpp) does not compile
// them again: the controller is the slowest template of the project to build.
#include "control/wbc/priority_cascade.hpp"
#include "control/wbc/qp_assembly.hpp"
#include "control/wbc/whole_body_controller_tick.hpp"
