// The co-simulation end to end: the default robot with every joint board
// (real joint firmware) and the central firmware (real CentralCycle, the
// interim PostureHoldController) on one simulated clock.
//  - stands 10 s on flat ground without falling, the feet carry its weight;
//  - two runs of the same scenario write byte-identical logs and captures;
//  - the sole F/T and IMU samples the central receives are physically right.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "host_sim/percentile.hpp"
#include "host_sim/simulation.hpp"
#include "host_sim/support_polygon.hpp"
#include "host_sim/test/default_robot_inputs.hpp"

namespace wbc::sim {
namespace {

const std::string kSource = WBC_SOURCE_DIR;

using Inputs = testing::DefaultRobotInputs;
const Inputs& Shared() { return testing::DefaultRobot(); }

Scenario Stand(double duration) {
  Scenario s = LoadScenario(kSource + "/host_sim/scenarios/stand.yaml");
  s.duration_s = duration;
  return s;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SimRun, DefaultRobotStandsTenSeconds) {
  const Inputs& in = Shared();
  SimulationOptions options;
  Simulation sim(in.model, in.can, in.settings, Stand(10.0), options);
  sim.Run();
  const SimulationSummary& s = sim.Finish();
  EXPECT_FALSE(s.fell) << "fell at " << s.fall_time_s << " s: " << s.fall_reason;
  EXPECT_NEAR(s.simulated_s, 10.0, 1e-9);
  EXPECT_EQ(s.central_cycles, 10000u);
  // Standing still: the CoM stays within a couple of centimetres.
  EXPECT_LT(s.com_error_max_m, 0.03);
  // Every frame valid, every reply in time, nothing injected or detected.
  EXPECT_EQ(s.states_rejected_central, 0u);
  EXPECT_EQ(s.commands_rejected_boards, 0u);
  EXPECT_EQ(s.reply_deadline_misses, 0u);
  EXPECT_EQ(s.command_deadline_misses, 0u);
  EXPECT_EQ(s.send_failures, 0u);
  EXPECT_TRUE(s.detected.empty()) << s.detected.front().what << " " << s.detected.front().subject;
  // The feet carry the weight (F/T as the central receives it, sole frame).
  const central::RobotInput& input = sim.Cycle().LastInput();
  ASSERT_TRUE(input.sole_wrench[0].valid && input.sole_wrench[1].valid);
  const double fz = input.sole_wrench[0].force_S_N[2] + input.sole_wrench[1].force_S_N[2];
  EXPECT_NEAR(fz, 61.1 * 9.81, 0.05 * 61.1 * 9.81);
  EXPECT_GT(input.sole_wrench[0].force_S_N[2], 0.3 * fz);  // both feet loaded
  EXPECT_GT(input.sole_wrench[1].force_S_N[2], 0.3 * fz);
  // The IMU at rest reads +g up and an upright orientation.
  ASSERT_TRUE(input.imu.valid);
  EXPECT_NEAR(input.imu.specific_force_I_m_per_s2[2], 9.81, 0.3);
  EXPECT_NEAR(input.imu.orientation_WI_xyzw[3], 1.0, 0.01);
  // Bus load as the virtual bus measured it: well under the schedule's limit.
  for (double load : s.bus_load) {
    EXPECT_GT(load, 0.05);
    EXPECT_LT(load, 0.75);
  }
}

TEST(SimRun, TwoRunsAreByteIdentical) {
  const Inputs& in = Shared();
  const std::string root = ::testing::TempDir() + "/sim_determinism";
  std::filesystem::remove_all(root);
  for (const char* run : {"a", "b"}) {
    SimulationOptions options;
    options.out_dir = root + "/" + run;
    Scenario s = Stand(0.6);
    s.pushes.push_back({"torso", 0.3, 0.1, Eigen::Vector3d(40, 10, 0)});
    Simulation sim(in.model, in.can, in.settings, s, options);
    sim.Run();
    sim.Finish();
  }
  for (const char* file : {"log.csv", "summary.json", "can/can0.pcap", "can/can0.log", "can/can5.log", "com_cop.svg"}) {
    const std::string a = ReadFile(root + "/a/" + file), b = ReadFile(root + "/b/" + file);
    EXPECT_GT(a.size(), 100u) << file;
    EXPECT_TRUE(a == b) << file << " differs between two runs";
  }
  // A different seed changes the noise, hence the log.
  SimulationOptions options;
  options.out_dir = root + "/c";
  Scenario s = Stand(0.6);
  s.pushes.push_back({"torso", 0.3, 0.1, Eigen::Vector3d(40, 10, 0)});
  s.seed = 2;
  Simulation sim(in.model, in.can, in.settings, s, options);
  sim.Run();
  sim.Finish();
  EXPECT_FALSE(ReadFile(root + "/a/log.csv") == ReadFile(root + "/c/log.csv"));
}

TEST(SimRun, PushIsFeltAndSurvived) {
  const Inputs& in = Shared();
  Scenario s = LoadScenario(kSource + "/host_sim/scenarios/push.yaml");
  s.duration_s = 3.0;
  Simulation sim(in.model, in.can, in.settings, s, SimulationOptions{});
  sim.Run();
  const SimulationSummary& summary = sim.Finish();
  EXPECT_FALSE(summary.fell) << summary.fall_reason;
  EXPECT_GT(summary.com_error_max_m, 0.002);  // the push moved the CoM
}

/// A controller for the seam test: damps every joint and counts its calls.
class DampingController final : public central::RobotController {
 public:
  void Compute(const central::RobotInput& input, std::vector<hal::JointCommand>& commands) override {
    ++calls;
    imu_seen = imu_seen || input.imu.valid;
    base_seen = base_seen || input.base.valid;
    for (auto& c : commands) {
      c = hal::JointCommand{};
      c.mode = hal::JointMode::kDamping;
      c.damping_Nms_per_rad = 5.0f;
    }
  }
  int calls = 0;
  bool imu_seen = false, base_seen = false;
};

TEST(SimRun, AnotherControllerPlugsIntoTheSeam) {
  // What the coordinator does with the whole-body controller: a factory
  // builds the controller, its statistics land in summary.json's "qp".
  const Inputs& in = Shared();
  SimulationOptions options;
  options.controller_name = "damping (test)";
  options.controller_factory = [](const ControllerContext& context) -> std::unique_ptr<central::RobotController> {
    EXPECT_TRUE(context.cheater);
    return std::make_unique<DampingController>();
  };
  options.controller_statistics = [](central::RobotController& c, std::vector<std::pair<std::string, double>>& out) {
    const auto& d = static_cast<DampingController&>(c);  // the factory above made it
    out.push_back({"calls", d.calls});
    out.push_back({"imu_seen", d.imu_seen ? 1.0 : 0.0});
    out.push_back({"base_seen", d.base_seen ? 1.0 : 0.0});
  };
  Scenario s = Stand(2.0);
  s.cheater = true;  // ground truth reaches RobotInput::base
  Simulation sim(in.model, in.can, in.settings, s, options);
  sim.Run();
  const SimulationSummary& summary = sim.Finish();
  EXPECT_EQ(summary.controller, "damping (test)");
  ASSERT_EQ(summary.controller_statistics.size(), 3u);
  EXPECT_EQ(summary.controller_statistics[0].second, 2000.0);
  EXPECT_EQ(summary.controller_statistics[1].second, 1.0);
  EXPECT_EQ(summary.controller_statistics[2].second, 1.0);
  EXPECT_TRUE(summary.fell);  // damping alone cannot hold a standing robot
}

TEST(SimRun, NearestRankPercentileIsASampleOfTheRun) {
  // 1..100 shuffled: the p-th percentile is the sample ceil(p n).
  std::vector<double> v;
  for (int k = 100; k >= 1; --k) v.push_back(static_cast<double>((k * 37) % 100 + 1));
  EXPECT_EQ(NearestRankPercentile(v, 0.95), 95.0);
  EXPECT_EQ(NearestRankPercentile(v, 0.99), 99.0);
  EXPECT_EQ(NearestRankPercentile(v, 0.5), 50.0);
  EXPECT_EQ(NearestRankPercentile(v, 1.0), 100.0);
  EXPECT_EQ(NearestRankPercentile(v, 0.001), 1.0);
  // Ten samples: the 95th is the largest (ceil 9.5 = 10), the 90th the ninth.
  std::vector<double> ten = {0.3, 0.1, 0.2, 0.9, 0.5, 0.4, 0.8, 0.7, 0.6, 1.0};
  EXPECT_EQ(NearestRankPercentile(ten, 0.95), 1.0);
  EXPECT_EQ(NearestRankPercentile(ten, 0.9), 0.9);
  std::vector<double> one = {0.25};
  EXPECT_EQ(NearestRankPercentile(one, 0.99), 0.25);
  std::vector<double> none;
  EXPECT_EQ(NearestRankPercentile(none, 0.95), 0.0);
}

TEST(SimRun, SupportPolygonMarginIsSignedDistance) {
  // Two 0.24 x 0.12 feet 0.2 m apart (centres at y = +-0.1): the hull is 0.24 x 0.32.
  std::vector<Eigen::Vector2d> points;
  for (double y : {0.1, -0.1}) {
    for (double dx : {-0.12, 0.12}) {
      for (double dy : {-0.06, 0.06}) points.push_back({dx, y + dy});
    }
  }
  points.push_back({0.0, 0.0});  // an interior point is dropped
  const auto hull = ConvexHull(points);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(SignedDistanceToPolygon(hull, {0.0, 0.0}), 0.12, 1e-12);       // nearest edges: the toes and heels
  EXPECT_NEAR(SignedDistanceToPolygon(hull, {0.10, 0.15}), 0.01, 1e-12);
  EXPECT_NEAR(SignedDistanceToPolygon(hull, {0.0, 0.20}), -0.04, 1e-12);     // outside the left foot's edge
  EXPECT_NEAR(SignedDistanceToPolygon(hull, {0.15, 0.19}), -std::hypot(0.03, 0.03), 1e-12);  // beyond a corner
  EXPECT_TRUE(std::isnan(SignedDistanceToPolygon({{0, 0}, {1, 0}}, {0, 0})));  // degenerate
}

TEST(SimRun, EveryScenarioFileLoads) {
  int count = 0;
  // host_sim/scenarios/terrain/ (the robustness sweeps' terrains) included.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kSource + "/host_sim/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    Scenario s;
    EXPECT_NO_THROW(s = LoadScenario(entry.path().string())) << entry.path();
    EXPECT_EQ(s.name, entry.path().stem().string());
    EXPECT_GT(s.duration_s, 0.0) << entry.path();
  }
  EXPECT_GE(count, 35);
  // A bad file is refused with its name and line.
  const std::string bad = ::testing::TempDir() + "/bad_scenario.yaml";
  std::ofstream(bad) << "name: bad\nfaults:\n  - {type: meteor_strike, time: 1}\n";
  try {
    (void)LoadScenario(bad);
    ADD_FAILURE() << "an unknown fault type was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("bad_scenario.yaml:3"), std::string::npos) << e.what();
  }
}

TEST(SimRun, AScenarioCanChooseTheSolver) {
  // sim: {solver: ...} in a scenario overrides robot.yaml's sim.solver; the
  // balance-board scenarios ask for the exact one (docs/simulator.md).
  const std::string file = ::testing::TempDir() + "/solver_scenario.yaml";
  std::ofstream(file) << "name: solver_scenario\nsim: {solver: exact}\n";
  Scenario s = LoadScenario(file);
  EXPECT_EQ(s.solver, "exact");
  EXPECT_EQ(LoadScenario(kSource + "/host_sim/scenarios/walk_balance_board.yaml").solver, "exact");
  EXPECT_EQ(LoadScenario(kSource + "/host_sim/scenarios/stand.yaml").solver, "");
  const Inputs& in = Shared();
  for (const bool robot_exact : {false, true}) {
    for (const char* solver : {"exact", "quick", ""}) {
      SimSettings settings = in.settings;
      settings.exact_solver = robot_exact;
      Scenario st = Stand(0.1);
      st.solver = solver;
      Simulation sim(in.model, in.can, settings, st, SimulationOptions{});
      const bool expected = std::string(solver).empty() ? robot_exact : std::string(solver) == "exact";
      EXPECT_EQ(sim.World().Options().exact_solver, expected) << solver << " over robot exact=" << robot_exact;
    }
  }
  // A solver ODE does not have, or another physics key in a scenario (it
  // would be lost: the physics is robot.yaml's), is refused with its line.
  const std::pair<const char*, const char*> refused[] = {
      {"name: solver_scenario\nsim:\n  solver: lcp\n", "solver_scenario.yaml:3"},
      {"name: solver_scenario\nsim:\n  solver: exact\n  quickstep_iterations: 40\n", "solver_scenario.yaml:4"}};
  for (const auto& [text, where] : refused) {
    std::ofstream(file) << text;
    try {
      (void)LoadScenario(file);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  }
}

TEST(SimRun, AScenarioCanChooseTheJointMotionBetweenPhysicsSteps) {
  // sim: {joint_motion: move_on | hold} overrides robot.yaml's (move_on;
  // hold is the model before session 12: host_sim/actuators.hpp).
  const Inputs& in = Shared();
  EXPECT_TRUE(in.settings.joints_move_on);
  const std::string file = ::testing::TempDir() + "/joint_motion_scenario.yaml";
  std::ofstream(file) << "name: joint_motion_scenario\nsim: {joint_motion: move_on}\n";
  EXPECT_EQ(LoadScenario(file).joints_move_on, std::optional<bool>(true));
  EXPECT_EQ(LoadScenario(kSource + "/host_sim/scenarios/walk.yaml").joints_move_on, std::nullopt);
  EXPECT_EQ(LoadScenario(kSource + "/host_sim/scenarios/walk_edge_landing.yaml").joints_move_on,
            std::optional<bool>(false));
  for (const bool robot_moves_on : {false, true}) {
    for (const std::optional<bool> motion : {std::optional<bool>(true), std::optional<bool>(false), std::optional<bool>()}) {
      SimSettings settings = in.settings;
      settings.joints_move_on = robot_moves_on;
      Scenario st = Stand(0.1);
      st.joints_move_on = motion;
      Simulation sim(in.model, in.can, settings, st, SimulationOptions{});
      const bool expected = motion.value_or(robot_moves_on);
      for (size_t k = 0; k < static_cast<size_t>(in.model.num_joints()); ++k) {
        EXPECT_EQ(sim.Actuator(k).Parameters().joint_moves_on, expected) << motion.has_value() << " joint " << k;
      }
    }
  }
  std::ofstream(file) << "name: joint_motion_scenario\nsim:\n  joint_motion: interpolate\n";
  try {
    (void)LoadScenario(file);
    ADD_FAILURE() << "an unknown joint_motion was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("joint_motion_scenario.yaml:3"), std::string::npos) << e.what();
  }
}

TEST(SimRun, AScenarioSetsTheTouchdownParameters) {
  // walk: heel_strike_force, contact_ramp, touchdown_speed,
  // replan_vrp_bridge (docs/balance-walking.md, "CoP tracking through
  // touchdowns (session 7)"); absent: not set, the controller's values.
  const std::string file = ::testing::TempDir() + "/touchdown_scenario.yaml";
  std::ofstream(file) << "name: touchdown_scenario\nwalk: {type: straight, steps: 2, step_length: 0.1, step_duration: 1.0,"
                         " heel_strike_force: 40, contact_ramp: 0.06, touchdown_speed: 0.03,"
                         " replan_vrp_bridge: 0.1, start_vrp_bridge: 0.3}\n";
  const Scenario s = LoadScenario(file);
  EXPECT_DOUBLE_EQ(s.heel_strike_force_N.value_or(0.0), 40.0);
  EXPECT_DOUBLE_EQ(s.contact_ramp_s.value_or(0.0), 0.06);
  EXPECT_DOUBLE_EQ(s.touchdown_speed_mps.value_or(0.0), 0.03);
  EXPECT_DOUBLE_EQ(s.replan_vrp_bridge_s.value_or(0.0), 0.1);
  EXPECT_DOUBLE_EQ(s.start_vrp_bridge_s.value_or(0.0), 0.3);
  const Scenario d = LoadScenario(kSource + "/host_sim/scenarios/walk.yaml");
  EXPECT_FALSE(d.heel_strike_force_N.has_value());
  EXPECT_FALSE(d.replan_vrp_bridge_s.has_value());
  EXPECT_FALSE(d.start_vrp_bridge_s.has_value());
  for (const char* bad : {"heel_strike_force: 0", "contact_ramp: 0", "touchdown_speed: -0.1",
                          "replan_vrp_bridge: -0.1", "start_vrp_bridge: -0.2", "start_vrp_bridge: .nan", "transfer_split: -1"}) {
    std::ofstream(file) << "name: touchdown_scenario\nwalk: {type: straight, steps: 2, " << bad << "}\n";
    EXPECT_THROW((void)LoadScenario(file), std::runtime_error) << bad;
  }
}

TEST(SimRun, AWalkKeyTheReaderDoesNotKnowIsRefusedWithItsLine) {
  // A misspelt or retired walk key (full_ramp_force went with its option)
  // used to be ignored: the run went on with the default it meant to change.
  const std::string file = ::testing::TempDir() + "/unknown_walk_key.yaml";
  for (const char* walk : {"{type: straight, steps: 2, full_ramp_force: 1500}",
                           "{type: straight, steps: 2, recovery: {enabeld: false}}"}) {
    std::ofstream(file) << "name: unknown_walk_key\nwalk: " << walk << "\n";
    try {
      (void)LoadScenario(file);
      ADD_FAILURE() << "accepted: " << walk;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file + ":2:"), std::string::npos) << what;
      EXPECT_NE(what.find("unknown key"), std::string::npos) << what;
    }
  }
  std::ofstream(file) << "name: unknown_walk_key\nwalk: {type: straight, steps: 2, recovery: {enabled: false}}\n";
  EXPECT_EQ(LoadScenario(file).recovery_enabled, std::optional<bool>(false));
}

TEST(SimRun, AScenarioSetsTheToeOff) {
  // walk: toe_off, knee_soft, ankle_soft (the step machine's reactive
  // toe-off, docs/balance-walking.md "Reactive toe-off"); absent: the
  // robot's (controller.yaml); bad ranges refused with their line.
  const std::string file = ::testing::TempDir() + "/toe_off_scenario.yaml";
  std::ofstream(file) << "name: toe_off_scenario\nwalk: {type: straight, steps: 2, toe_off: true,"
                         " knee_soft: [0.25, 2.3], ankle_soft: [-0.7, 0.5]}\n";
  const Scenario s = LoadScenario(file);
  EXPECT_EQ(s.toe_off, std::optional<bool>(true));
  ASSERT_TRUE(s.knee_soft_rad && s.knee_soft_rad->size() == 2u);
  ASSERT_TRUE(s.ankle_soft_rad && s.ankle_soft_rad->size() == 2u);
  EXPECT_DOUBLE_EQ((*s.knee_soft_rad)[0], 0.25);
  EXPECT_DOUBLE_EQ((*s.ankle_soft_rad)[1], 0.5);
  const Scenario d = LoadScenario(kSource + "/host_sim/scenarios/walk_fast_1s.yaml");
  EXPECT_FALSE(d.toe_off.has_value());
  EXPECT_FALSE(d.knee_soft_rad.has_value());
  for (const char* bad : {"knee_soft: [0.3, 0.2]", "knee_soft: [0.3]", "ankle_soft: 0.5", "ankle_soft: [.nan, 0.5]"}) {
    std::ofstream(file) << "name: toe_off_scenario\nwalk:\n  type: straight\n  " << bad << "\n";
    try {
      (void)LoadScenario(file);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("toe_off_scenario.yaml:4"), std::string::npos) << e.what();
    }
  }
}

TEST(SimRun, AHardShoveIsAFallAndIsReportedAsOne) {
  // The fall detector must be able to say yes: 400 N for 0.3 s (120 N s,
  // about 2 m/s of CoM velocity) is far beyond what stiff joints absorb.
  const Inputs& in = Shared();
  Scenario s = Stand(2.5);
  s.pushes.push_back({"torso", 0.5, 0.3, Eigen::Vector3d(400, 0, 0)});
  Simulation sim(in.model, in.can, in.settings, s, SimulationOptions{});
  sim.Run();
  const SimulationSummary& summary = sim.Finish();
  ASSERT_TRUE(summary.fell);
  EXPECT_GT(summary.fall_time_s, 0.5);
  EXPECT_LT(summary.fall_time_s, 2.5);
}

TEST(SimRun, EveryTerrainBuildsAndTheRobotStandsOnIt) {
  const Inputs& in = Shared();
  for (TerrainKind kind : {TerrainKind::kSlope, TerrainKind::kSteps, TerrainKind::kDebris, TerrainKind::kBalanceBoard,
                           TerrainKind::kBox}) {
    Scenario s = Stand(0.5);
    s.terrain.kind = kind;
    s.terrain.board_pivot_damping_Nms = 200.0;  // a stiff pivot: 0.5 s on the board is a build check
    Simulation sim(in.model, in.can, in.settings, s, SimulationOptions{});
    sim.Run();
    const SimulationSummary& summary = sim.Finish();
    EXPECT_FALSE(summary.fell) << static_cast<int>(kind);
    const Eigen::Vector3d com = sim.World().CenterOfMass();
    EXPECT_TRUE(com.allFinite());
    // On the board the robot stands higher by the board's top.
    const double expected_z = kind == TerrainKind::kBalanceBoard ? 1.01 + 0.11 : 1.01;
    EXPECT_NEAR(com.z(), expected_z, 0.03) << static_cast<int>(kind);
  }
}

TEST(SimRun, ASlowBusMissesItsCommandDeadlines) {
  // The arm bus (7 joints, 500 Hz) at classic-CAN speed, no bit-rate switch
  // gain: 14 frames of about 200 us do not fit in its 2 ms period, so the
  // commands of one period are still queued when the next begins.
  const Inputs& in = Shared();
  protocol::CanConfig slow = in.can;
  for (auto& bus : slow.buses) {
    if (bus.name == "can5") bus.timing = hal::CanBitTiming{125000, 125000};
  }
  Simulation sim(in.model, slow, in.settings, Stand(0.3), SimulationOptions{});
  sim.Run();
  const SimulationSummary& s = sim.Finish();
  EXPECT_GT(s.command_deadline_misses, 0u);
  EXPECT_GT(s.bus_load[5], 0.95);
}

}  // namespace
}  // namespace wbc::sim
