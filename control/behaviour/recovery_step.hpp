#pragma once
// A recovery step: do not commit to a single support whose stance foot
// cannot hold the measured DCM.
//
// At a lift-off the stance sole is all the CoP has until the swing lands.
// The DCM error e = xi_measured - xi_ref grows as e' = omega (e - dp), dp the
// CoP's offset from the plan's: it stops growing only if the stance sole can
// put its CoP at p_hold = p_ref + e (the plan's CoP plus the error). When
// p_hold lies outside the stance's CoP box (inset by stance_margin_m), the
// error will grow for the whole swing (THOR's gait: a 2.8 s swing, omega
// ~3.4 1/s: 71 mm at the lift-off is metres at the touchdown), so the step is
// changed (capture-point stepping, Pratt et al. 2006; step adjustment as in
// Englsberger's DCM walking):
//
//  * timing: the swing lasts at most min_swing_s (it lands sooner, before the
//    error has grown);
//  * place: the foothold moves by foothold_gain times the DCM error predicted
//    at that touchdown, with the stance CoP held at the nearest point of its
//    box, xi_T = p_sat + exp(omega T) (xi_m - p_sat), against where the plan
//    has the DCM at its own touchdown: the foot keeps the plan's offset from
//    the DCM. The foothold is clamped to a kinematic reach box in the stance
//    sole's yaw frame (y signed towards the swing side, reach_y_min_m > 0:
//    never across the stance foot's inner side).
//
// Pure function of plain data, no heap, no loops beyond the box's 2 axes.
#include <Eigen/Core>

#include "control/behaviour/footstep_plan.hpp"
#include "control/behaviour/partial_foothold.hpp"

namespace wbc::behaviour {

struct RecoveryStepConfig {
  bool enabled = false;
  double stance_margin_m = 0.01;  // p_hold must be this far inside the stance's CoP box
  double min_swing_s = 0.7;       // the recovery swing's duration (at most the planned one)
  double foothold_gain = 1.0;     // share of the predicted DCM error the foothold moves by (0: timing only)
  // The swing sole's reach (its origin), stance sole yaw frame, y towards the swing side.
  double reach_x_min_m = -0.3;
  double reach_x_max_m = 0.4;
  double reach_y_min_m = 0.15;
  double reach_y_max_m = 0.4;
  // During the recovery swing the foothold follows the measured DCM (the
  // same prediction over the swing time left), low-passed with this time
  // constant, until this fraction of the swing or a touchdown; then it stays.
  bool retarget_in_swing = true;
  double retarget_filter_s = 0.05;
  double retarget_until_fraction = 0.8;
  // The heel strike that ends a recovery swing replans from the measured
  // DCM (as the first step does) instead of the running reference, which
  // the recovery has left.
  bool replan_from_measured = true;
  // With the recovery on, a lift-off also replans the DCM (from the single
  // support on) when the stance sole is this far from where the last replan
  // had it (a landed sole that slid: the plan's CoP is no longer on it), and
  // at every recovery step (through its new foothold and timing). 0: only
  // at recovery steps.
  double liftoff_replan_distance_m = 0.02;
  // The same test runs on every tick of a single support until this
  // fraction of its swing (a DCM that runs off the stance sole after the
  // lift-off: a sole rolling over, a push): then the swing under way becomes
  // a recovery step from there on. 0: at lift-offs only.
  double mid_swing_until_fraction = 0.5;
  // ... and only once the stance has failed the test this long in a row
  // (against the estimated DCM's 10-20 ms jumps on a rocking sole). 0: at
  // once. 0.1 s was measured no help (walk_step_up with the edge at 0.35 m:
  // 0 of 3 either way) and it let the LIPM test's mid-swing push diverge.
  double mid_swing_persist_s = 0.0;
  // The stance soles' CoP boxes (sole frames, by Index(Foot)); the whole-body
  // pipeline fills them from its contacts. An empty box (x_max <= x_min): no recovery.
  std::array<CopBox, 2> stance_cop_box_S{};
};

struct RecoveryStepInput {
  SolePose stance_W;             // the measured stance sole
  Foot swing_foot = Foot::kLeft;
  SolePose target_W;             // the swing's foothold as planned (terrain-adapted)
  double swing_duration_s = 0.0;  // as planned
  double omega = 0.0;             // the plan's DCM rate, 1/s
  Eigen::Vector2d xi_measured_W = Eigen::Vector2d::Zero();
  Eigen::Vector2d xi_ref_W = Eigen::Vector2d::Zero();
  Eigen::Vector2d cop_ref_W = Eigen::Vector2d::Zero();          // the plan's CoP (VRP) now
  Eigen::Vector2d xi_ref_touchdown_W = Eigen::Vector2d::Zero();  // the plan's DCM at its nominal touchdown
};

struct RecoveryStepDecision {
  bool recover = false;
  double excess_m = 0.0;          // how far p_hold is beyond the inset stance box (<= 0: it can hold; NaN: not tested)
  double swing_duration_s = 0.0;  // the swing to run
  SolePose target_W;              // the foothold to land on
  Eigen::Vector2d foothold_shift_W = Eigen::Vector2d::Zero();  // target_W - the planned one, horizontal, after the clamp
};

/// Off, or false input (non-finite, omega <= 0, empty box), gives recover =
/// false, the plan unchanged and excess_m NaN (nothing was tested).
RecoveryStepDecision DecideRecoveryStep(const RecoveryStepInput& in, const RecoveryStepConfig& config);

/// The recovery foothold for a touchdown `time_to_touchdown_s` from now (the
/// step's second half: the foothold moved with the DCM predicted then,
/// clamped to the reach box, on the planned sole's plane); `shift_W` gets its
/// horizontal move from in.target_W. The caller has checked the input
/// (DecideRecoveryStep said recover).
SolePose RecoveryFoothold(const RecoveryStepInput& in, const RecoveryStepConfig& config, double time_to_touchdown_s,
                          Eigen::Vector2d* shift_W);

}  // namespace wbc::behaviour
