// The whole-body pipeline's walk mode behind the RobotController seam, fed
// a robot standing still as cycle input: the walk starts and is refused,
// ticks allocate nothing, the step machine's ramps, estimator feet, toe-offs
// and landing edge contacts reach the QP.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "firmware/central/whole_body/test/pipeline_fixtures.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::central {
namespace {

using namespace pipeline_test;  // NOLINT(google-build-using-namespace): the test fixtures

TEST(WholeBodyRobotController, WalkModeStartsStepsAndRefusesWithoutMomentumTasks) {
  const auto setup = WalkSetup();
  Controller controller(setup, IdentityOrder());
  ASSERT_TRUE(controller.ConfigOk()) << controller.ConfigError();
  WalkCommand walk;
  walk.kind = WalkCommand::Kind::kStraight;
  walk.steps = 2;
  walk.distance = 0.1;
  walk.start_after_s = 0.01;
  ASSERT_TRUE(controller.Walk(walk));
  EXPECT_FALSE(controller.Walk(walk));  // one walk at a time
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  for (int i = 0; i < 20; ++i) controller.Compute(in.input, commands);
  EXPECT_EQ(controller.Mode(), BehaviourMode::kWalk);
  EXPECT_EQ(controller.WalkRefs().phase, behaviour::StepPhase::kDoubleSupport);
  EXPECT_TRUE(AllFinite(commands));
  // Without the momentum-rate tasks there is no DCM balance, hence no walk.
  Controller stand_only(StandSetup(), IdentityOrder());
  ASSERT_TRUE(stand_only.Walk(walk));
  for (int i = 0; i < 20; ++i) stand_only.Compute(in.input, commands);
  EXPECT_EQ(stand_only.Mode(), BehaviourMode::kStand);
  EXPECT_EQ(stand_only.WalksRefused(), 1u);
  // A non-finite command is refused outright.
  WalkCommand bad = walk;
  bad.distance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Controller(setup, IdentityOrder()).Walk(bad));
}

TEST(WholeBodyRobotController, WalkTickDoesNotAllocate) {
  // Through double support, lift-off, single support and (the soles read
  // loaded all along) the heel strike and the replan of the next step.
  const auto setup = WalkSetup();
  Controller controller(setup, IdentityOrder());
  const WalkCommand walk = TwoShortSteps(0.1, 0.2);
  ASSERT_TRUE(controller.Walk(walk));
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  for (int i = 0; i < 5; ++i) controller.Compute(in.input, commands);
  ASSERT_EQ(controller.Mode(), BehaviourMode::kWalk);
  const int ticks = 1400;  // 1 s first transfer (stretched from standing), 0.1 s to the heel strike, 0.1 s DS
  uint64_t lift_offs = 0;
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < ticks; ++i) {
    controller.Compute(in.input, commands);
    if (controller.WalkRefs().events & behaviour::kLiftOff) ++lift_offs;
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_GE(controller.Statistics().walk_steps_started, 1u);
  EXPECT_GE(controller.Statistics().walk_heel_strikes, 1u);
  EXPECT_TRUE(AllFinite(commands));
}

TEST(WholeBodyRobotController, WalkDrivesTheContactRampsFromTheStepMachine) {
  // One ramp per foot: the WBC's force-bound ramp is the step machine's
  // (SetContactRamp), zero while the foot swings, through unloading,
  // lift-off and the reloading after the heel strike. The machine runs
  // after the WBC laid out this tick's contacts (its measurement needs the
  // model update), so the QP uses the machine's ramp of the previous tick.
  const auto setup = WalkSetup();
  Controller controller(setup, IdentityOrder());
  const WalkCommand walk = TwoShortSteps(0.2, 0.2);
  ASSERT_TRUE(controller.Walk(walk));
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  int partial = 0, zero = 0;
  bool walked = false;
  std::array<double, 2> previous{1.0, 1.0};
  for (int i = 0; i < 1600; ++i) {
    controller.Compute(in.input, commands);
    if (controller.Mode() != BehaviourMode::kWalk) {
      if (walked) break;  // the walk ended
      continue;
    }
    walked = true;
    for (int s = 0; s < 2; ++s) {
      const auto su = static_cast<size_t>(s);
      const behaviour::FootContact& c = controller.WalkRefs().contacts[su];
      const double expected = previous[su];
      previous[su] = c.mode == behaviour::ContactMode::kSwing ? 0.0 : c.ramp;
      ASSERT_DOUBLE_EQ(controller.LastOutputs().ramp[su], expected) << "tick " << i << " foot " << s;
      if (expected > 0.0 && expected < 1.0) ++partial;
      if (expected == 0.0) ++zero;
    }
  }
  EXPECT_GT(partial, 50);  // the unloading and reloading ramps ran
  EXPECT_GT(zero, 50);     // and a foot swung
}

// The estimator's edge rule (LoadedContacts, estimator_edge_margin_m) reads
// the WHOLE sole even when the QP's CoP box is inset by cop_margin; only the
// partial foothold starts from the inset box. 6e5f5ed had put both on the
// inset box (fixed in fc30c65): then a sole whose measured CoP is 15 mm
// inside its toe edge, 10 mm past the 0.01 m edge margin, was dropped from
// the estimator because it is only 5 mm inside the inset box.
TEST(WholeBodyRobotController, WalkEstimatorEdgeRuleReadsTheWholeSoleNotTheCopBox) {
  auto setup = WalkSetup();
  for (int s = 0; s < 2; ++s) setup.controller.contacts[static_cast<size_t>(s)].cop_margin = 0.01;
  ASSERT_DOUBLE_EQ(setup.walking.estimator_edge_margin_m, 0.01);
  const whole_body::SoleRectangle sole = whole_body::SoleRectangleOf(setup.controller.contacts[0]);
  for (const double inside_m : {0.015, 0.005}) {
    Controller controller(setup, IdentityOrder());
    ASSERT_TRUE(controller.ConfigOk()) << controller.ConfigError();
    WalkCommand walk;
    walk.steps = 2;
    walk.distance = 0.1;
    walk.start_after_s = 0.002;
    ASSERT_TRUE(controller.Walk(walk));
    StandingInput in(setup);
    // Left sole: CoP inside_m behind its toe edge (x = -τy / fz); right sole: CoP at its origin.
    const double fz = in.input.sole_wrench[0].force_S_N[2];
    in.input.sole_wrench[0].torque_S_Nm[1] = static_cast<float>(-(sole.x_max - inside_m) * fz);
    std::vector<hal::JointCommand> commands(kNj);
    for (int i = 0; i < 30; ++i) controller.Compute(in.input, commands);
    ASSERT_EQ(controller.Mode(), BehaviourMode::kWalk);
    ASSERT_EQ(controller.WalkRefs().phase, behaviour::StepPhase::kDoubleSupport);
    // 15 mm inside the sole: standing on it; 5 mm: on its edge (the rule is live).
    EXPECT_EQ(controller.EstimatorFeet()[0], inside_m > 0.01) << inside_m;
    EXPECT_TRUE(controller.EstimatorFeet()[1]) << inside_m;
  }
}

TEST(WholeBodyRobotController, WalkPartialFootholdIsLiveOnTheStartFeet) {
  // The start feet are a stance like any other. Before session 13 their
  // partial footholds held an empty box until each foot's first swing, so
  // neither rule could cut them (and a second walk began with the first
  // one's cuts). The left sole's F/T CoP held 20 mm in front of its heel
  // while the QP keeps its CoP near the middle: the pin rule cuts its toe
  // side in the first transfer.
  const auto setup = WalkSetup();
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  const whole_body::SoleRectangle sole = whole_body::SoleRectangleOf(setup.controller.contacts[0]);
  const double fz = in.input.sole_wrench[0].force_S_N[2];
  in.input.sole_wrench[0].torque_S_Nm[1] = static_cast<float>(-(sole.x_min + 0.02) * fz);
  std::vector<hal::JointCommand> commands(kNj);
  ASSERT_NO_FATAL_FAILURE(StartTwoShortSteps(controller, in.input, commands));
  // SoleCopBox (the traces' l_cop_box_*): the whole CoP box before any cut, NaN for no sole.
  const whole_body::SoleRectangle whole = whole_body::CopRectangleOf(setup.controller.contacts[0]);
  EXPECT_EQ(controller.SoleCopBox(0).x_max, whole.x_max);
  EXPECT_TRUE(std::isnan(controller.SoleCopBox(2).x_min));
  EXPECT_TRUE(std::isnan(controller.SoleCopBox(-1).x_min));
  const int ticks = static_cast<int>(0.3 / setup.controller.dt);
  for (int i = 0; i < ticks; ++i) controller.Compute(in.input, commands);
  ASSERT_EQ(controller.Mode(), BehaviourMode::kWalk);
  ASSERT_EQ(controller.WalkRefs().phase, behaviour::StepPhase::kDoubleSupport);
  EXPECT_GE(controller.Statistics().walk_cop_boxes_shrunk, 1u);
  EXPECT_EQ(controller.Statistics().walk_foothold_pivots, 0u);  // nothing turned
  // The toe side was cut, and the QP's box says so: as far in as the box's
  // minimum length allows (10 mm behind the measured CoP would be less).
  EXPECT_NEAR(controller.SoleCopBox(0).x_max, whole.x_min + setup.walking.partial_foothold.min_box_m, 1e-9);
  EXPECT_EQ(controller.SoleCopBox(0).x_min, whole.x_min);
}

// Reactive toe-off in the pipeline: a trailing knee outside its soft range
// (the posture's 0.5 rad under a soft minimum of 0.6) takes that foot
// through kToeShifted and kToePivot in double support, and the WBC really
// gets them: the QP's CoP of that sole on the toe strip, then the sole
// pivoting about its toe edge with its CoP on it; the pivoting foot is no
// estimator foot; back to flat soles once it swings; nothing allocated.
void WalkThroughToeOffs(const WholeBodyRobotSetup<Model>& setup) {
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  ASSERT_NO_FATAL_FAILURE(StartTwoShortSteps(controller, in.input, commands));
  const whole_body::SoleRectangle sole = whole_body::SoleRectangleOf(setup.controller.contacts[0]);
  const double strip_x_min = sole.x_max - setup.walking.toe_off.toe_strip_m;
  int shifted = 0, pivoted = 0, flat_again = 0;
  std::array<behaviour::ContactMode, 2> previous{behaviour::ContactMode::kFull, behaviour::ContactMode::kFull};
  std::array<bool, 2> swung_after_toe_off{false, false};
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < 1600 && controller.Mode() == BehaviourMode::kWalk; ++i) {
    controller.Compute(in.input, commands);
    const auto& o = controller.LastOutputs();
    for (int s = 0; s < 2; ++s) {
      const auto su = static_cast<size_t>(s);
      // The QP of this tick ran on the contact lines and boxes the machine
      // gave this tick (Outputs::pivoting: the rows this solve used).
      const behaviour::ContactMode mode = controller.WalkRefs().contacts[su].mode;
      const bool loaded = o.active[su] && o.wrench_local[su](2) > 1.0;
      if (mode == behaviour::ContactMode::kToeShifted && loaded) {
        ++shifted;
        EXPECT_FALSE(o.pivoting[su]) << i;
        EXPECT_GE(o.cop[su].x(), strip_x_min - 1e-6) << "tick " << i << " foot " << s;
      }
      if (mode == behaviour::ContactMode::kToePivot && o.active[su]) {
        EXPECT_TRUE(o.pivoting[su]) << i;
        if (loaded) {
          ++pivoted;
          EXPECT_NEAR(o.cop[su].x(), sole.x_max, 1e-6) << "tick " << i << " foot " << s;
        }
      }
      if (mode == behaviour::ContactMode::kSwing && previous[su] == behaviour::ContactMode::kToePivot) {
        swung_after_toe_off[su] = true;
      }
      if (swung_after_toe_off[su] && previous[su] == behaviour::ContactMode::kFull && o.active[su]) {
        EXPECT_FALSE(o.pivoting[su]) << i;  // landed: a flat sole again
        ++flat_again;
      }
      if (mode == behaviour::ContactMode::kToePivot) {
        EXPECT_FALSE(controller.EstimatorFeet()[su]) << i;
      }
      previous[su] = mode;
    }
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_GT(shifted, 20);   // toe_pivot_delay_s = 50 ms of toe strip
  EXPECT_GT(pivoted, 100);  // then the pivot, to the lift-off
  EXPECT_GT(flat_again, 50);  // the landed foot is flat again
  EXPECT_GE(controller.Statistics().walk_toe_offs, 2u);
  EXPECT_GE(controller.Statistics().walk_toe_pivots, 2u);
  EXPECT_TRUE(AllFinite(commands));
}

WholeBodyRobotSetup<Model> ToeOffSetup() {
  auto setup = WalkSetup();
  setup.walking.machine.enable_toe_off = true;
  setup.walking.machine.knee_soft_min_rad = 0.6;
  return setup;
}

TEST(WholeBodyRobotController, WalkToeOffShiftsThenPivotsTheTrailingSole) { WalkThroughToeOffs(ToeOffSetup()); }

// The landing soles' edge contacts on, any pitch counting (tilt -1: the
// level test input), for `window_s` after each swing; no partial foothold
// (the test inputs keep the CoP on the toes, which would cut the boxes).
WholeBodyRobotSetup<Model> WithLandingEdgeContacts(WholeBodyRobotSetup<Model> setup, double window_s) {
  setup.walking.edge_contact.enabled = true;
  setup.walking.edge_contact.tilt_rad = -1.0;
  setup.walking.edge_contact.landing_window_s = window_s;
  setup.walking.partial_foothold.enabled = false;
  return setup;
}

// The same with the landing soles' edge contacts on, their landing window
// reaching into the trailing sole's toe-off (tilt -1: the level input counts
// as pitched): the toe-off keeps its toe strip and pivot line (the pipeline
// applies it after the edge contacts, so a box narrowed beside a landing
// pivot cannot replace them).
TEST(WholeBodyRobotController, WalkToeOffKeepsItsToeStripBesideALandingPivot) {
  WalkThroughToeOffs(WithLandingEdgeContacts(ToeOffSetup(), 0.2));
}

// A landing sole the F/T sensor reads on its toe edge (edge_contact.hpp;
// tilt -1: the level test input counts as pitched) is a line contact at
// the toe for the landing window: the QP's CoP of that sole on the edge,
// the other sole's CoP kept other_sole_margin_m off its edges meanwhile,
// then a flat sole again; the feet that did not swing never pivot; nothing
// allocated.
TEST(WholeBodyRobotController, WalkLandingOnTheToeEdgeIsALineContactForTheLandingWindow) {
  const auto setup = WithLandingEdgeContacts(WalkSetup(), 0.05);
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  const whole_body::SoleRectangle sole = whole_body::SoleRectangleOf(setup.controller.contacts[0]);
  for (auto& w : in.input.sole_wrench) w.torque_S_Nm[1] = static_cast<float>(-(sole.x_max - 0.002) * w.force_S_N[2]);
  std::vector<hal::JointCommand> commands(kNj);
  ASSERT_NO_FATAL_FAILURE(StartTwoShortSteps(controller, in.input, commands));
  std::array<bool, 2> swung{false, false};
  std::array<int, 2> pivot_ticks{0, 0};
  int pivots_before_a_swing = 0, flat_after_landing = 0, narrowed_ticks = 0;
  const whole_body::SoleRectangle cop_box = whole_body::CopRectangleOf(setup.controller.contacts[0]);
  const double margin = setup.walking.edge_contact.other_sole_margin_m;
  ASSERT_GT(margin, 0.0);
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < 1600 && controller.Mode() == BehaviourMode::kWalk; ++i) {
    controller.Compute(in.input, commands);
    const auto& o = controller.LastOutputs();
    for (int s = 0; s < 2; ++s) {
      const auto su = static_cast<size_t>(s);
      if (controller.WalkRefs().contacts[su].mode == behaviour::ContactMode::kSwing) swung[su] = true;
      if (!o.active[su]) continue;
      // The sole beside a landing one keeps its CoP other_sole_margin_m off its edges.
      const auto ou = static_cast<size_t>(1 - s);
      if (o.pivoting[ou] && !o.pivoting[su] && o.wrench_local[su](2) > 1.0) {
        ++narrowed_ticks;
        EXPECT_LE(o.cop[su].x(), cop_box.x_max - margin + 1e-6) << "tick " << i << " foot " << s;
        EXPECT_GE(o.cop[su].x(), cop_box.x_min + margin - 1e-6) << "tick " << i << " foot " << s;
      }
      if (o.pivoting[su]) {
        if (!swung[su]) ++pivots_before_a_swing;
        ++pivot_ticks[su];
        if (o.wrench_local[su](2) > 1.0) {
          EXPECT_NEAR(o.cop[su].x(), sole.x_max, 1e-6) << "tick " << i << " foot " << s << " status " << static_cast<int>(o.status) << " fz " << o.wrench_local[su](2) << " phase " << static_cast<int>(controller.WalkRefs().phase) << " mode " << static_cast<int>(controller.WalkRefs().contacts[su].mode) << " ticks " << pivot_ticks[su];
        }
      } else if (swung[su] && pivot_ticks[su] > 0) {
        ++flat_after_landing;
      }
    }
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_EQ(pivots_before_a_swing, 0);
  for (int s = 0; s < 2; ++s) {
    // One landing each, 50 ms of 1 ms ticks (the QP sees the line from the tick after it is set).
    EXPECT_GE(pivot_ticks[static_cast<size_t>(s)], 45) << s;
    EXPECT_LE(pivot_ticks[static_cast<size_t>(s)], 51) << s;
  }
  EXPECT_GT(flat_after_landing, 50);
  EXPECT_GT(narrowed_ticks, 80);
  EXPECT_EQ(controller.Statistics().walk_edge_pivots, 2u);
  EXPECT_TRUE(AllFinite(commands));
}

// WalkingConfig::transfer_split_weight (transfer_split.hpp): in the
// transfers, once both soles' ramps are full, the weight-distribution task
// asks for the CMP's share; the QP's commanded split follows it. Off in
// single support and while a landing sole's ramp fills.
TEST(WholeBodyRobotController, WalkTransferSplitFollowsTheCmpOnceBothSolesAreFull) {
  auto run = [](double weight, double& share_error_max, int& split_ticks, int& loading_ticks_with_split) {
    auto setup = WalkSetup();
    setup.walking.transfer_split_weight = weight;
    Controller controller(setup, IdentityOrder());
    StandingInput in(setup);
    std::vector<hal::JointCommand> commands(kNj);
    ASSERT_NO_FATAL_FAILURE(StartTwoShortSteps(controller, in.input, commands));
    const int split = controller.WholeBody().FindTask("split");
    ASSERT_GE(split, 0);
    share_error_max = 0.0;
    split_ticks = loading_ticks_with_split = 0;
    bool landed = false;
    wbc::testing::AllocationCounter counter;
    for (int i = 0; i < 1600 && controller.Mode() == BehaviourMode::kWalk; ++i) {
      controller.Compute(in.input, commands);
      const behaviour::WalkingReferences& r = controller.WalkRefs();
      const bool enabled = controller.WholeBody().config().tasks[static_cast<size_t>(split)].enabled;
      if (r.events & (behaviour::kHeelStrikeEarly | behaviour::kHeelStrikeOnTime | behaviour::kHeelStrikeLate)) landed = true;
      const bool full = r.contacts[0].ramp >= 0.999 && r.contacts[1].ramp >= 0.999;
      if (r.phase == behaviour::StepPhase::kSingleSupport) {
        EXPECT_FALSE(enabled) << "tick " << i;
      }
      if (landed && r.phase == behaviour::StepPhase::kDoubleSupport && !full && enabled) ++loading_ticks_with_split;
      if (landed && full) landed = false;
      // The QP of this tick ran on the split set by the previous one: look
      // at the commanded split only well inside the transfers.
      if (r.phase != behaviour::StepPhase::kDoubleSupport || !full) continue;
      const auto& o = controller.LastOutputs();
      const double fl = o.wrench_local[0](2), fr = o.wrench_local[1](2);
      const double asked = behaviour::LeftShareAt(r.momentum.p_WCmp.head<2>(), controller.WalkMeasured().sole[0].p_W.head<2>(),
                                                  controller.WalkMeasured().sole[1].p_W.head<2>());
      share_error_max = std::max(share_error_max, std::abs(fl / (fl + fr) - asked));
      if (enabled) ++split_ticks;
    }
    EXPECT_EQ(counter.Count(), 0u);
    EXPECT_TRUE(AllFinite(commands));
  };
  double with_error = 0.0, without_error = 0.0;
  int with_ticks = 0, without_ticks = 0, with_loading = 0, without_loading = 0;
  ASSERT_NO_FATAL_FAILURE(run(1.0, with_error, with_ticks, with_loading));
  ASSERT_NO_FATAL_FAILURE(run(0.0, without_error, without_ticks, without_loading));
  std::printf("    commanded left share against the CMP's: max error %.3f with the split, %.3f without\n", with_error,
              without_error);
  EXPECT_GT(with_ticks, 200);  // the first transfer (1 s, stretched from standing) and the later ones
  EXPECT_EQ(with_loading, 0);
  EXPECT_EQ(without_ticks, 0);  // off by default: the walk mode leaves the split task off
  EXPECT_LT(with_error, 0.02);
  EXPECT_GT(without_error, 0.1);
}

}  // namespace
}  // namespace wbc::central
