#pragma once
// The step behaviour (Hopkins et al. 2015, IV-B): footstep plan in, balance
// and motion references for the whole-body controller out.
//
// At every step onset (each double support, kStepStart) the time-varying
// DCM plan is rebuilt over a horizon of `horizon_steps` steps from the
// measured feet (IV-B.1: explicit CoP and vertical CoM trajectories, then
// reverse-time integration; the horizon ends as if the robot stopped after
// its last step, whose influence on the present decays like
// exp(-omega * horizon)). In between, every tick: the state machine
// (Fig. 4), the DCM tracker (II-B) giving the VRP and the momentum rate
// objectives (19), the swing-foot trajectory with Feng's swing-foot
// integrator (Feng V-A.1, eq. 4), the pelvis orientation (minimum jerk to
// the heading between the feet), the contact states with their ramps.
//
// Where Hopkins uses MPC over a short preview window to meet the initial
// boundary condition of a new plan, this controller shifts the first CoP
// point of the plan (the DCM at t = 0 is linear in it) so that the plan
// starts at the measured DCM (first step) or at the running reference
// (later steps), within max_initial_cop_shift_m; whatever is left is blended
// from the old reference into the new plan with exp(-t/replan_blend_s) (the
// blended reference's VRP follows from (4)), and the tracker absorbs the
// rest. That substitution is this implementation's, not the paper's.
//
// Fixed capacity, no heap after construction (the object holds the ~360 KiB
// DCM plan: keep it static or allocate it once at start-up).
#include <array>
#include <cstdint>
#include <limits>

#include "control/behaviour/feng_integrators.hpp"
#include "control/behaviour/footstep_plan.hpp"
#include "control/behaviour/min_jerk.hpp"
#include "control/behaviour/step_state_machine.hpp"
#include "control/behaviour/swing_trajectory.hpp"
#include "control/behaviour/edge_contact.hpp"
#include "control/behaviour/partial_foothold.hpp"
#include "control/behaviour/recovery_step.hpp"
#include "control/behaviour/terrain_footholds.hpp"
#include "control/behaviour/toe_off.hpp"
#include "control/dcm/dcm_tracker.hpp"
#include "control/dcm/time_varying_dcm_planner.hpp"

namespace wbc::behaviour {

struct WalkingConfig {
  double mass_kg = 61.0;
  double gravity_mps2 = 9.81;
  double com_height_m = 0.85;       // CoM above the CoP's ground height
  int horizon_steps = 3;
  double plan_dt_s = 0.01;
  double final_hold_s = 2.0;        // rest segment closing the plan
  double cop_heel_to_toe_m = 0.0;   // single support CoP moves from -this to +this along the sole's x
  double replan_blend_s = 0.2;      // 0: no blend
  double max_initial_cop_shift_m = 0.1;  // initial-condition shift of the first CoP point; 0: off
  // A replan (heel strike) starts its CoP at the running reference's VRP
  // and reaches the new plan's first CoP point (shifted for the initial
  // DCM) over this long a bridge segment, instead of jumping to it: the
  // jump was the commanded CoP's own 15-60 mm step at every heel strike
  // (docs/balance-walking.md, "CoP tracking through touchdowns (session 7)").
  // 0: off (the plan starts at its first CoP point).
  double replan_vrp_bridge_s = 0.0;
  // The walk's first plan starts at the standing VRP, under the CoM, and
  // reaches its (shifted) first CoP point over this long a bridge: without
  // it the commanded CoP steps 44-50 mm sideways in the walk's first tick
  // and the measured one takes 30 ms to follow. 0.2 s takes THOR's gait's
  // largest CoP error outside the heel strikes from 49.9 to 13.1 mm, but it
  // moves every later step, and the unmodelled 1 cm step then stands on 5
  // of 10 seeds instead of 10: off by default (docs/balance-walking.md,
  // "The walk's start and the force loops' lag (session 15)"). Standing
  // still there is no hurry: the first transfer lasts min_first_transfer_s.
  // 0: the first plan uses replan_vrp_bridge_s as well.
  double start_vrp_bridge_s = 0.0;
  double min_first_transfer_s = 1.0;     // the first double support from standing lasts at least this
  bool hold_plan_while_late = false;     // the DCM plan's clock stops while a swing is past its nominal end
  double touchdown_speed_mps = 0.05;
  double max_extension_m = 0.05;
  bool swing_integrator = true;
  double swing_integrator_gain_per_s = 2.0;
  double swing_integrator_limit_m = 0.03;
  dcm::DcmTrackerGains tracker{};
  StepMachineConfig machine{};
  // What the machine's toe-off contact modes become in the whole-body QP
  // (toe_off.hpp; applied by the whole-body pipeline).
  ToeOffConfig toe_off{};
  // Unmodelled terrain: at each lift-off the footholds ahead (the swing's
  // own included) are moved onto the ground plane under the stance sole.
  TerrainFootholdConfig terrain{};
  // Touchdown compliance: once the swinging sole carries touchdown_force_N
  // (after heel_strike_earliest_fraction of the swing, before the heel
  // strike's threshold), the references say so (swing_touching) and the
  // whole-body pipeline scales the stiffness of the swing task's roll and
  // pitch rows by touchdown_tilt_stiffness_scale, so that the sole tilts
  // onto what it hit instead of being held level. 0 N: off.
  // touchdown_tilt_rad > 0: and only once the measured sole is tilted this
  // much against the swing's reference orientation (it hit something not
  // parallel to it; a flat landing keeps the stiff sole). Latched for the
  // rest of the swing.
  double touchdown_force_N = 30.0;
  double touchdown_tilt_stiffness_scale = 0.0;
  double touchdown_tilt_rad = 0.0;
  // The whole-body pipeline's state estimator uses a foot as a fixed point
  // only while its sole carries this (LoadedContacts, estimator_contacts.hpp):
  // an unloaded landed foot slides. 0 N: every foot not swinging.
  double estimator_contact_force_N = 200.0;
  // ... and while its measured CoP is this far inside its sole (0: not looked at).
  double estimator_edge_margin_m = 0.01;
  // A landed sole on an edge: its CoP box shrinks to the supported part
  // (partial_foothold.hpp; the whole-body pipeline applies it).
  PartialFootholdConfig partial_foothold{};
  // A sole loaded on its toe or heel edge while tilted against its ground:
  // its QP contact becomes that edge, the rotation driven flat
  // (edge_contact.hpp; the whole-body pipeline applies it).
  EdgeContactConfig edge_contact{};
  // The double support's weight split from the DCM law's CMP
  // (transfer_split.hpp; the whole-body pipeline applies it): the weight of
  // the pipeline's weight-distribution task meanwhile; 0: off, the QP
  // shares the load between the soles as its regularisation likes. Off:
  // with it and the VRP bridge THOR's lift-offs are tracked to 6.6 mm
  // instead of 42.8, but the 1.0 s steps' DCM error grows 28.9 -> 36.9 mm
  // (docs/balance-walking.md, "The transfer's weight split").
  double transfer_split_weight = 0.0;
  // A recovery step at a lift-off whose stance sole cannot hold the measured
  // DCM: a shorter swing to a foothold moved with the DCM error
  // (recovery_step.hpp). On by default since session 8: walk_step_up stands
  // on 5 of 5 seeds (3 of 5 without), the edge at 0.35 m on 2 of 3 (3 of 3
  // without; 3 of 3 since the partial-foothold fix of session 9), every
  // flat, slope and balance-board walk unchanged (docs/unmodelled-terrain.md,
  // "A recovery step after a bad landing"). Its stance test keeps 30 mm off
  // the CoP box's edges (session 9; 10 mm before): a sole held with its CoP
  // nearer its edge than that rolls, and the 1.5 cm step's seed 3 stands
  // with it (the whole 1-2 cm family, 32 runs, stands; flat walks and pushes
  // while walking unchanged: docs/unmodelled-terrain.md, "The stance test's margin").
  RecoveryStepConfig recovery{.enabled = true, .stance_margin_m = 0.03};
};

struct WalkingMeasurement {
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();
  Eigen::Vector3d k_WCom = Eigen::Vector3d::Zero();  // angular momentum about the CoM
  std::array<SolePose, 2> sole{};                    // forward kinematics, by Index(Foot)
  std::array<double, 2> sole_force_z_N{};
  std::array<double, 2> knee_pitch_rad{};
  std::array<double, 2> ankle_pitch_rad{};
  std::array<double, 2> toe_pitch_rad{};
  // The sole rests on its area (loaded, its measured CoP inside it, no edge
  // of the ground under it seen): its pose is an estimate of the ground
  // there (terrain footholds). A sole on an edge is tilted by the edge, and
  // only the point it rests on, its measured CoP, is on the ground.
  std::array<bool, 2> sole_on_ground = {true, true};
  std::array<Eigen::Vector2d, 2> sole_cop_S = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // sole frame
};

struct WalkingReferences {
  StepPhase phase = StepPhase::kIdle;
  int step = 0;
  Foot swing_foot = Foot::kLeft;
  std::uint32_t events = 0;
  dcm::DcmReference dcm{};             // the (blended) DCM reference
  dcm::DcmTrackerOutput momentum{};    // desired VRP, eCMP, l'_d, k'_d (19)
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();  // CoM reference
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();
  bool swing_active = false;
  SwingState swing{};                   // the swing foot (with Feng's integrator), in SS
  bool swing_touching = false;          // the swing sole touched something (touchdown_force_N)
  OrientationState pelvis{};
  std::array<FootContact, 2> contacts{};
  bool hold_toe_pitch = false;
  bool valid = false;
};

enum class WalkingStatus : std::uint8_t { kOk, kBadPlan, kBadMeasurement, kPlannerFailed, kNotStarted };
const char* ToString(WalkingStatus status);

class WalkingController {
 public:
  WalkingStatus Start(const FootstepPlan& plan, const WalkingMeasurement& measured, const WalkingConfig& config);
  /// One tick; false (references hold their last valid values, valid = false)
  /// when not started, on bad measurements or when a replan fails.
  bool Tick(const WalkingMeasurement& measured, double dt_s, WalkingReferences& out);

  const dcm::TimeVaryingDcmPlanner& Planner() const { return planner_; }
  WalkingStatus LastStatus() const { return status_; }
  std::uint32_t Replans() const { return replans_; }
  /// Footholds moved onto the measured terrain (TerrainFootholdConfig), since Start().
  std::uint32_t FootholdsAdapted() const { return footholds_adapted_; }
  /// Recovery steps taken (RecoveryStepConfig), since Start().
  std::uint32_t RecoverySteps() const { return recovery_steps_; }
  /// Lift-off replans (RecoveryStepConfig::liftoff_replan_distance_m, recovery steps), since Start().
  std::uint32_t LiftOffReplans() const { return lift_off_replans_; }
  /// The recovery decision at the last lift-off (recover = false: the step as planned).
  const RecoveryStepDecision& LastRecovery() const { return last_recovery_; }
  /// The recovery test of this tick, whether it recovered or not (its
  /// excess: > 0 the stance cannot hold the DCM), at a lift-off and on each
  /// tick of the mid-swing window; NaN on a tick it did not run.
  double RecoveryTestExcess() const { return recovery_test_excess_m_; }
  /// The footstep plan as it is now (footholds adapted to the terrain).
  const FootstepPlan& Plan() const { return machine_.Plan(); }
  /// The horizontal shift of the first CoP point that met the initial condition at the last replan.
  Eigen::Vector2d InitialCopShift() const { return initial_cop_shift_; }

 private:
  /// single_support: at a lift-off, the plan starts with the step's single
  /// support on the measured stance sole (no transfer segment).
  /// first_swing_s > 0: that single support's duration (the rest of a swing under way).
  /// from_measured: start at the measured DCM, not the running reference (the
  /// first plan always does; after a recovery step the reference knew nothing of it).
  WalkingStatus Replan(const WalkingMeasurement& measured, int step, bool single_support = false,
                       double first_swing_s = -1.0, bool from_measured = false);
  SwingParameters SwingParametersOf(const Footstep& step, double duration_s) const;
  bool MeasurementFinite(const WalkingMeasurement& m) const;
  void AdaptFootholds(const WalkingMeasurement& measured, int step);
  void NoteSettledSoles(const WalkingMeasurement& measured, const StepMachineOutput& mo);
  /// t_swing_s: the time since the lift-off (0: at it). True when the step became a recovery step.
  bool DecideRecovery(const WalkingMeasurement& measured, int step, double t_swing_s);
  // The recovery swing's horizontal reference offset (retarget_in_swing), added to the swing trajectory.
  Eigen::Vector2d RecoverySwingOffset(const WalkingMeasurement& measured, double t_s, double dt_s);

  WalkingConfig config_{};
  StepStateMachine machine_{};
  dcm::TimeVaryingDcmPlanner planner_{};
  dcm::DcmTracker tracker_{};
  dcm::DcmPlanRequest request_{};
  SwingTrajectory swing_{};
  SwingFootIntegrator swing_integrator_{};
  MinJerkOrientation pelvis_{};
  bool started_ = false;
  bool swing_touched_ = false;  // touchdown compliance latched in this swing
  double plan_time_s_ = 0.0;
  double last_dt_s_ = 0.0;
  Eigen::Vector3d blend_offset_ = Eigen::Vector3d::Zero();
  dcm::DcmReference last_dcm_{};
  WalkingReferences last_{};
  WalkingStatus status_ = WalkingStatus::kNotStarted;
  std::uint32_t replans_ = 0;
  std::uint32_t footholds_adapted_ = 0;
  std::uint32_t recovery_steps_ = 0;
  RecoveryStepDecision last_recovery_{};
  double recovery_test_excess_m_ = std::numeric_limits<double>::quiet_NaN();
  bool recovering_ = false;          // the swing under way is a recovery step
  RecoveryStepInput recovery_in_{};    // its lift-off input (the planned foothold, the plan's touchdown DCM)
  Eigen::Vector2d recovery_offset_W_ = Eigen::Vector2d::Zero();  // filtered foothold move since the lift-off
  std::array<SolePose, 2> plan_feet_{};  // the measured feet the last replan started from
  std::uint32_t lift_off_replans_ = 0;
  double swing_t0_s_ = 0.0;  // the swing trajectory's start, in the single support's time
  double mid_swing_failing_s_ = 0.0;  // how long the stance has failed the recovery test in this swing
  FootstepPlan planned_{};  // the plan as given (flat-ground footholds)
  // Each sole's normal (its +z axis in world) as its landing settled: followed
  // while its contact ramp is below full (the start's feet: at Start). A
  // stance sole whose normal has turned from it by lift-off rocked on an edge
  // under it, and its tilt is no ground (TerrainFootholdConfig::rock_tilt_rad).
  std::array<Eigen::Vector3d, 2> settled_n_W_ = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
  Eigen::Vector2d initial_cop_shift_ = Eigen::Vector2d::Zero();
};

}  // namespace wbc::behaviour
