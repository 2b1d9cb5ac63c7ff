#pragma once
// The central controller's whole-body pipeline behind the RobotController
// seam (robot_controller.hpp), one call per cycle:
//
//   joint states (CAN order -> model order)
//   -> floating-base estimate (control/estimation: IMU + leg kinematics,
//      Hopkins et al. 2015 V), or the ground-truth base when asked for
//   -> behaviour references: balance over the feet, the standing posture
//   -> whole-body ID QP (control/wbc: tasks, contacts, both formulations)
//   -> joint setpoints (control/output: tau feed-forward, Hopkins (22)
//      leaky-integrated velocity setpoints, per-joint gains)
//   -> joint commands (model order -> CAN order).
//
// Safe behaviour, in this order of precedence:
//   * until every joint has reported once, or while the base estimate is not
//     available (no valid IMU sample yet): every joint gets the output
//     stage's safe command (damping, documented in joint_setpoints.hpp);
//   * a joint the fault monitor marks (stale, sensor fault, stuck encoder)
//     or whose state is not fresh gets the safe command; the others go on;
//   * a failed QP tick: the whole-body controller's own safe output
//     (the last good torques decayed, q̈ = 0) goes through the output stage,
//     and the tick is counted.
// Nothing non-finite reaches a command: the output stage guards every value.
//
// Real-time: all workspaces are allocated once, in the constructor; Compute
// does not allocate (proven by the test beside this file).
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "control/behaviour/footstep_plan.hpp"
#include "control/behaviour/measured_cop.hpp"
#include "control/behaviour/stand_behaviour.hpp"
#include "control/behaviour/transfer_split.hpp"
#include "control/behaviour/walking_controller.hpp"
#include "control/estimation/floating_base_estimator.hpp"
#include "control/output/joint_setpoints.hpp"
#include "control/output/torque_lead.hpp"
#include "control/wbc/whole_body_controller.hpp"
#include "firmware/central/central_cycle.hpp"
#include "firmware/central/robot_controller.hpp"

namespace wbc::central {

template <class Model>
struct WholeBodyRobotSetup {
  whole_body::ControllerConfig controller;
  output::JointOutputTable<Model::kNumJoints> joint_output{};
  typename estimation::FloatingBaseEstimator<Model>::Options estimator{};
  std::array<double, Model::kNumJoints> posture_rad{};  ///< standing posture, model joint order
  /// Cheater mode (simulator debugging only): RobotInput::base instead of the estimator.
  bool use_input_base = false;
  /// Share of the weight on the left foot the weight-distribution task asks for.
  double support_fraction_left = 0.5;
  /// Balance by the time-varying DCM (Hopkins II-B, IV-A.1: control/behaviour
  /// StandBehaviour + control/dcm tracker) through the momentum-rate tasks
  /// named "linear_momentum" and "angular_momentum"; the "com" task then
  /// only holds the height. Off: the "com" task's PD alone balances.
  bool dcm_balance = true;
  behaviour::StandConfig stand{};
  /// Walking (Hopkins IV-B): the step behaviour's configuration; mass and
  /// CoM height are the model's.
  behaviour::WalkingConfig walking{};
  /// Actuator inertia feed-forward, N m per rad/s^2 per joint: the torque
  /// sent is τ_ID + c q̈_ID. The model the ID uses has no rotor inertia, the
  /// robot does (J_r N^2: 5.1 kg m^2 at a hip, ten times the swinging leg's
  /// own inertia), and a series-elastic joint's force loop delivers the
  /// spring force short by J_r N^2 q̈ / (1 + kp) while the motor accelerates
  /// (ActuatorFeedForward below). All zero: none.
  std::array<double, Model::kNumJoints> tau_per_qdd{};
  /// Force-loop lag compensation (control/output/torque_lead.hpp): the
  /// torque sent, feed-forward included, is led by tau_lead_s per joint
  /// (ForceLoopLag below), through a filter of tau_lead_filter_s. All zero:
  /// none.
  std::array<double, Model::kNumJoints> tau_lead_s{};
  double tau_lead_filter_s = 0.005;
};

/// One value per joint, model order, from its actuator data:
/// f(J_r N^2 (the rotor inertia reflected to the joint), spring stiffness,
/// 0 for a rigid joint).
template <class Model, class F>
std::array<double, Model::kNumJoints> PerActuator(F f) {
  std::array<double, Model::kNumJoints> out{};
  for (int k = 0; k < Model::kNumJoints; ++k) {
    const auto& j = Model::kJoints[static_cast<std::size_t>(k)];
    out[static_cast<std::size_t>(k)] = f(j.rotor_inertia * j.gear_ratio * j.gear_ratio, j.spring_stiffness);
  }
  return out;
}

/// The feed-forward of WholeBodyRobotSetup::tau_per_qdd from the model's
/// actuator data: a series-elastic joint whose board runs the force loop
/// F_m = F_d + kp (F_d - F) + ... (control/joint/sea_force_control.hpp)
/// lags F_d by J_r N^2 q̈ / (1 + kp) while its rotor accelerates with the
/// joint, so it gets sea_scale J_r N^2 / (1 + kp); a rigid joint passes the
/// torque through and gets rigid_scale J_r N^2.
template <class Model>
std::array<double, Model::kNumJoints> ActuatorFeedForward(double force_loop_kp, double sea_scale, double rigid_scale) {
  return PerActuator<Model>([&](double reflected, double spring_stiffness) {
    return spring_stiffness > 0.0 ? sea_scale * reflected / (1.0 + force_loop_kp) : rigid_scale * reflected;
  });
}

/// The lead of WholeBodyRobotSetup::tau_lead_s: scale times the ramp lag of
/// a series-elastic joint's force loop with the output held,
/// 2 zeta / w_n = 2 zeta sqrt(J_r N^2 / (k (1 + kp))), its gains those the
/// boards run (kp, and kd placed for the damping ratio zeta: robot.yaml
/// sim.sea_force_loop); 0 for a rigid joint, which passes its torque through.
template <class Model>
std::array<double, Model::kNumJoints> ForceLoopLag(double force_loop_kp, double damping_ratio, double scale) {
  return PerActuator<Model>([&](double reflected, double spring_stiffness) {
    return spring_stiffness > 0.0 && reflected > 0.0
               ? scale * 2.0 * damping_ratio * std::sqrt(reflected / (spring_stiffness * (1.0 + force_loop_kp)))
               : 0.0;
  });
}

/// What the walk mode walks: a footstep plan whose footholds are given in
/// the frame of the middle of the feet at the walk's start (x forward along
/// the feet's heading, z up), or one of the generated plans.
struct WalkCommand {
  enum class Kind : std::uint8_t { kPlan, kStraight, kSideways, kTurn };
  Kind kind = Kind::kStraight;
  behaviour::FootstepPlan plan{};  ///< kPlan
  int steps = 0;                   ///< kStraight: steps; kSideways: pairs
  double distance = 0.0;           ///< stride (m), side step (m) or turn angle (rad)
  double max_turn_step_rad = 0.4;  ///< kTurn
  behaviour::GaitTiming timing{};
  double start_after_s = 1.0;      ///< standing time from the pipeline's start before the walk
};

/// The behaviour the pipeline runs.
enum class BehaviourMode : std::uint8_t { kStand, kWalk };

struct WholeBodyRobotStatistics {
  uint64_t ticks = 0;
  uint64_t waiting_ticks = 0;    ///< safe commands: joints not all heard or no base estimate yet
  uint64_t qp_failures = 0;      ///< ticks that used the controller's safe output
  uint64_t faulted_joint_ticks = 0;
  uint64_t estimator_rejections = 0;
  int max_iterations = 0;
  uint64_t total_iterations = 0;
  // Walk mode.
  uint64_t walk_ticks = 0;
  uint64_t walk_steps_started = 0;      ///< lift-offs
  uint64_t walk_heel_strikes = 0;       ///< early, on time or late
  uint64_t walk_touchdowns_missed = 0;
  uint64_t walk_cop_boxes_shrunk = 0;   ///< partial footholds: CoP box edges moved in (partial_foothold.hpp)
  uint64_t walk_foothold_pivots = 0;    ///< of those, with a cut at a line a loaded sole turned about (the pivot rule)
  uint64_t walk_toe_offs = 0;           ///< toe-offs begun (kToeShifted: the CoP box a toe strip)
  uint64_t walk_toe_pivots = 0;         ///< of which went on to pivot about the toe edge (kToePivot)
  uint64_t walk_edge_pivots = 0;        ///< soles found on an edge, their contact made that edge (edge_contact.hpp)
  uint64_t walk_toe_pitch_hold_ticks = 0;  ///< ticks the pivot's rotation was held (hold_toe_pitch)
  double walk_toe_pitch_max_rad = 0.0;  ///< the largest toe pitch measured in a toe-off
  double walk_dcm_error_max_m = 0.0;    ///< |xi_xy - xi_ref_xy|, the estimate against the plan
  double walk_dcm_error_sq_sum = 0.0;
};

template <class Model>
class WholeBodyRobotController final : public RobotController {
 public:
  static constexpr int kNj = Model::kNumJoints;
  static constexpr double kCopMinForce_N = 10.0;  // a sole counts in the measured CoP above this
  using Wbc = whole_body::WholeBodyController<Model, 2>;
  using Estimator = estimation::FloatingBaseEstimator<Model>;
  using JointVector = Eigen::Matrix<double, kNj, 1>;

  /// can_index[k]: the flat CAN index (CentralCycle::JointIndex) of model joint k, -1 = not on a bus.
  WholeBodyRobotController(const WholeBodyRobotSetup<Model>& setup, const std::array<int, kNj>& can_index);
  ~WholeBodyRobotController() override;

  /// False (with a reason) when the configuration was refused; Compute then commands damping.
  bool ConfigOk() const { return config_error_ == nullptr; }
  const char* ConfigError() const { return config_error_; }

  void Compute(const RobotInput& input, std::vector<hal::JointCommand>& commands) override;

  // Scenario inputs (the behaviours of issue 8 will drive these).
  void SetPosture(const std::array<double, kNj>& posture_rad);
  void SetSupportFractionLeft(double fraction);
  /// Offset of the balance point from the middle of the feet, world x y.
  void SetComOffset(double dx_m, double dy_m);
  /// Teleoperation (control/teleop): offset of the commanded CoM height from
  /// the standing one, clamped to [-0.25, 0.05] m (the retargeted waist height).
  void SetComHeightOffset(double dz_m);
  /// A whole-body task by name, at run time (the teleoperation state
  /// machine's task sets); false for an unknown task or a refused value.
  bool SetTaskActivation(const char* task, bool enabled, double weight, int level);
  /// Switches to the walk mode at the next tick (from standing only): the
  /// plan is built from the measured feet then. False while walking.
  bool Walk(const WalkCommand& command);
  /// Standing: move to single support on one foot (the other lifts) or back
  /// to double support (StandBehaviour, Hopkins IV-A). False while walking,
  /// without the DCM balance, or while a support change runs.
  bool RequestSupport(behaviour::Support support);
  BehaviourMode Mode() const { return mode_; }
  /// The walking references of the last tick (valid in the walk mode).
  const behaviour::WalkingReferences& WalkRefs() const { return walk_refs_; }
  /// What the walk mode measured at the last tick (CoM, soles from the model, sole forces).
  const behaviour::WalkingMeasurement& WalkMeasured() const { return walk_measured_; }
  /// The step behaviour itself (its recovery-step counters and decisions: traces and tests).
  const behaviour::WalkingController& Walking() const { return *walking_; }
  /// The feet the estimator holds fixed (walk mode: the loaded soles whose
  /// measured CoP is estimator_edge_margin_m inside the whole sole).
  const std::array<bool, 2>& EstimatorFeet() const { return foot_in_contact_; }
  /// Walks finished / refused (bad plan, planner failure) since the start.
  uint64_t WalksFinished() const { return walks_finished_; }
  uint64_t WalksRefused() const { return walks_refused_; }

  /// The CoP box the QP holds a sole's CoP in (sole frame, by
  /// behaviour::Index: a partial foothold's or a toe-off's cut, else the
  /// whole sole; NaN without that contact). Not used while the sole pivots
  /// (Outputs::pivoting: its line holds the CoP then).
  whole_body::SoleRectangle SoleCopBox(int side) const {
    const int c = side == 0 || side == 1 ? contact_[side] : -1;
    return wbc_->ContactCopBox(c);
  }
  const typename Wbc::Outputs& LastOutputs() const { return wbc_->outputs(); }
  /// The whole-body controller itself (its model terms, references: traces and tests).
  const Wbc& WholeBody() const { return *wbc_; }
  /// The same, for diagnostics between ticks that use its scratch (Wbc::ForEachCostTerm).
  Wbc& WholeBodyForDiagnostics() { return *wbc_; }
  const WholeBodyRobotStatistics& Statistics() const { return stats_; }
  const Estimator& BaseEstimator() const { return *estimator_; }
  /// The q, v the last QP tick used.
  const model::ConfigVector<Model, double>& LastConfiguration() const { return q_; }
  /// The balance references of the last tick (valid only with dcm_balance).
  const behaviour::StandReferences& StandRefs() const { return stand_refs_; }
  /// The CoM, momentum and sole poses of the last tick (from the model update).
  const behaviour::StandMeasurement& StandMeasured() const { return stand_measured_; }
  bool DcmBalance() const { return dcm_balance_; }

 private:
  bool ReadJoints(const RobotInput& input);
  bool UpdateBase(const RobotInput& input);
  void StartReferences();
  void SetReferences();
  void SetWalkReferences(const RobotInput& input);
  bool StartWalk(const RobotInput& input);
  void EndWalk();
  void MeasureForWalk(const RobotInput& input);
  void SetSwingCompliance(int foot, bool touching);
  void UpdatePartialFootholds(const std::array<behaviour::FootContact, 2>& contacts);
  void ResetPartialFootholds();  // both soles' boxes whole, their rules' state cleared
  void ApplyContacts(const std::array<behaviour::FootContact, 2>& contacts);
  /// The toe-off contact modes as the WBC's sole contacts (toe_off.hpp):
  /// a toe strip CoP box, then the pivot about the toe edge.
  void ApplyToeOff(const behaviour::WalkingReferences& r);
  /// Back to flat soles: no pivot, the partial foothold's box or the whole one.
  void EndToeOff(int foot);
  void ApplyEdgeContacts(const behaviour::WalkingReferences& r);
  /// The weight-distribution task in the transfers, from the CMP
  /// (transfer_split.hpp; WalkingConfig::transfer_split_weight > 0).
  void ApplyTransferSplit(const behaviour::WalkingReferences& r);
  void RestoreFootholdCopBox(int foot);
  void Emit(std::vector<hal::JointCommand>& commands, bool safe);

  WholeBodyRobotSetup<Model> setup_;
  std::array<int, kNj> can_index_;
  const char* config_error_ = nullptr;
  std::unique_ptr<Wbc> wbc_;
  std::unique_ptr<Estimator> estimator_;
  std::unique_ptr<output::JointSetpointStage<Model>> output_;
  output::TorqueLead<kNj> tau_lead_;  // the force loops' lag (setup tau_lead_s)
  std::unique_ptr<model::Data<Model, double>> data_;
  int task_com_ = -1, task_torso_ = -1, task_posture_ = -1, task_split_ = -1;
  int task_linear_momentum_ = -1, task_angular_momentum_ = -1;
  bool dcm_balance_ = false;
  behaviour::StandBehaviour stand_;
  behaviour::StandReferences stand_refs_{};
  behaviour::StandMeasurement stand_measured_{};
  void MeasureForStand();
  void MeasureAtStart();
  void ApplyStandSupport();
  std::array<double, 2> sole_force_sensor_N_{};  // this tick's sole sensors' normal forces (NaN: invalid)
  std::array<behaviour::SoleWrenchSample, 2> sole_wrench_{};  // this tick's sole sensors' samples
  double stand_com_height_m_ = 0.0;  // the stand's CoM height over the soles at its start
  // Walking.
  BehaviourMode mode_ = BehaviourMode::kStand;
  bool walk_requested_ = false;
  WalkCommand walk_command_{};
  behaviour::FootstepPlan walk_plan_{};
  std::unique_ptr<behaviour::WalkingController> walking_;  // ~360 KiB: allocated once, in the constructor
  behaviour::WalkingMeasurement walk_measured_{};
  behaviour::WalkingReferences walk_refs_{};
  std::array<bool, 2> foot_in_contact_{true, true};
  std::array<behaviour::PartialFoothold, 2> partial_foothold_{};  // the stance soles' CoP boxes
  std::array<Eigen::Vector2d, 2> sole_cop_measured_S_{};  // this tick's sole F/T CoPs, sole frames (NaN: none)
  std::array<Eigen::Vector3d, 2> sole_w_W_{};  // the soles' angular velocities (model update, world axes)
  std::array<behaviour::CopBox, 2> sole_box_S_{};  // the whole soles (configuration), sole frames
  std::array<behaviour::CopBox, 2> cop_box_S_{};   // the QP's CoP boxes (CopRectangleOf: less cop_margin)
  // Toe-off: the contact mode each sole contact was given last, and the
  // sole's orientation when its toe-off began (the toe pitch's reference).
  std::array<behaviour::ContactMode, 2> toe_mode_{behaviour::ContactMode::kFull, behaviour::ContactMode::kFull};
  std::array<Eigen::Matrix3d, 2> toe_off_R_WS_start_{Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  std::array<behaviour::SoleEdgeContact, 2> edge_contact_{};  // soles on an edge (edge_contact.hpp)
  behaviour::TransferSplit transfer_split_{};                  // the transfers' weight split (transfer_split.hpp)
  std::array<bool, 2> edge_pivot_set_{false, false};          // ... whose contact is that edge now
  std::array<bool, 2> other_sole_narrowed_{false, false};     // ... the CoP box of the sole beside one
  int task_swing_[2] = {-1, -1};
  int task_pelvis_ = -1;  // the pelvis orientation, walk mode only
  int contact_[2] = {-1, -1};
  int knee_joint_[2] = {-1, -1}, ankle_joint_[2] = {-1, -1};
  uint64_t walks_finished_ = 0, walks_refused_ = 0;
  uint64_t ticks_started_ = 0, walk_start_tick_ = 0;
  int left_sole_ = -1, right_sole_ = -1;
  JointVector q_j_ = JointVector::Zero(), qd_j_ = JointVector::Zero();
  std::array<bool, kNj> faulted_{};
  model::ConfigVector<Model, double> q_ = model::ConfigVector<Model, double>::Zero();
  model::TangentVector<Model, double> v_ = model::TangentVector<Model, double>::Zero();
  bool started_ = false;
  Eigen::Vector3d p_W_left_sole_ = Eigen::Vector3d::Zero(), p_W_right_sole_ = Eigen::Vector3d::Zero();
  double com_height_ = 0.0;
  double com_height_offset_ = 0.0;
  Eigen::Vector2d com_offset_ = Eigen::Vector2d::Zero();
  Eigen::Matrix3d R_torso_ = Eigen::Matrix3d::Identity();
  std::array<hal::JointCommand, kNj> model_commands_{};
  WholeBodyRobotStatistics stats_;
};

}  // namespace wbc::central
