// Footstep plans: the generators (straight, backwards, sideways, turning),
// the plan check, and the YAML reader with its errors naming file and key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "control/behaviour/footstep_plan.hpp"
#include "control/behaviour/footstep_plan_yaml.hpp"

namespace wbc::behaviour {
namespace {

StanceFeet Standing(double x = 0.0, double y = 0.0, double yaw = 0.0) {
  StanceFeet s;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  s.sole[0].p_W = Eigen::Vector3d(x, y, 0) + q * Eigen::Vector3d(0, 0.1, 0);
  s.sole[1].p_W = Eigen::Vector3d(x, y, 0) + q * Eigen::Vector3d(0, -0.1, 0);
  s.sole[0].q_W = s.sole[1].q_W = q;
  return s;
}

TEST(BehaviourFootstepPlan, WalkStraightLeapfrogsAndCloses) {
  FootstepPlan plan;
  GaitTiming timing;
  ASSERT_TRUE(WalkStraight(Standing(), 10, 0.175, timing, plan));
  ASSERT_EQ(plan.num_steps, 10);
  EXPECT_EQ(CheckPlan(plan), PlanCheck::kOk);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(plan[i].swing_foot, i % 2 == 0 ? Foot::kLeft : Foot::kRight);
    const double x = 0.175 * std::min(i + 1, 9);
    EXPECT_NEAR(plan[i].target.p_W.x(), x, 1e-12) << i;
    EXPECT_NEAR(plan[i].target.p_W.y(), i % 2 == 0 ? 0.1 : -0.1, 1e-12);
    EXPECT_DOUBLE_EQ(plan[i].swing_duration_s + plan[i].transfer_duration_s, 3.5);
    EXPECT_DOUBLE_EQ(plan[i].swing_apex_m, 0.09);
  }
  // Each step lands one stride ahead of the other foot (the last one beside it).
  for (int i = 1; i < 9; ++i) EXPECT_NEAR(plan[i].target.p_W.x() - plan[i - 1].target.p_W.x(), 0.175, 1e-12);
  EXPECT_NEAR(plan[9].target.p_W.x(), plan[8].target.p_W.x(), 1e-12);

  ASSERT_TRUE(WalkStraight(Standing(1.0, 2.0, std::numbers::pi / 2), 4, -0.2, timing, plan));  // backwards, facing +y
  EXPECT_NEAR(plan[3].target.p_W.y(), 2.0 - 0.6, 1e-12);
  EXPECT_NEAR(plan[3].target.p_W.x(), 1.0 + 0.1, 1e-12);  // right foot of a robot facing +y is at +x
  EXPECT_FALSE(WalkStraight(Standing(), 0, 0.1, timing, plan));
  EXPECT_FALSE(WalkStraight(Standing(), kMaxFootsteps + 1, 0.1, timing, plan));
}

TEST(BehaviourFootstepPlan, SidewaysNeverNarrowerThanTheStance) {
  FootstepPlan plan;
  GaitTiming timing;
  ASSERT_TRUE(WalkSideways(Standing(), 3, -0.1, timing, plan));  // to the right
  ASSERT_EQ(plan.num_steps, 6);
  EXPECT_EQ(plan[0].swing_foot, Foot::kRight);
  StanceFeet feet = Standing();
  for (int i = 0; i < plan.num_steps; ++i) {
    feet.sole[static_cast<std::size_t>(Index(plan[i].swing_foot))] = plan[i].target;
    const double width = feet.sole[0].p_W.y() - feet.sole[1].p_W.y();
    EXPECT_GE(width, 0.2 - 1e-12);
    EXPECT_LE(width, 0.3 + 1e-12);
  }
  EXPECT_NEAR(feet.sole[0].p_W.y(), -0.3 + 0.1, 1e-12);
  EXPECT_NEAR(feet.sole[1].p_W.y(), -0.3 - 0.1, 1e-12);
}

TEST(BehaviourFootstepPlan, TurnInPlaceEndsAtTheAngle) {
  FootstepPlan plan;
  GaitTiming timing;
  ASSERT_TRUE(TurnInPlace(Standing(0.5, 0.0), std::numbers::pi / 2, 0.3, timing, plan));
  ASSERT_EQ(plan.num_steps, 12);  // ceil(90 deg / 0.3 rad) = 6 pairs
  EXPECT_EQ(plan[0].swing_foot, Foot::kLeft);
  EXPECT_NEAR(Yaw(plan[10].target.q_W), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(Yaw(plan[11].target.q_W), std::numbers::pi / 2, 1e-12);
  // About the vertical through the middle of the feet: the final feet are at (0.5 -+ 0.1, 0).
  EXPECT_NEAR(plan[10].target.p_W.x(), 0.4, 1e-12);
  EXPECT_NEAR(plan[11].target.p_W.x(), 0.6, 1e-12);
  EXPECT_NEAR(plan[11].target.p_W.y(), 0.0, 1e-12);
  ASSERT_TRUE(TurnInPlace(Standing(), -0.5, 0.3, timing, plan));
  EXPECT_EQ(plan[0].swing_foot, Foot::kRight);
  EXPECT_EQ(plan.num_steps, 4);
}

TEST(BehaviourFootstepPlan, CheckPlanNamesTheBadStep) {
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(Standing(), 4, 0.2, GaitTiming{}, plan));
  int bad = -1;
  FootstepPlan p = plan;
  p.steps[2].swing_duration_s = -1.0;
  EXPECT_EQ(CheckPlan(p, &bad), PlanCheck::kBadDuration);
  EXPECT_EQ(bad, 2);
  p = plan;
  p.steps[1].target.p_W.y() = std::nan("");
  EXPECT_EQ(CheckPlan(p, &bad), PlanCheck::kNonFinite);
  EXPECT_EQ(bad, 1);
  p = plan;
  p.steps[3].swing_foot = p.steps[2].swing_foot;
  EXPECT_EQ(CheckPlan(p, &bad), PlanCheck::kSameFootTwice);
  EXPECT_EQ(bad, 3);
  p = plan;
  p.steps[0].target.q_W.coeffs() *= 1.1;
  EXPECT_EQ(CheckPlan(p, &bad), PlanCheck::kBadOrientation);
  p = plan;
  p.steps[0].swing_apex_m = -0.01;
  EXPECT_EQ(CheckPlan(p, &bad), PlanCheck::kBadApex);
  EXPECT_EQ(CheckPlan(FootstepPlan{}), PlanCheck::kEmpty);
  FootstepPlan full;
  for (int i = 0; i < kMaxFootsteps; ++i) ASSERT_TRUE(full.Push(plan[0]));
  EXPECT_FALSE(full.Push(plan[0]));
}

TEST(BehaviourFootstepPlanYaml, LoadsTheThorGaitFile) {
  FootstepPlan plan;
  std::string error;
  ASSERT_TRUE(LoadFootstepPlan(std::string(WBC_SOURCE_DIR) + "/control/behaviour/test/data/thor_gait.yaml", plan,
                               error))
      << error;
  ASSERT_EQ(plan.num_steps, 4);
  EXPECT_DOUBLE_EQ(plan.final_transfer_duration_s, 1.5);
  EXPECT_EQ(plan[1].swing_foot, Foot::kRight);
  EXPECT_DOUBLE_EQ(plan[1].target.p_W.x(), 0.35);
  EXPECT_DOUBLE_EQ(plan[0].swing_duration_s, 2.8);
  EXPECT_DOUBLE_EQ(plan[3].swing_duration_s, 2.0);  // per-step override
  EXPECT_DOUBLE_EQ(plan[2].swing_apex_m, 0.09);
  EXPECT_NEAR(plan[3].target.q_W.w(), 1.0, 1e-15);
}

std::string ParseError(const std::string& text) {
  FootstepPlan plan;
  std::string error;
  EXPECT_FALSE(ParseFootstepPlan(text, plan, error));
  return error;
}

TEST(BehaviourFootstepPlanYaml, ErrorsNameTheKey) {
  EXPECT_EQ(ParseError("foo: 1"), "no top-level `footstep_plan:` map");
  EXPECT_EQ(ParseError("footstep_plan: {steps: 3}"), "footstep_plan.steps: must be a list");
  EXPECT_EQ(ParseError("footstep_plan: {steps: [{foot: middle, position: [0, 0, 0]}]}"),
            "footstep_plan.steps[0].foot: must be left or right");
  EXPECT_EQ(ParseError("footstep_plan: {steps: [{foot: left, position: [0, 0, 0]}, {foot: right, position: [0, 1]}]}"),
            "footstep_plan.steps[1].position: must be [x, y, z]");
  EXPECT_EQ(ParseError("footstep_plan: {steps: [{foot: left}]}"), "footstep_plan.steps[0].position: missing");
  EXPECT_EQ(ParseError("footstep_plan: {steps: [{foot: left, position: [0, zero, 0]}]}"),
            "footstep_plan.steps[0].position[1]: must be a number");
  EXPECT_EQ(ParseError("footstep_plan: {steps: [{foot: left, position: [0, 0, 0], yaw: 1, rpy: [0, 0, 1]}]}"),
            "footstep_plan.steps[0]: give one of yaw, rpy, quaternion");
  EXPECT_EQ(ParseError("footstep_plan: {steps: [{foot: left, position: [0, 0, 0], quaternion: [0, 0, 0, 2]}]}"),
            "footstep_plan.steps[0].quaternion: must be unit (norm 2.000000)");
  EXPECT_EQ(ParseError("footstep_plan: {defaults: {swing_duration: -1}, steps: [{foot: left, position: [0, 0, 0]}]}"),
            "footstep_plan.steps[0]: a duration is not positive");
  EXPECT_EQ(ParseError("footstep_plan: {steps: [{foot: left, position: [0, 0, 0]}, {foot: left, position: [0, 0, 0]}]}"),
            "footstep_plan.steps[1]: the same foot swings twice in a row");
  EXPECT_EQ(ParseError("footstep_plan: {steps: [{foot: left, position: [0, 0, 0], swing_apex: .nan}]}"),
            "footstep_plan.steps[0].swing_apex: must be finite");
  EXPECT_EQ(ParseError("footstep_plan: [1, 2").rfind("YAML: ", 0), 0u);

  // The file name leads the message.
  const std::string path = ::testing::TempDir() + "bad_plan.yaml";
  {
    std::ofstream out(path);
    out << "footstep_plan:\n  steps:\n    - {foot: left, position: [0, 0]}\n";
  }
  FootstepPlan plan;
  std::string error;
  EXPECT_FALSE(LoadFootstepPlan(path, plan, error));
  EXPECT_EQ(error, path + ": footstep_plan.steps[0].position: must be [x, y, z]");
  std::remove(path.c_str());
  EXPECT_FALSE(LoadFootstepPlan(path, plan, error));
  EXPECT_EQ(error, path + ": cannot open");
}

}  // namespace
}  // namespace wbc::behaviour
