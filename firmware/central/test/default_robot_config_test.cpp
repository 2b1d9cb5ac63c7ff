// The default robot's built-in configuration (the checked-in image) equals
// the one the host loaders read from boards/default_robot/robot.yaml and
// controller.yaml, member by member (config_compare.hpp walks every member
// of every struct: a member the image lost cannot pass), and the comparison
// does see a change in any one leaf of the loaded configuration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "firmware/central/config_image/config_compare.hpp"
#include "firmware/central/default_robot_config.hpp"
#include "firmware/central/default_robot_config_yaml.hpp"
#include "firmware/central/test/perturb_leaf.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::central {
namespace {

const std::string kBoard = std::string(WBC_SOURCE_DIR) + "/boards/default_robot/";

std::unique_ptr<DefaultRobotConfig> FromYaml(const std::string& robot_yaml, const std::string& controller_yaml) {
  auto config = std::make_unique<DefaultRobotConfig>();
  std::string error;
  EXPECT_TRUE(LoadDefaultRobotConfig(robot_yaml, controller_yaml, *config, error)) << error;
  return config;
}

TEST(DefaultRobotConfig, BuiltInEqualsTheYamlFiles) {
  const auto from_yaml = FromYaml(kBoard + "robot.yaml", kBoard + "controller.yaml");
  auto built_in = std::make_unique<DefaultRobotConfig>();
  const char* error = nullptr;
  ASSERT_TRUE(LoadBuiltInConfig(*built_in, error)) << error;
  EXPECT_EQ(config_image::FirstDifference(*from_yaml, *built_in), "")
      << "the built-in image is stale: cmake --build <host build dir> --target default_robot_config_image";
  // What the files set, not only defaults: the loaders filled these.
  EXPECT_EQ(built_in->can.buses.size(), from_yaml->can.buses.size());
  EXPECT_GT(built_in->can.buses.size(), 1u);
  EXPECT_GT(built_in->whole_body.controller.num_tasks, 3);
  double posture_sum = 0.0;
  for (double q : built_in->whole_body.posture_rad) posture_sum += std::abs(q);
  EXPECT_GT(posture_sum, 0.1);  // robot.yaml's sim.standing_posture bends the knees
}

// A change anywhere in the loaded configuration is a difference: the
// comparison covers every leaf (a stride of them under ASan and qemu).
TEST(DefaultRobotConfig, ComparisonSeesEveryLeaf) {
  const auto original = FromYaml(kBoard + "robot.yaml", kBoard + "controller.yaml");
  auto probe = std::make_unique<DefaultRobotConfig>(*original);
  const int stride = wbc::testing::CasesForThisBuild(1, 17, 101);
  int index = 0, checked = 0, missed = 0;
  config_image::ForEachLeaf(*probe, [&](auto& leaf) {
    if (index++ % stride != 0) return;
    const auto saved = leaf;
    wbc::central::testing::PerturbLeaf(leaf);
    if (config_image::FirstDifference(*original, *probe).empty()) ++missed;
    leaf = saved;
    ++checked;
  });
  EXPECT_EQ(missed, 0);
  EXPECT_GT(checked, 50);
  EXPECT_EQ(config_image::FirstDifference(*original, *probe), "");
}

// The path to a difference names the struct member: a gain changed in a
// copy of controller.yaml shows up in the controller's task array.
TEST(DefaultRobotConfig, ChangedGainInTheFileIsADifference) {
  std::ifstream in(kBoard + "controller.yaml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const auto at = text.find("force_loop_kp:");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + std::string("force_loop_kp: ").size(), "1");  // e.g. 8 -> 18
  const std::string path = ::testing::TempDir() + "central_config_test_controller.yaml";
  {
    std::ofstream out(path);
    out << text;
  }
  const auto changed = FromYaml(kBoard + "robot.yaml", path);
  const auto original = FromYaml(kBoard + "robot.yaml", kBoard + "controller.yaml");
  const std::string d = config_image::FirstDifference(*original, *changed);
  // tau_per_qdd: member 9 of WholeBodyRobotSetup, member 1 of DefaultRobotConfig.
  EXPECT_NE(d.find("DefaultRobotConfig}.1{"), std::string::npos) << d;
  EXPECT_NE(d.find("}.9["), std::string::npos) << d;
  EXPECT_NE(d.find("] (double)"), std::string::npos) << d;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace wbc::central
