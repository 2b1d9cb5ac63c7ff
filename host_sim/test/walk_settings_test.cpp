// A scenario's walk settings over the controller's (ApplyScenarioWalkSettings,
// whole_body_factory.hpp): a setting the scenario gives replaces that member of
// the controller's WalkingConfig, and nothing else moves. Before, the reader's
// own defaults were written over the controller's whenever a scenario walked,
// and a `walk.recovery` map that did not say `enabled` turned the (default on)
// recovery step off.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "firmware/central/config_image/config_compare.hpp"
#include "host_sim/whole_body_factory.hpp"

namespace wbc::sim {
namespace {

const std::string kScenarioDir = std::string(WBC_SOURCE_DIR) + "/host_sim/scenarios";

behaviour::WalkingConfig Applied(const std::string& walk_yaml) {
  const std::string file = ::testing::TempDir() + "/walk_settings.yaml";
  std::ofstream(file) << "name: walk_settings\nwalk: " << walk_yaml << "\n";
  behaviour::WalkingConfig walking;
  ApplyScenarioWalkSettings(LoadScenario(file), walking);
  return walking;
}

TEST(SimWalkSettings, AWalkThatGivesNoSettingKeepsEveryControllerValue) {
  const behaviour::WalkingConfig defaults;
  EXPECT_EQ(central::config_image::FirstDifference(Applied("{type: straight, steps: 2}"), defaults), "");
  // The shipped walks that set nothing of their own: the controller's walk exactly.
  for (const char* name : {"walk", "walk_fast", "walk_fast_1s", "walk_turn", "walk_backwards", "walk_sideways"}) {
    behaviour::WalkingConfig walking;
    ApplyScenarioWalkSettings(LoadScenario(kScenarioDir + "/" + name + ".yaml"), walking);
    EXPECT_EQ(central::config_image::FirstDifference(walking, defaults), "") << name;
  }
}

TEST(SimWalkSettings, ARecoveryMapWithoutEnabledKeepsTheRecoveryStepOn) {
  const behaviour::WalkingConfig defaults;
  ASSERT_TRUE(defaults.recovery.enabled) << "the default this test is about";
  const behaviour::WalkingConfig margin = Applied("{type: straight, steps: 2, recovery: {margin: 0.05}}");
  EXPECT_TRUE(margin.recovery.enabled);
  EXPECT_DOUBLE_EQ(margin.recovery.stance_margin_m, 0.05);
  behaviour::WalkingConfig expected = defaults;
  expected.recovery.stance_margin_m = 0.05;
  EXPECT_EQ(central::config_image::FirstDifference(margin, expected), "");
  EXPECT_FALSE(Applied("{type: straight, steps: 2, recovery: {enabled: false}}").recovery.enabled);
}

TEST(SimWalkSettings, EverySettingGivenReachesItsMember) {
  const behaviour::WalkingConfig w = Applied(
      "{type: straight, steps: 2, hold_plan_while_late: true, late_heel_strike_force: 55, heel_strike_force: 140,"
      " contact_ramp: 0.12, terrain_footholds: false, touchdown_force: 25, touchdown_tilt_deg: 3,"
      " partial_footholds: false, estimator_edge_margin: 0.02, touchdown_speed: 0.04, replan_vrp_bridge: 0.1,"
      " start_vrp_bridge: 0.3,"
      " transfer_split: 0.02,"
      " recovery: {enabled: false, min_swing: 0.6, foothold_gain: 0.8, margin: 0.02, reach: [-0.2, 0.4, 0.1, 0.4],"
      " liftoff_replan_distance: 0.03, mid_swing_until: 0.4, mid_swing_persist: 0.02},"
      " toe_off: true, knee_soft: [0.3, 2.2], ankle_soft: [-0.7, 0.4], edge_contact: true}");
  EXPECT_TRUE(w.hold_plan_while_late);
  EXPECT_DOUBLE_EQ(w.machine.late_heel_strike_force_N, 55.0);
  EXPECT_DOUBLE_EQ(w.machine.heel_strike_force_N, 140.0);
  EXPECT_DOUBLE_EQ(w.machine.contact_ramp_s, 0.12);
  EXPECT_FALSE(w.terrain.enabled);
  EXPECT_DOUBLE_EQ(w.touchdown_force_N, 25.0);
  EXPECT_NEAR(w.touchdown_tilt_rad, 3.0 * M_PI / 180.0, 1e-15);
  EXPECT_FALSE(w.partial_foothold.enabled);
  EXPECT_DOUBLE_EQ(w.estimator_edge_margin_m, 0.02);
  EXPECT_DOUBLE_EQ(w.touchdown_speed_mps, 0.04);
  EXPECT_DOUBLE_EQ(w.replan_vrp_bridge_s, 0.1);
  EXPECT_DOUBLE_EQ(w.start_vrp_bridge_s, 0.3);
  EXPECT_DOUBLE_EQ(w.transfer_split_weight, 0.02);
  EXPECT_FALSE(w.recovery.enabled);
  EXPECT_DOUBLE_EQ(w.recovery.min_swing_s, 0.6);
  EXPECT_DOUBLE_EQ(w.recovery.foothold_gain, 0.8);
  EXPECT_DOUBLE_EQ(w.recovery.stance_margin_m, 0.02);
  EXPECT_DOUBLE_EQ(w.recovery.reach_x_min_m, -0.2);
  EXPECT_DOUBLE_EQ(w.recovery.reach_x_max_m, 0.4);
  EXPECT_DOUBLE_EQ(w.recovery.reach_y_min_m, 0.1);
  EXPECT_DOUBLE_EQ(w.recovery.reach_y_max_m, 0.4);
  EXPECT_DOUBLE_EQ(w.recovery.liftoff_replan_distance_m, 0.03);
  EXPECT_DOUBLE_EQ(w.recovery.mid_swing_until_fraction, 0.4);
  EXPECT_DOUBLE_EQ(w.recovery.mid_swing_persist_s, 0.02);
  EXPECT_TRUE(w.machine.enable_toe_off);
  EXPECT_DOUBLE_EQ(w.machine.knee_soft_min_rad, 0.3);
  EXPECT_DOUBLE_EQ(w.machine.knee_soft_max_rad, 2.2);
  EXPECT_DOUBLE_EQ(w.machine.ankle_soft_min_rad, -0.7);
  EXPECT_DOUBLE_EQ(w.machine.ankle_soft_max_rad, 0.4);
  EXPECT_TRUE(w.edge_contact.enabled);
}

TEST(SimWalkSettings, ASettingOutOfItsRangeIsRefused) {
  for (const char* bad : {"touchdown_force: -1", "late_heel_strike_force: 0", "touchdown_tilt_deg: -2",
                          "estimator_edge_margin: -0.01", "recovery: {margin: -0.01}",
                          "recovery: {reach: [0.4, -0.2, 0.1, 0.4]}"}) {
    EXPECT_THROW((void)Applied(std::string("{type: straight, steps: 2, ") + bad + "}"), std::runtime_error) << bad;
  }
}

}  // namespace
}  // namespace wbc::sim
