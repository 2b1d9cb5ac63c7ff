// The step state machine of Hopkins Fig. 4 driven by synthetic sole forces
// and joint angles: the nominal sequence, early and late heel strikes,
// loads too early in the swing ignored, a missed touchdown, lift-off only
// once the foot is unloaded, continuous ramps, reactive toe-off, bad input;
// and which of the feet in contact the estimator may use (LoadedContacts).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/behaviour/estimator_contacts.hpp"
#include "control/behaviour/step_state_machine.hpp"

namespace wbc::behaviour {
namespace {

constexpr double kDt = 1e-3;
// Event times below are within a few ticks: each transition may add one tick
// (the synthetic force is computed from the previous tick's output).

FootstepPlan TwoSteps() {
  StanceFeet feet;
  feet.sole[0].p_W = Eigen::Vector3d(0, 0.1, 0);
  feet.sole[1].p_W = Eigen::Vector3d(0, -0.1, 0);
  GaitTiming timing;
  timing.transfer_duration_s = 0.5;
  timing.swing_duration_s = 1.0;
  timing.final_transfer_duration_s = 0.8;
  FootstepPlan plan;
  WalkStraight(feet, 2, 0.3, timing, plan);
  return plan;
}

// Runs the machine; `force(t, out)` gives the swing sole force. Records the
// events with their times and checks ramp continuity on the way.
struct MachineRun {
  std::vector<std::pair<double, std::uint32_t>> events;
  double max_ramp_step = 0.0;
  StepMachineOutput last;
};

template <typename ForceFn, typename JointFn>
MachineRun Drive(StepStateMachine& m, double seconds, ForceFn force, JointFn joints) {
  MachineRun run;
  StepMachineOutput out;
  std::array<double, 2> prev_ramp{1.0, 1.0};
  double t = 0.0;
  for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) {
    t += kDt;
    StepMachineInput in;
    in.dt_s = kDt;
    // The stance foot always carries weight; the swing foot what force() says.
    for (int f = 0; f < 2; ++f) in.sole_force_z_N[static_cast<std::size_t>(f)] = 300.0;
    if (m.Phase() == StepPhase::kSingleSupport) {
      in.sole_force_z_N[static_cast<std::size_t>(Index(run.last.swing_foot))] = force(t, run.last);
    }
    in.knee_pitch_rad = {0.5, 0.5};
    in.ankle_pitch_rad = {0.0, 0.0};
    in.toe_pitch_rad = {0.0, 0.0};
    joints(t, run.last, in);
    m.Tick(in, out);
    for (std::size_t f = 0; f < 2; ++f) {
      run.max_ramp_step = std::max(run.max_ramp_step, std::abs(out.contacts[f].ramp - prev_ramp[f]));
      prev_ramp[f] = out.contacts[f].ramp;
      if (out.contacts[f].mode == ContactMode::kSwing) {
        EXPECT_EQ(out.contacts[f].ramp, 0.0) << "swing foot loaded";
      }
    }
    if (out.events != 0u) run.events.emplace_back(t, out.events);
    run.last = out;
  }
  return run;
}

auto NoJoints = [](double, const StepMachineOutput&, StepMachineInput&) {};

// Touchdown at `touchdown` seconds into each swing.
auto LandAfter(double touchdown) {
  return [touchdown](double, const StepMachineOutput& o) { return o.phase_time_s >= touchdown ? 400.0 : 0.0; };
}

TEST(BehaviourStepMachine, NominalSequence) {
  StepStateMachine m;
  ASSERT_TRUE(m.Start(TwoSteps(), StepMachineConfig{}));
  const MachineRun run = Drive(m, 5.0, LandAfter(1.0), NoJoints);
  // DS 0.5 s, lift-off, SS 1.0 s, strike, DS 0.5, lift-off, SS 1.0, strike, final DS 0.8, done: 3.8 s.
  std::vector<std::uint32_t> expected{kLiftOff, kHeelStrikeOnTime | kStepStart, kLiftOff,
                                      kHeelStrikeOnTime | kStepStart, kFinished};
  ASSERT_EQ(run.events.size(), expected.size());
  const double times[] = {0.5, 1.5, 2.0, 3.0, 3.8};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(run.events[i].second, expected[i]) << i;
    EXPECT_NEAR(run.events[i].first, times[i], 5.0 * kDt) << i;
  }
  EXPECT_EQ(run.last.phase, StepPhase::kDone);
  EXPECT_EQ(run.last.contacts[0].mode, ContactMode::kFull);
  EXPECT_DOUBLE_EQ(run.last.contacts[0].ramp, 1.0);
  EXPECT_DOUBLE_EQ(run.last.contacts[1].ramp, 1.0);
  // Smoothstep ramps over 0.15 s: the largest change per tick is 1.5 dt / 0.15.
  EXPECT_LE(run.max_ramp_step, 1.5 * kDt / 0.15 + 1e-9);
}

TEST(BehaviourStepMachine, EarlyAndLateHeelStrikes) {
  StepStateMachine m;
  ASSERT_TRUE(m.Start(TwoSteps(), StepMachineConfig{}));
  // First swing lands 0.3 s early (the ground is higher), the second 0.4 s late.
  int swings = 0;
  double prev_time = 0.0;
  auto force = [&](double, const StepMachineOutput& o) {
    if (o.phase_time_s < prev_time) ++swings;
    prev_time = o.phase_time_s;
    const double touchdown = swings == 0 ? 0.7 : 1.4;
    return o.phase_time_s >= touchdown ? 400.0 : 0.0;
  };
  const MachineRun run = Drive(m, 6.0, force, NoJoints);
  ASSERT_GE(run.events.size(), 5u);
  EXPECT_EQ(run.events[1].second, kHeelStrikeEarly | kStepStart);
  EXPECT_NEAR(run.events[1].first, 0.5 + 0.7, 5.0 * kDt);
  EXPECT_EQ(run.events[3].second, kHeelStrikeLate | kStepStart);
  EXPECT_NEAR(run.events[3].first, 1.2 + 0.5 + 1.4, 5.0 * kDt);
  EXPECT_EQ(run.last.phase, StepPhase::kDone);
}

TEST(BehaviourStepMachine, LandingRampRisesFromZeroWithoutAJump) {
  // At the heel strike the landing foot already carries 400 N; its ramp (the
  // QP's force bound on it) still starts at 0 and rises by at most one
  // tick's share of contact_ramp_s per tick: the QP never sees a bound jump.
  StepMachineConfig config;
  StepStateMachine m;
  ASSERT_TRUE(m.Start(TwoSteps(), config));
  StepMachineOutput out;
  double at_strike = -1.0, prev = -1.0, max_step_after = 0.0;
  std::size_t landed = 0;
  for (int k = 0; k < 3000; ++k) {
    StepMachineInput in;
    in.dt_s = kDt;
    in.sole_force_z_N = {300.0, 300.0};
    if (m.Phase() == StepPhase::kSingleSupport) {
      in.sole_force_z_N[static_cast<std::size_t>(Index(out.swing_foot))] = out.phase_time_s >= 1.0 ? 400.0 : 0.0;
    }
    in.knee_pitch_rad = {0.5, 0.5};
    const Foot swing = out.swing_foot;
    m.Tick(in, out);
    if (at_strike < 0.0 && (out.events & kHeelStrikeOnTime)) {
      landed = static_cast<std::size_t>(Index(swing));
      at_strike = out.contacts[landed].ramp;
      prev = at_strike;
    } else if (at_strike >= 0.0 && out.phase == StepPhase::kDoubleSupport) {
      max_step_after = std::max(max_step_after, out.contacts[landed].ramp - prev);
      prev = out.contacts[landed].ramp;
    }
  }
  ASSERT_GE(at_strike, 0.0) << "no heel strike";
  EXPECT_LT(at_strike, 0.01);
  EXPECT_GT(prev, 0.99) << "the landing foot's ramp reaches 1";
  EXPECT_LT(max_step_after, 1.5 * kDt / config.contact_ramp_s + 1e-9);
}

TEST(BehaviourStepMachine, PastTheNominalSwingEndALightEdgeLandingCounts) {
  // The foot lands on its heel or toe edge 0.8 s into the 1.0 s swing and
  // carries only 80 N: below heel_strike_force_N (150 N), so it is no heel
  // strike before the nominal end; past it, late_heel_strike_force_N (60 N)
  // accepts it. With both thresholds at 150 N it would never count.
  auto force = [](double, const StepMachineOutput& o) { return o.phase_time_s >= 0.8 ? 80.0 : 0.0; };
  StepMachineConfig config;
  config.heel_strike_force_N = 150.0;
  config.late_heel_strike_force_N = 60.0;
  StepStateMachine m;
  ASSERT_TRUE(m.Start(TwoSteps(), config));
  const MachineRun run = Drive(m, 3.0, force, NoJoints);
  ASSERT_GE(run.events.size(), 2u);
  EXPECT_EQ(run.events[0].second, kLiftOff);
  // Accepted at the first tick past the nominal end: within on_time_tolerance_s.
  EXPECT_EQ(run.events[1].second, kHeelStrikeOnTime | kStepStart);
  EXPECT_NEAR(run.events[1].first, 0.5 + 1.0, 5.0 * kDt);

  config.late_heel_strike_force_N = 150.0;
  StepStateMachine strict;
  ASSERT_TRUE(strict.Start(TwoSteps(), config));
  const MachineRun waited = Drive(strict, 3.0, force, NoJoints);
  for (const auto& e : waited.events) EXPECT_EQ(e.second & (kHeelStrikeOnTime | kHeelStrikeLate), 0u);
}

TEST(BehaviourStepMachine, TheDefaultKeepsALateCornerTouchThatComesOffAgain) {
  // walk_fast_1s seed 1 with ODE's exact solver (docs/unmodelled-terrain.md, "A
  // converged contact solver"): the left sole landed 0.05 s past its nominal
  // end on one corner and came off again; its measured force every 10 ms from
  // the first touch was 110, 124, 104, 80, 61, 46, 36, 29, 24, 19, 11 N, then
  // 0 (it never came back down: the robot fell). The default late threshold
  // takes that touch, at its first sample; the former default (150 N) lost it.
  constexpr double kTouch_s = 1.05;  // 1.0 s nominal swing
  auto force = [](double, const StepMachineOutput& o) {
    static constexpr double kMeasured_N[] = {110.0, 124.0, 104.0, 80.0, 61.0, 46.0, 36.0, 29.0, 24.0, 19.0, 11.0};
    const double since = o.phase_time_s - kTouch_s;
    if (since < 0.0) return 0.0;
    const int i = static_cast<int>(since / 0.01);
    return i < 11 ? kMeasured_N[i] : 0.0;
  };
  const StepMachineConfig defaults;
  ASSERT_LT(defaults.late_heel_strike_force_N, 110.0);
  ASSERT_GT(defaults.heel_strike_force_N, 124.0);  // before the nominal end it would not count
  StepStateMachine m;
  ASSERT_TRUE(m.Start(TwoSteps(), defaults));
  const MachineRun run = Drive(m, 3.0, force, NoJoints);
  ASSERT_GE(run.events.size(), 2u);
  EXPECT_EQ(run.events[1].second, kHeelStrikeLate | kStepStart);
  EXPECT_NEAR(run.events[1].first, 0.5 + kTouch_s, 3.0 * kDt);

  StepMachineConfig former = defaults;
  former.late_heel_strike_force_N = 150.0;
  StepStateMachine lost;
  ASSERT_TRUE(lost.Start(TwoSteps(), former));
  const MachineRun waited = Drive(lost, 3.0, force, NoJoints);
  for (const auto& e : waited.events) EXPECT_EQ(e.second & (kHeelStrikeOnTime | kHeelStrikeLate), 0u);
}

TEST(BehaviourStepMachine, LoadsEarlyInTheSwingAreIgnoredAndAMissedTouchdownIsReported) {
  StepStateMachine m;
  StepMachineConfig config;
  config.late_wait_s = 0.5;
  ASSERT_TRUE(m.Start(TwoSteps(), config));
  // A lift-off transient (0.1 s into the swing, 30 % of it) must not count;
  // then nothing until far too late.
  auto force = [](double, const StepMachineOutput& o) {
    return (o.phase_time_s > 0.05 && o.phase_time_s < 0.3) || o.phase_time_s > 2.0 ? 400.0 : 0.0;
  };
  const MachineRun run = Drive(m, 3.0, force, NoJoints);
  ASSERT_GE(run.events.size(), 3u);
  EXPECT_EQ(run.events[0].second, kLiftOff);
  EXPECT_EQ(run.events[1].second, kTouchdownMissed);
  EXPECT_NEAR(run.events[1].first, 0.5 + 1.0 + 0.5, 5.0 * kDt);
  EXPECT_EQ(run.events[2].second, kHeelStrikeLate | kStepStart);
  EXPECT_NEAR(run.events[2].first, 0.5 + 2.0, 5.0 * kDt);
}

TEST(BehaviourStepMachine, LiftOffWaitsForTheUnloadingRamp) {
  // A transfer shorter than the ramp: lift-off waits until the foot carries nothing.
  FootstepPlan plan = TwoSteps();
  plan.steps[0].transfer_duration_s = 0.05;
  StepStateMachine m;
  StepMachineConfig config;
  config.contact_ramp_s = 0.2;
  ASSERT_TRUE(m.Start(plan, config));
  const MachineRun run = Drive(m, 1.0, LandAfter(1.0), NoJoints);
  ASSERT_FALSE(run.events.empty());
  EXPECT_EQ(run.events[0].second, kLiftOff);
  EXPECT_NEAR(run.events[0].first, 0.2, 5.0 * kDt);
}

TEST(BehaviourStepMachine, ReactiveToeOffAtTheSoftKneeLimit) {
  StepStateMachine m;
  ASSERT_TRUE(m.Start(TwoSteps(), StepMachineConfig{}));
  // During the second double support (t in [1.5, 2.0]) the trailing (right)
  // knee straightens past its soft limit at t = 1.7; the toe pitches to its
  // critical angle at 1.9.
  auto joints = [](double t, const StepMachineOutput&, StepMachineInput& in) {
    if (t > 1.7 && t < 2.0) in.knee_pitch_rad[1] = 0.05;
    if (t > 1.9 && t < 2.0) in.toe_pitch_rad[1] = 0.5;
  };
  StepMachineOutput seen_pivot{};
  bool pivot_seen = false, hold_seen = false;
  MachineRun run;
  {
    StepMachineOutput out;
    double t = 0.0;
    double swing_start = -1.0;
    for (int k = 0; k < 2500; ++k) {
      t += kDt;
      StepMachineInput in;
      in.dt_s = kDt;
      in.sole_force_z_N = {300.0, 300.0};
      if (m.Phase() == StepPhase::kSingleSupport) {
        if (swing_start < 0) swing_start = t;
        in.sole_force_z_N[static_cast<std::size_t>(Index(out.swing_foot))] = t - swing_start >= 1.0 ? 400.0 : 0.0;
      } else {
        swing_start = -1.0;
      }
      in.knee_pitch_rad = {0.5, 0.5};
      joints(t, out, in);
      m.Tick(in, out);
      if (out.events != 0u) run.events.emplace_back(t, out.events);
      if (out.contacts[1].mode == ContactMode::kToePivot && !pivot_seen) {
        pivot_seen = true;
        seen_pivot = out;
      }
      hold_seen = hold_seen || out.hold_toe_pitch;
    }
  }
  std::vector<std::uint32_t> kinds;
  for (auto& e : run.events) kinds.push_back(e.second);
  ASSERT_GE(kinds.size(), 5u);
  EXPECT_EQ(kinds[2], kToeOffShift);
  EXPECT_NEAR(run.events[2].first, 1.7, 5.0 * kDt);
  EXPECT_EQ(kinds[3], kToeOffPivot);
  EXPECT_NEAR(run.events[3].first, 1.75, 5.0 * kDt);
  EXPECT_EQ(kinds[4], kLiftOff);
  EXPECT_TRUE(pivot_seen);
  EXPECT_EQ(seen_pivot.phase, StepPhase::kDoubleSupport);
  EXPECT_TRUE(hold_seen);
}

TEST(BehaviourStepMachine, NoToeOffInsideTheSoftLimitsOrWhenDisabled) {
  StepStateMachine m;
  StepMachineConfig config;
  config.enable_toe_off = false;
  ASSERT_TRUE(m.Start(TwoSteps(), config));
  auto joints = [](double, const StepMachineOutput&, StepMachineInput& in) { in.knee_pitch_rad = {0.0, 0.0}; };
  const MachineRun run = Drive(m, 5.0, LandAfter(1.0), joints);
  for (auto& e : run.events) EXPECT_EQ(e.second & (kToeOffShift | kToeOffPivot), 0u);
  StepStateMachine m2;
  ASSERT_TRUE(m2.Start(TwoSteps(), StepMachineConfig{}));
  const MachineRun run2 = Drive(m2, 5.0, LandAfter(1.0), NoJoints);
  for (auto& e : run2.events) EXPECT_EQ(e.second & (kToeOffShift | kToeOffPivot), 0u);
}

TEST(BehaviourStepMachine, NonFiniteSensorsNeverTriggerATransition) {
  StepStateMachine m;
  ASSERT_TRUE(m.Start(TwoSteps(), StepMachineConfig{}));
  auto force = [](double, const StepMachineOutput&) { return std::nan(""); };
  auto joints = [](double, const StepMachineOutput&, StepMachineInput& in) {
    in.knee_pitch_rad[1] = std::nan("");
  };
  const MachineRun run = Drive(m, 2.0, force, joints);
  for (auto& e : run.events) {
    EXPECT_EQ(e.second & (kHeelStrikeEarly | kHeelStrikeOnTime | kHeelStrikeLate | kToeOffShift), 0u);
  }
  EXPECT_EQ(run.last.phase, StepPhase::kSingleSupport);
  EXPECT_GT(m.RejectedInputs(), 100u);
  FootstepPlan bad = TwoSteps();
  bad.steps[1].swing_duration_s = std::nan("");
  StepStateMachine m3;
  EXPECT_FALSE(m3.Start(bad, StepMachineConfig{}));
}

TEST(BehaviourEstimatorContacts, OnlyLoadedSolesAreFixedPointsAndOneFootAlwaysIs) {
  const double kMin = 200.0;
  const double kNaN = std::nan("");
  using B = std::array<bool, 2>;
  using F = std::array<double, 2>;
  // Both feet down and loaded (standing, double support): both.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{300.0, 300.0}, kMin), (B{true, true}));
  // A landed left foot that rebounded (20 N) while the right one carries the
  // robot: the right foot alone, until the left one is loaded again.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{20.0, 580.0}, kMin), (B{false, true}));
  EXPECT_EQ(LoadedContacts(B{true, true}, F{kMin, 580.0}, kMin), (B{true, true}));
  // A swinging foot never counts, whatever its sensor says.
  EXPECT_EQ(LoadedContacts(B{false, true}, F{500.0, 300.0}, kMin), (B{false, true}));
  // A non-finite sample counts as unloaded.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{kNaN, 300.0}, kMin), (B{false, true}));
  // No foot loaded (a bad sensor, a jump): the machine's contacts stay, so
  // the estimator keeps a foot.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{10.0, kNaN}, kMin), (B{true, true}));
  EXPECT_EQ(LoadedContacts(B{false, true}, F{500.0, 10.0}, kMin), (B{false, true}));
  // Off (0 N, or a bad threshold): the machine's contacts.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{20.0, 580.0}, 0.0), (B{true, true}));
  EXPECT_EQ(LoadedContacts(B{true, true}, F{20.0, 580.0}, kNaN), (B{true, true}));
}

}  // namespace
}  // namespace wbc::behaviour
