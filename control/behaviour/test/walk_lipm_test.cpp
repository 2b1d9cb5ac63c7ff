// The step behaviour end to end on the point-mass test plant (lipm_plant.hpp):
// footstep plan -> time-varying DCM plan (replanned at every step onset) ->
// state machine (heel strikes from the plant's sole forces) -> DCM tracker
// -> plant with the CoP clamped to the support polygon. Every gait must
// finish on time with every foothold reached, the CoM at rest between the
// final feet and the DCM tracking its reference; the figures are printed.
// The tick (replans included) allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "control/behaviour/test/lipm_plant.hpp"
#include "control/behaviour/walking_controller.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::behaviour {
namespace {

constexpr double kDt = 0.002;  // 500 Hz

struct WalkResult {
  bool finished = false;
  double finish_time_s = 0.0;
  double nominal_time_s = 0.0;
  double dcm_error_max_m = 0.0;
  double dcm_error_rms_m = 0.0;
  double min_command_margin_m = 1e9;  // commanded CoP vs support boundary (negative: clamped)
  double min_cop_margin_m = 1e9;      // realised CoP vs the boundary
  double worst_foothold_error_m = 0.0;
  double final_com_error_m = 0.0;
  int heel_strikes = 0;
  int off_time_strikes = 0;
  int early_strikes = 0;
  int toe_shifts = 0, toe_pivots = 0;
  bool saw_toe_pivot_contact = false;
  std::size_t allocations = 0;
  double final_com_height_m = 0.0;
  double final_dcm_error_m = 0.0;
  double worst_time_s = 0.0, worst_margin_time_s = 0.0, max_initial_shift_m = 0.0;
  std::uint32_t replans = 0;
  std::uint32_t recovery_steps = 0;
  std::uint32_t footholds_adapted = 0;
  // The per-tick recovery test (RecoveryTestExcess): ticks it ran in single
  // support and in double support, and its largest excess.
  int recovery_tests_single = 0, recovery_tests_double = 0;
  double recovery_test_excess_max_m = -1e9;
  SolePose last_foothold{};  // the plan's last foothold at the end (adapted to the terrain)
  double max_vrp_jump_at_step_start_m = 0.0;  // horizontal VRP reference change in a step-onset tick
  double first_vrp_offset_m = 0.0;  // the walk's first reference VRP from the standing CoM (horizontal)
};

StanceFeet Standing(double width = 0.2) {
  StanceFeet s;
  s.sole[0].p_W = Eigen::Vector3d(0, 0.5 * width, 0);
  s.sole[1].p_W = Eigen::Vector3d(0, -0.5 * width, 0);
  return s;
}

struct Disturbance {
  bool straight_trailing_knee = false;  // the trailing knee at its soft limit in every later transfer
  Eigen::Vector3d bias_N = Eigen::Vector3d::Zero();   // constant force on the CoM, all the walk
  Eigen::Vector3d push_N = Eigen::Vector3d::Zero();   // a push of 0.1 s ...
  double push_time_s = -1.0;                          // ... starting then
  bool terrain_footholds = false;  // WalkingConfig::terrain.enabled
  double vrp_bridge_s = 0.0;       // WalkingConfig::replan_vrp_bridge_s
  double start_bridge_s = WalkingConfig{}.start_vrp_bridge_s;  // WalkingConfig::start_vrp_bridge_s
  bool recovery_step = false;      // WalkingConfig::recovery, on the plant's soles
  double measured_sole_roll_rad = 0.0;  // every measured sole rolled by this (the plant's stay level)
  bool soles_on_ground = true;          // WalkingMeasurement::sole_on_ground, both soles
  Eigen::Vector2d sole_cop_S = Eigen::Vector2d::Zero();  // WalkingMeasurement::sole_cop_S, both soles
  // The sole that landed measured pitched by this (toe down) from
  // rock_after_s into each later transfer on: from 0.3 s its landing ramp is
  // long full (a sole tipping over an edge); from its start (< 0) it settles
  // pitched (a sole on a slope).
  double rock_pitch_rad = 0.0;
  double rock_after_s = 0.3;
};

WalkResult Walk(const FootstepPlan& plan, const StanceFeet& start, const char* name, bool count_allocations = false,
                double platform_x = 1e9, double platform_height = 0.0, const Disturbance& disturbance = {}) {
  WalkingConfig config;
  config.com_height_m = 0.85;
  config.terrain.enabled = disturbance.terrain_footholds;
  config.replan_vrp_bridge_s = disturbance.vrp_bridge_s;
  config.start_vrp_bridge_s = disturbance.start_bridge_s;
  auto controller = std::make_unique<WalkingController>();
  test_plant::LipmPlant plant;
  plant.sole = start.sole;
  plant.platform_x = platform_x;
  plant.platform_height = platform_height;
  config.recovery.enabled = disturbance.recovery_step;
  const CopBox sole_box{-plant.half_length, plant.half_length, -plant.half_width, plant.half_width};
  config.recovery.stance_cop_box_S = {sole_box, sole_box};
  plant.p = Eigen::Vector3d(MidFeet(start.sole[0], start.sole[1]).p_W.x(), MidFeet(start.sole[0], start.sole[1]).p_W.y(),
                            config.com_height_m);
  WalkingMeasurement m;
  auto measure = [&]() {
    m.p_WCom = plant.p;
    m.v_WCom = plant.v;
    m.sole = plant.sole;
    m.sole_force_z_N = plant.force_z;
    m.knee_pitch_rad = {0.6, 0.6};  // inside the soft limits: no toe-off on the point mass
    m.ankle_pitch_rad = {0.0, 0.0};
    for (SolePose& sole : m.sole) {
      sole.q_W = sole.q_W * Eigen::Quaterniond(Eigen::AngleAxisd(disturbance.measured_sole_roll_rad, Eigen::Vector3d::UnitX()));
    }
    m.sole_on_ground = {disturbance.soles_on_ground, disturbance.soles_on_ground};
    m.sole_cop_S = {disturbance.sole_cop_S, disturbance.sole_cop_S};
  };
  plant.force_z = {0.5 * plant.mass_kg * plant.gravity, 0.5 * plant.mass_kg * plant.gravity};
  measure();
  EXPECT_EQ(controller->Start(plan, m, config), WalkingStatus::kOk);
  const double first_shift = controller->InitialCopShift().norm();
  WalkResult r;
  for (int i = 0; i < plan.num_steps; ++i) r.nominal_time_s += plan[i].transfer_duration_s + plan[i].swing_duration_s;
  r.nominal_time_s += plan.final_transfer_duration_s;
  r.nominal_time_s += std::max(0.0, config.min_first_transfer_s - plan[0].transfer_duration_s);  // stretched first transfer
  double sum_sq = 0.0;
  int samples = 0;
  WalkingReferences ref;
  std::unique_ptr<wbc::testing::AllocationCounter> counter;
  if (count_allocations) counter = std::make_unique<wbc::testing::AllocationCounter>();
  const int max_ticks = static_cast<int>((r.nominal_time_s + 5.0) / kDt);
  Eigen::Vector2d last_vrp = Eigen::Vector2d::Constant(std::nan(""));
  double transfer_time_s = 0.0;
  for (int k = 0; k < max_ticks; ++k) {
    measure();
    if (disturbance.rock_pitch_rad != 0.0 && ref.phase == StepPhase::kDoubleSupport && ref.step >= 1 &&
        ref.step < plan.num_steps && transfer_time_s > disturbance.rock_after_s) {
      Eigen::Quaterniond& q = m.sole[static_cast<std::size_t>(Index(Other(plan[ref.step].swing_foot)))].q_W;
      q = q * Eigen::Quaterniond(Eigen::AngleAxisd(disturbance.rock_pitch_rad, Eigen::Vector3d::UnitY()));
    }
    if (disturbance.straight_trailing_knee && ref.phase == StepPhase::kDoubleSupport && ref.step >= 1 &&
        ref.step < plan.num_steps) {
      m.knee_pitch_rad[static_cast<std::size_t>(Index(plan[ref.step].swing_foot))] = 0.05;
    }
    if (!controller->Tick(m, kDt, ref)) {
      ADD_FAILURE() << name << ": tick " << k << " invalid";
      break;
    }
    transfer_time_s = (ref.events & kStepStart) != 0u ? 0.0 : transfer_time_s + kDt;
    if (const double x = controller->RecoveryTestExcess(); std::isfinite(x)) {
      ++(ref.phase == StepPhase::kSingleSupport ? r.recovery_tests_single : r.recovery_tests_double);
      r.recovery_test_excess_max_m = std::max(r.recovery_test_excess_max_m, x);
    }
    // Standing still, the VRP is under the CoM: where the walk's first
    // commanded CoP should start.
    if (k == 0) r.first_vrp_offset_m = (ref.dcm.p_WVrp.head<2>() - m.p_WCom.head<2>()).norm();
    if ((ref.events & kStepStart) != 0u && k > 0) {
      r.max_vrp_jump_at_step_start_m = std::max(r.max_vrp_jump_at_step_start_m, (ref.dcm.p_WVrp.head<2>() - last_vrp).norm());
    }
    last_vrp = ref.dcm.p_WVrp.head<2>();
    const double t = (k + 1) * kDt;
    Eigen::Vector3d f_ext = disturbance.bias_N;
    if (t >= disturbance.push_time_s && t < disturbance.push_time_s + 0.1) f_ext += disturbance.push_N;
    plant.Step(ref.momentum.p_WCmp, ref.momentum.f_W.z(), f_ext, ref.contacts, kDt);
    if (ref.swing_active) plant.MoveFoot(ref.swing_foot, ref.swing.p_W, ref.swing.R_W);
    if ((ref.events & kToeOffShift) != 0u) ++r.toe_shifts;
    if ((ref.events & kToeOffPivot) != 0u) ++r.toe_pivots;
    for (const FootContact& c : ref.contacts) {
      if (c.mode == ContactMode::kToePivot) r.saw_toe_pivot_contact = true;
    }
    if ((ref.events & (kHeelStrikeEarly | kHeelStrikeOnTime | kHeelStrikeLate)) != 0u) {
      ++r.heel_strikes;
      if ((ref.events & kHeelStrikeOnTime) == 0u) ++r.off_time_strikes;
      if ((ref.events & kHeelStrikeEarly) != 0u) ++r.early_strikes;
      // The foot that just landed is at its foothold.
      const Footstep& s = plan[ref.step - 1];
      r.worst_foothold_error_m = std::max(r.worst_foothold_error_m,
                                          (plant.sole[static_cast<std::size_t>(Index(s.swing_foot))].p_W - s.target.p_W).norm());
    }
    const double e = (plant.Dcm(ref.dcm.omega) - ref.dcm.xi).head<2>().norm();
    if (e > r.dcm_error_max_m) r.worst_time_s = (k + 1) * kDt;
    r.dcm_error_max_m = std::max(r.dcm_error_max_m, e);
    if (plant.command_margin < r.min_command_margin_m) r.worst_margin_time_s = (k + 1) * kDt;
    if ((ref.events & kStepStart) != 0u) {
      const Eigen::Vector2d sh = controller->InitialCopShift();
      r.max_initial_shift_m = std::max(r.max_initial_shift_m, sh.norm());
    }
    sum_sq += e * e;
    ++samples;
    r.min_command_margin_m = std::min(r.min_command_margin_m, plant.command_margin);
    Eigen::Vector2d unused;
    r.min_cop_margin_m = std::min(r.min_cop_margin_m, test_plant::SignedDistance(plant.SupportPolygon(), plant.cop.head<2>(), &unused));
    if (ref.phase == StepPhase::kDone && !r.finished) {
      r.finished = true;
      r.finish_time_s = (k + 1) * kDt;
      break;
    }
  }
  if (counter) r.allocations = counter->Count();
  r.replans = controller->Replans();
  r.recovery_steps = controller->RecoverySteps();
  r.footholds_adapted = controller->FootholdsAdapted();
  r.last_foothold = controller->Plan()[controller->Plan().num_steps - 1].target;
  r.final_dcm_error_m = (plant.Dcm(ref.dcm.omega) - ref.dcm.xi).head<2>().norm();
  r.dcm_error_rms_m = std::sqrt(sum_sq / std::max(samples, 1));
  // The CoM comes to rest between the final feet (after the hold segment it
  // would be exactly there; at "done" the final transfer just ended).
  const SolePose mid = MidFeet(plant.sole[0], plant.sole[1]);
  r.final_com_error_m = (plant.p.head<2>() - mid.p_W.head<2>()).norm();
  r.final_com_height_m = plant.p.z() - mid.p_W.z();
  std::printf("[walk %-22s] steps %2d  time %.2f s (nominal %.2f)  DCM error max %.2f mm rms %.2f mm  "
              "min CoP margin: commanded %+.1f mm, realised %+.1f mm  foothold error %.2f mm  CoM-mid %.1f mm\n",
              name, plan.num_steps, r.finish_time_s, r.nominal_time_s, 1e3 * r.dcm_error_max_m, 1e3 * r.dcm_error_rms_m,
              1e3 * r.min_command_margin_m, 1e3 * r.min_cop_margin_m, 1e3 * r.worst_foothold_error_m,
              1e3 * r.final_com_error_m);
  std::printf("    worst DCM error at %.3f s, worst command margin at %.3f s, largest initial CoP shift %.1f mm (first: %.1f mm)\n",
              r.worst_time_s, r.worst_margin_time_s, 1e3 * r.max_initial_shift_m, 1e3 * first_shift);
  return r;
}

void ExpectWalked(const WalkResult& r, int steps, double dcm_max_m) {
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.heel_strikes, steps);
  EXPECT_EQ(r.off_time_strikes, 0);
  EXPECT_NEAR(r.finish_time_s, r.nominal_time_s, 0.05);
  EXPECT_LT(r.worst_foothold_error_m, 2e-3);  // Feng (4) sees the one-tick lag of the foot
  EXPECT_LT(r.dcm_error_max_m, dcm_max_m);
  EXPECT_GE(r.min_cop_margin_m, -1e-9);  // the plant never leaves its support (by construction) ...
  EXPECT_GT(r.min_command_margin_m, 0.0);  // ... and the controller never asked it to
  EXPECT_LT(r.final_com_error_m, 0.03);
}

/// THOR's step timing (Hopkins V-B: 3.5 s steps, 0.7 s of them double support).
GaitTiming ThorTiming() {
  GaitTiming timing;
  timing.transfer_duration_s = 0.7;
  timing.swing_duration_s = 2.8;
  return timing;
}

/// The slab tests' walk: 6 strides of 0.25 m, 0.4 s transfers, 1.2 s swings,
/// 0.05 m apex, whose footholds past x = 0.4 m lie on (or over) the slab.
FootstepPlan SlabWalkPlan() {
  GaitTiming timing;
  timing.transfer_duration_s = 0.4;
  timing.swing_duration_s = 1.2;
  timing.swing_apex_m = 0.05;
  FootstepPlan plan;
  EXPECT_TRUE(WalkStraight(Standing(), 6, 0.25, timing, plan));
  return plan;
}

TEST(BehaviourWalkLipm, ThorGaitTenSteps) {
  // Hopkins V-B: 0.175 m stride, 3.5 s steps, 0.09 m apex.
  GaitTiming timing = ThorTiming();
  timing.swing_apex_m = 0.09;
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 10, 0.175, timing, plan));
  const WalkResult r = Walk(plan, Standing(), "THOR 0.175 m / 3.5 s", true);
  ExpectWalked(r, 10, 0.002);
  EXPECT_EQ(r.allocations, 0u);
}

TEST(BehaviourWalkLipm, FastStrides) {
  // 0.3 m strides at 1.0 s per step.
  GaitTiming timing;
  timing.transfer_duration_s = 0.2;
  timing.swing_duration_s = 0.8;
  timing.swing_apex_m = 0.06;
  timing.final_transfer_duration_s = 1.0;
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 10, 0.3, timing, plan));
  ExpectWalked(Walk(plan, Standing(), "0.3 m / 1.0 s"), 10, 0.005);
}

TEST(BehaviourWalkLipm, BackwardsSidewaysAndTurning) {
  GaitTiming timing;
  timing.transfer_duration_s = 0.4;
  timing.swing_duration_s = 1.0;
  timing.swing_apex_m = 0.05;
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 6, -0.15, timing, plan));
  ExpectWalked(Walk(plan, Standing(), "backwards 0.15 m"), 6, 0.005);
  ASSERT_TRUE(WalkSideways(Standing(), 3, 0.1, timing, plan));
  ExpectWalked(Walk(plan, Standing(), "sideways 0.1 m"), 6, 0.005);
  ASSERT_TRUE(TurnInPlace(Standing(), std::numbers::pi / 2, 0.3, timing, plan));
  ExpectWalked(Walk(plan, Standing(), "turn 90 deg"), 12, 0.005);
}

TEST(BehaviourWalkLipm, ThorGaitWithABiasForceAndASidewaysPush) {
  // A constant 5 N pull forward (a model error the DCM integral must take up:
  // k_Xi I = f a / (m c), 0.03 m s, inside the 0.05 m s anti-windup limit; a
  // 15 N pull saturates it and leaves a 14 mm steady error) and a 10 N s push
  // to the left in the single support of the fourth step (the right foot
  // stands, the push is away from it: the hard side).
  GaitTiming timing = ThorTiming();
  timing.swing_apex_m = 0.09;
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 10, 0.175, timing, plan));
  Disturbance d;
  d.bias_N = Eigen::Vector3d(5.0, 0.0, 0.0);
  d.push_N = Eigen::Vector3d(0.0, 100.0, 0.0);
  d.push_time_s = 0.3 + 3.5 * 3 + 0.7 + 1.0;  // first transfer stretched by 0.3 s; 1 s into the swing
  ASSERT_EQ(plan[3].swing_foot, Foot::kRight);
  const WalkResult r = Walk(plan, Standing(), "THOR, 5 N bias, 10 N s push", false, 1e9, 0.0, d);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.heel_strikes, 10);
  EXPECT_EQ(r.off_time_strikes, 0);
  EXPECT_LT(r.worst_foothold_error_m, 2e-3);
  EXPECT_GT(r.dcm_error_max_m, 0.01);  // the push did move the DCM ...
  EXPECT_LT(r.dcm_error_max_m, 0.06);
  EXPECT_LT(r.final_dcm_error_m, 2e-3);  // ... and the tracker brought it back
}

TEST(BehaviourWalkLipm, APushBeforeALiftOffGetsARecoveryStep) {
  // A 20 N s push to the right in the last 0.1 s of the fourth step's
  // transfer (the right foot lifts off next; the left stance sole cannot
  // hold a DCM that far inwards). Without the recovery step the 2.8 s swing
  // leaves the DCM to run away from the stance sole; with it the swing
  // lands after 0.7 s, out to the right, and the walk ends.
  GaitTiming timing = ThorTiming();
  timing.swing_apex_m = 0.09;
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 6, 0.175, timing, plan));
  ASSERT_EQ(plan[3].swing_foot, Foot::kRight);
  Disturbance d;
  d.push_N = Eigen::Vector3d(0.0, -200.0, 0.0);
  d.push_time_s = 0.3 + 3.5 * 3 + 0.6;  // first transfer stretched by 0.3 s; 0.1 s before the lift-off
  const WalkResult off = Walk(plan, Standing(), "push, no recovery step", false, 1e9, 0.0, d);
  EXPECT_EQ(off.recovery_steps, 0u);
  EXPECT_GT(off.dcm_error_max_m, 0.3);
  d.recovery_step = true;
  const WalkResult on = Walk(plan, Standing(), "push, recovery step", true, 1e9, 0.0, d);
  EXPECT_TRUE(on.finished);
  EXPECT_EQ(on.heel_strikes, 6);
  EXPECT_GE(on.recovery_steps, 1u);
  EXPECT_LT(on.dcm_error_max_m, 0.5);  // against a reference that the recovery replans from the landing
  EXPECT_LT(on.final_dcm_error_m, 0.01);
  EXPECT_EQ(on.allocations, 0u);
  // The same push 1 s into that swing: the swing under way becomes the recovery step.
  d.push_time_s = 0.3 + 3.5 * 3 + 0.7 + 1.0;
  d.recovery_step = false;
  const WalkResult mid_off = Walk(plan, Standing(), "mid-swing push, none", false, 1e9, 0.0, d);
  EXPECT_GT(mid_off.dcm_error_max_m, 0.3);
  d.recovery_step = true;
  const WalkResult mid_on = Walk(plan, Standing(), "mid-swing push, recovery", true, 1e9, 0.0, d);
  EXPECT_TRUE(mid_on.finished);
  EXPECT_EQ(mid_on.heel_strikes, 6);
  EXPECT_GE(mid_on.recovery_steps, 1u);
  EXPECT_LT(mid_on.final_dcm_error_m, 0.01);
  EXPECT_EQ(mid_on.allocations, 0u);
  EXPECT_GT(mid_on.recovery_test_excess_max_m, 0.0);  // the tick that decided it
  // Unpushed, the stance soles hold the DCM at every lift-off: the same walk as without it.
  d.push_N.setZero();
  const WalkResult calm = Walk(plan, Standing(), "no push, recovery step on", false, 1e9, 0.0, d);
  EXPECT_EQ(calm.recovery_steps, 0u);
  ExpectWalked(calm, 6, 0.002);
  // The test ran on every tick of each swing's first half (mid_swing_until_fraction
  // 0.5 of 2.8 s, 500 Hz: 700 ticks a swing, the lift-off's among them) and
  // never in a double support, and it held every time.
  EXPECT_EQ(calm.recovery_tests_double, 0);
  EXPECT_NEAR(calm.recovery_tests_single, 6 * 700, 6 * 2);
  EXPECT_LT(calm.recovery_test_excess_max_m, 0.0);
}

TEST(BehaviourWalkLipm, ReactiveToeOffReachesTheContactReferences) {
  // The trailing knee reads straight (below its soft limit) in every transfer
  // after the first: the references must carry the toe-off contact modes of
  // Fig. 4 to the QP, and the walk must go on.
  GaitTiming timing;
  timing.transfer_duration_s = 0.4;
  timing.swing_duration_s = 1.0;
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 4, 0.3, timing, plan));
  Disturbance d;
  d.straight_trailing_knee = true;
  const WalkResult r = Walk(plan, Standing(), "toe-off", false, 1e9, 0.0, d);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.heel_strikes, 4);
  EXPECT_EQ(r.toe_shifts, 3);
  EXPECT_EQ(r.toe_pivots, 3);
  EXPECT_TRUE(r.saw_toe_pivot_contact);
}

TEST(BehaviourWalkLipm, StepsUpOntoAPlatform) {
  // A 5 cm platform from x = 0.4 m: the plan's footholds follow it, the CoM
  // height follows the stance feet (minimum-jerk per segment), so omega(t)
  // varies in the closed loop (Riccati omega, VRP off the CoM height).
  FootstepPlan plan = SlabWalkPlan();
  for (int i = 0; i < plan.num_steps; ++i) {
    if (plan[i].target.p_W.x() > 0.4) plan.steps[static_cast<std::size_t>(i)].target.p_W.z() = 0.05;
  }
  const WalkResult r = Walk(plan, Standing(), "step up 5 cm", false, 0.4, 0.05);
  ExpectWalked(r, 6, 0.005);
  EXPECT_NEAR(r.final_com_height_m, 0.85, 0.01);  // the CoM rose with the feet
}

TEST(BehaviourWalkLipm, UnplannedDebrisGivesEarlyHeelStrikes) {
  // A 1 cm slab from x = 0.4 m that the plan does not know: the swing feet
  // touch it before their nominal end, the sole force ends the swing early
  // (Fig. 4), and the next plan starts from where the feet really are.
  const FootstepPlan plan = SlabWalkPlan();
  const WalkResult r = Walk(plan, Standing(), "unplanned 1 cm slab", false, 0.4, 0.01);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.heel_strikes, 6);
  EXPECT_EQ(r.early_strikes, 5);  // every foothold past x = 0.4 m (0.5, 0.75, 1.0, 1.25, 1.25 m)
  EXPECT_LT(r.finish_time_s, r.nominal_time_s);
  EXPECT_LT(r.worst_foothold_error_m, 0.02);  // landed a little short of the foothold, on the slab
  EXPECT_LT(r.dcm_error_max_m, 0.02);
  EXPECT_LT(r.final_dcm_error_m, 0.01);
  EXPECT_NEAR(r.final_com_height_m, 0.85, 0.01);  // the CoM height follows the measured feet
}

TEST(BehaviourWalkLipm, AVrpBridgeKeepsTheReferenceVrpContinuousAtEarlyHeelStrikes) {
  // The slab's early heel strikes cut the swings short: the new plan's first
  // CoP point is not where the old plan's VRP was, and without the bridge
  // the reference VRP (hence the commanded CoP) jumps in that tick.
  const FootstepPlan plan = SlabWalkPlan();
  Disturbance bridged;
  bridged.vrp_bridge_s = 0.1;
  const WalkResult off = Walk(plan, Standing(), "slab, no VRP bridge", false, 0.4, 0.01);
  const WalkResult on = Walk(plan, Standing(), "slab, VRP bridge 0.1 s", true, 0.4, 0.01, bridged);
  Disturbance start_only;  // the walk's start bridged, its replans not
  start_only.start_bridge_s = 0.2;
  const WalkResult start = Walk(plan, Standing(), "slab, start's VRP bridge only", false, 0.4, 0.01, start_only);
  std::printf("    largest VRP step at a step onset: %.1f mm without the bridge, %.1f mm with it, %.1f mm with the"
              " start's only\n",
              1e3 * off.max_vrp_jump_at_step_start_m, 1e3 * on.max_vrp_jump_at_step_start_m,
              1e3 * start.max_vrp_jump_at_step_start_m);
  EXPECT_GT(off.max_vrp_jump_at_step_start_m, 0.01);
  EXPECT_GT(start.max_vrp_jump_at_step_start_m, 0.01);  // the start's bridge stays out of the replans
  EXPECT_LT(start.first_vrp_offset_m, 1e-3);
  EXPECT_LT(on.max_vrp_jump_at_step_start_m, 0.003);  // one tick of the bridge's own motion
  EXPECT_TRUE(on.finished);
  EXPECT_EQ(on.heel_strikes, 6);
  EXPECT_EQ(on.early_strikes, 5);
  EXPECT_LT(on.dcm_error_max_m, 0.02);
  EXPECT_LT(on.final_dcm_error_m, 0.01);
  EXPECT_EQ(on.allocations, 0u);  // the bridge's extra plans allocate nothing either
}

TEST(BehaviourWalkLipm, TheWalkStartsAtTheStandingVrp) {
  // The first plan meets the standing robot's DCM by shifting its first CoP
  // point away from the first stance foot: without a bridge the reference
  // VRP jumps there in the walk's first tick (the default robot's measured
  // CoP then trailed the commanded one by 50 mm for 30 ms). The start's own
  // bridge and the replans' bridge (when the start's is 0) start the VRP
  // under the CoM and reach the shifted point over the bridge; both are off
  // by default.
  GaitTiming timing = ThorTiming();
  timing.swing_apex_m = 0.09;
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 4, 0.175, timing, plan));
  Disturbance replans, start;
  replans.vrp_bridge_s = 0.1;
  start.start_bridge_s = 0.2;
  const WalkResult off = Walk(plan, Standing(), "THOR, no VRP bridge (defaults)", false);
  const WalkResult by_replans = Walk(plan, Standing(), "THOR, replans' VRP bridge 0.1 s", true, 1e9, 0.0, replans);
  const WalkResult by_start = Walk(plan, Standing(), "THOR, the start's VRP bridge 0.2 s", true, 1e9, 0.0, start);
  std::printf("    first reference VRP from the standing CoM: %.1f mm without a bridge, %.2f mm with the replans'"
              " 0.1 s, %.2f mm with the start's 0.2 s\n",
              1e3 * off.first_vrp_offset_m, 1e3 * by_replans.first_vrp_offset_m, 1e3 * by_start.first_vrp_offset_m);
  EXPECT_GT(off.first_vrp_offset_m, 0.02);
  EXPECT_LT(by_replans.first_vrp_offset_m, 1e-3);  // one tick of the bridge's own motion
  EXPECT_LT(by_start.first_vrp_offset_m, 1e-3);
  ExpectWalked(by_replans, 4, 0.002);
  ExpectWalked(by_start, 4, 0.002);
  ExpectWalked(off, 4, 0.002);
  EXPECT_EQ(by_start.allocations, 0u);
}

TEST(BehaviourWalkLipm, TerrainFootholdsPutTheStepsAfterTheFirstOnTheSlab) {
  // The unplanned 1 cm slab again, with the footholds ahead moved onto the
  // ground measured under each landed sole: only the first foot on the slab
  // strikes early; the plan then knows the slab, the later swings end on
  // time at its height, and the CoM height follows.
  const FootstepPlan plan = SlabWalkPlan();
  Disturbance adapt;
  adapt.terrain_footholds = true;
  const WalkResult r = Walk(plan, Standing(), "slab, terrain footholds", false, 0.4, 0.01, adapt);
  const WalkResult blind = Walk(plan, Standing(), "slab, flat footholds", false, 0.4, 0.01);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.heel_strikes, 6);
  EXPECT_EQ(r.early_strikes, 1);     // 0.5 m, the first foothold on the slab
  EXPECT_EQ(r.off_time_strikes, 1);  // the others on time
  EXPECT_EQ(blind.early_strikes, 5);
  // The walk keeps its timing but for the first early landing.
  EXPECT_GT(r.finish_time_s, blind.finish_time_s + 0.3);
  EXPECT_LT(r.dcm_error_max_m, 0.02);
  EXPECT_NEAR(r.final_com_height_m, 0.85, 0.01);
}

TEST(BehaviourWalkLipm, AStanceSoleOnAnEdgeGivesOnlyThePointItRestsOnAsGround) {
  // Every stance sole measured rolled 0.15 rad, as one rocking on a step's
  // edge was (session 13). Read as ground, the footholds ahead roll with it.
  // Said to be off its area (sole_on_ground), the ground is level through
  // the point it rests on: its CoP at the sole's centre changes nothing;
  // at y = +50 mm (7.5 mm above the origin, the sole rolled) it raises the
  // footholds by that and keeps them level. A sole that landed level and
  // tipped 0.07 rad toe down once its ramp was full, as one across a step
  // down's edge does when the CoP passes the edge (session 18: taken as
  // ground, the next foot went onto the flat floor toe first and the walk
  // fell), rocks on the edge too: the level through its CoP (0.05 m ahead of
  // its centre, 3.5 mm below it) moves the footholds down by that, level. The
  // same pitch from the landing on settles pitched (as on a slope) and is read.
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 4, 0.175, ThorTiming(), plan));
  Disturbance tilted;
  tilted.terrain_footholds = true;
  tilted.measured_sole_roll_rad = 0.15;
  const WalkResult read = Walk(plan, Standing(), "rolled soles read", false, 1e9, 0.0, tilted);
  EXPECT_GT(read.footholds_adapted, 0u);
  EXPECT_GT(1.0 - std::abs(read.last_foothold.q_W.normalized().w()), 1e-3);  // tilted
  tilted.soles_on_ground = false;
  const WalkResult centre = Walk(plan, Standing(), "rolled soles on edges", false, 1e9, 0.0, tilted);
  EXPECT_EQ(centre.footholds_adapted, 0u);
  EXPECT_TRUE(centre.finished);
  tilted.sole_cop_S = Eigen::Vector2d(0.0, 0.05);
  const WalkResult edge = Walk(plan, Standing(), "rolled soles, CoP at an edge", false, 1e9, 0.0, tilted);
  EXPECT_GT(edge.footholds_adapted, 0u);
  EXPECT_NEAR(edge.last_foothold.p_W.z(), 0.05 * std::sin(0.15), 1e-9);
  EXPECT_NEAR(std::abs(edge.last_foothold.q_W.normalized().w()), 1.0, 1e-12);  // level, yaw 0
  Disturbance tipping;
  tipping.terrain_footholds = true;
  tipping.rock_pitch_rad = 0.07;
  tipping.sole_cop_S = Eigen::Vector2d(0.05, 0.0);
  const WalkResult tipped = Walk(plan, Standing(), "soles tipping after settling", false, 1e9, 0.0, tipping);
  EXPECT_TRUE(tipped.finished);
  EXPECT_GT(tipped.footholds_adapted, 0u);
  EXPECT_NEAR(tipped.last_foothold.p_W.z(), -0.05 * std::sin(0.07), 1e-9);
  EXPECT_NEAR(std::abs(tipped.last_foothold.q_W.normalized().w()), 1.0, 1e-12);  // level, yaw 0
  tipping.rock_after_s = -1.0;
  const WalkResult settled = Walk(plan, Standing(), "soles settling pitched", false, 1e9, 0.0, tipping);
  EXPECT_GT(settled.footholds_adapted, 0u);
  EXPECT_GT(1.0 - std::abs(settled.last_foothold.q_W.normalized().w()), 1e-4);  // pitched
}

TEST(BehaviourWalkLipm, UnplannedDipGivesLateHeelStrikes) {
  // The ground 1 cm lower than planned from x = 0.4 m: each swing reaches its
  // nominal end in the air and keeps descending at the touchdown speed
  // (0.05 m/s: 0.2 s late). Meanwhile the DCM plan has moved on into the next
  // transfer (the plan is not held while a swing is late), so the commanded
  // CoP leaves the stance sole and the DCM error grows before the landing.
  const FootstepPlan plan = SlabWalkPlan();
  const WalkResult r = Walk(plan, Standing(), "unplanned 1 cm dip", false, 0.4, -0.01);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.heel_strikes, 6);
  EXPECT_EQ(r.off_time_strikes, 5);
  EXPECT_GT(r.finish_time_s, r.nominal_time_s);
  EXPECT_LT(r.dcm_error_max_m, 0.02);
  EXPECT_LT(r.min_command_margin_m, 0.0);  // the known weakness, measured: see the comment above
  EXPECT_LT(r.final_dcm_error_m, 0.01);
}

TEST(BehaviourWalkLipm, RejectsABadPlanAndBadMeasurements) {
  auto controller = std::make_unique<WalkingController>();
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 2, 0.2, GaitTiming{}, plan));
  WalkingMeasurement m;
  m.sole = Standing().sole;
  m.p_WCom = Eigen::Vector3d(0, 0, 0.85);
  WalkingReferences ref;
  EXPECT_FALSE(controller->Tick(m, kDt, ref));  // not started
  FootstepPlan bad = plan;
  bad.steps[1].target.p_W.x() = std::nan("");
  EXPECT_EQ(controller->Start(bad, m, WalkingConfig{}), WalkingStatus::kBadPlan);
  ASSERT_EQ(controller->Start(plan, m, WalkingConfig{}), WalkingStatus::kOk);
  ASSERT_TRUE(controller->Tick(m, kDt, ref));
  const WalkingReferences good = ref;
  m.v_WCom.y() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(controller->Tick(m, kDt, ref));
  EXPECT_FALSE(ref.valid);
  EXPECT_EQ(ref.momentum.f_W, good.momentum.f_W);  // the last valid output held
  EXPECT_TRUE(ref.momentum.f_W.allFinite());
}

}  // namespace
}  // namespace wbc::behaviour
