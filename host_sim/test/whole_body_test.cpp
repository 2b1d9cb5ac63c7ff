// The whole-body pipeline (estimator -> whole-body QP with the DCM balance ->
// joint setpoints) in the simulator's seam, on the default robot with every
// joint board and the central firmware in the loop:
//  - stands 10 s on flat ground (3 s under ASan), every QP tick solved, the CoM still;
//  - a scenario's keyframes reach it: the weight shift moves the CoM toward
//    the loaded foot and back, without a QP failure;
//  - two runs are byte-identical;
//  - walks a few steps (walk mode: heel strikes, distance, DCM error, CoP inside the support);
//  - a bad controller file stops before the run with the file named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "firmware/central/whole_body/whole_body_setup_yaml.hpp"
#include "host_sim/test/csv_files.hpp"
#include "host_sim/test/default_robot_inputs.hpp"
#include "host_sim/whole_body_factory.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::sim {
namespace {

using testing::DefaultRobot;
using testing::CsvColumn;
using testing::CsvRows;
using testing::NamedScenario;
using testing::ReadFile;
const std::string kRobotDir = testing::kDefaultRobotDir;

double Statistic(const SimulationSummary& s, const std::string& name) {
  for (const auto& [k, v] : s.controller_statistics) {
    if (k == name) return v;
  }
  ADD_FAILURE() << "no statistic " << name;
  return -1;
}

// One column of a run's log.csv (out_dir).
std::vector<double> LogColumn(const std::string& dir, const std::string& name) {
  return CsvColumn(dir + "/log.csv", name);
}

// 10 s natively; 3 s under the sanitizers and qemu (10x slower there), which
// still covers start-up, settling and steady standing.
TEST(SimWholeBody, StandsTenSeconds) {
  const auto& in = DefaultRobot();
  SimulationOptions options;
  UseWholeBodyController(options, kRobotDir + "controller.yaml");
  const int seconds = wbc::testing::CasesForThisBuild(10, 3, 3);
  Simulation sim(in.model, in.can, in.settings, NamedScenario("stand", seconds), options);
  sim.Run();
  const SimulationSummary& s = sim.Finish();
  EXPECT_FALSE(s.fell) << "fell at " << s.fall_time_s << " s: " << s.fall_reason;
  EXPECT_EQ(s.central_cycles, 1000u * static_cast<unsigned>(seconds));
  EXPECT_EQ(Statistic(s, "qp_failures"), 0.0);
  EXPECT_LE(Statistic(s, "waiting_ticks"), 5.0);  // until every joint has reported
  EXPECT_LT(s.com_error_max_m, 0.01);
  std::printf("whole-body stand 10 s: CoM error max %.4f m rms %.4f m, CoP-CoM max %.4f m\n", s.com_error_max_m,
              s.com_error_rms_m, s.cop_error_max_m);
}

TEST(SimWholeBody, KeyframesShiftTheWeight) {
  const auto& in = DefaultRobot();
  SimulationOptions options;
  UseWholeBodyController(options, kRobotDir + "controller.yaml");
  // weight_shift.yaml: 80 % on the left foot from 1 s (ramped), back to 50 % from 4 s.
  Simulation sim(in.model, in.can, in.settings, NamedScenario("weight_shift", 7.0), options);
  sim.Run();
  const SimulationSummary& s = sim.Finish();
  EXPECT_FALSE(s.fell) << "fell at " << s.fall_time_s << " s: " << s.fall_reason;
  EXPECT_EQ(Statistic(s, "qp_failures"), 0.0);
  // The feet are 0.2 m apart: 80 % on the left puts the CoM 0.06 m toward it.
  EXPECT_GT(s.com_error_max_m, 0.04);
  EXPECT_LT(s.com_error_max_m, 0.08);
  // The split follows the DCM law's CMP, so both soles' CoPs stay inside
  // them while the CoM moves. Held at the keyframe's 50 % while the CoM was
  // still over the left foot, it sent both CoPs to their +y edges and the
  // soles rolled: 31.4 mm max, 4.4 mm rms (1.5 / 0.6 mm since session 13).
  EXPECT_LT(s.cop_tracking_error_max_m, 0.01);
  EXPECT_LT(s.cop_tracking_error_rms_m, 0.002);
  std::printf("weight shift: CoP tracking max %.4f m rms %.4f m\n", s.cop_tracking_error_max_m, s.cop_tracking_error_rms_m);
}

// squat.yaml asks the CoM 9 cm down (com_height keyframe at 1 s, reached by
// 2.5 s). The stand's DCM reference and ω follow that height
// (StandBehaviour::SetComHeight); when they stayed at the start height the
// momentum task pulled the CoM back up and it went 5.6 cm down (8.6 cm now).
TEST(SimWholeBody, ASquatReachesTheCommandedDepth) {
  const auto& in = DefaultRobot();
  const std::string dir = ::testing::TempDir() + "/wbc_sim_squat";
  std::filesystem::create_directories(dir);
  SimulationOptions options;
  options.out_dir = dir;
  UseWholeBodyController(options, kRobotDir + "controller.yaml");
  Simulation sim(in.model, in.can, in.settings, NamedScenario("squat", 3.0), options);
  sim.Run();
  const SimulationSummary& s = sim.Finish();
  EXPECT_FALSE(s.fell) << "fell at " << s.fall_time_s << " s: " << s.fall_reason;
  EXPECT_EQ(Statistic(s, "qp_failures"), 0.0);
  const std::vector<double> z = LogColumn(dir, "com_z");
  // Against the settled height at 0.5 s (the log's rows are 10 ms apart).
  const double depth = z[std::min<std::size_t>(50, z.size() - 1)] - *std::min_element(z.begin(), z.end());
  EXPECT_GT(depth, 0.08);
  EXPECT_LT(depth, 0.10);
  std::printf("squat: the CoM went %.4f m down (0.09 m asked)\n", depth);
}

TEST(SimWholeBody, RunsAreByteIdentical) {
  const auto& in = DefaultRobot();
  const std::string root = ::testing::TempDir() + "/wbc_sim_whole_body_determinism";
  std::string logs[2];
  for (int run = 0; run < 2; ++run) {
    const std::string dir = root + "/" + std::to_string(run);
    std::filesystem::create_directories(dir);
    SimulationOptions options;
    options.out_dir = dir;
    UseWholeBodyController(options, kRobotDir + "controller.yaml");
    Simulation sim(in.model, in.can, in.settings, NamedScenario("push", 2.5), options);
    sim.Run();
    sim.Finish();
    logs[run] = ReadFile(dir + "/log.csv") + ReadFile(dir + "/summary.json");
  }
  ASSERT_GT(logs[0].size(), 1000u);
  EXPECT_TRUE(logs[0] == logs[1]);
}

// controller.csv at 1 kHz: its first row comes before the QP holds any
// frame. The header was written from that row, so it lacked the per-frame
// columns (l_sole_wy, ...) that every later row then appended: values under
// no name, or another column's (session 13 found it, session 14 fixed it).
// The factory's columns are now fixed (NaN while a frame is absent), and the
// writer keys each row to the header by name, counting what it drops: here
// a trace that leaves a column out of one row and adds one later.
TEST(SimWholeBody, TheControllerLogKeepsItsColumnsAtAnyRate) {
  const auto& in = DefaultRobot();
  for (const bool disturb : {false, true}) {
    const std::string dir = ::testing::TempDir() + "/wbc_sim_controller_log_" + std::to_string(disturb);
    std::filesystem::create_directories(dir);
    SimulationOptions options;
    options.out_dir = dir;
    options.log_rate_hz = 1000.0;
    UseWholeBodyController(options, kRobotDir + "controller.yaml");
    int calls = 0;
    if (disturb) {
      auto trace = options.controller_trace;
      options.controller_trace = [trace, &calls](central::RobotController& c,
                                                 std::vector<std::pair<std::string, double>>& out) {
        trace(c, out);
        if (calls == 2) out.erase(out.begin() + 1);  // "phase"
        if (calls >= 5) out.push_back({"late", 1.0});
        ++calls;
      };
    }
    Simulation sim(in.model, in.can, in.settings, NamedScenario("stand", 0.05), options);
    sim.Run();
    const SimulationSummary& s = sim.Finish();
    const std::vector<std::vector<std::string>> rows = CsvRows(dir + "/controller.csv");
    ASSERT_GT(rows.size(), 40u);
    const std::vector<std::string>& header = rows.front();
    auto has = [&](const char* name) { return std::find(header.begin(), header.end(), name) != header.end(); };
    EXPECT_TRUE(has("l_sole_wy")) << "the header lacks the per-frame columns";
    EXPECT_TRUE(has("torso_pitch_est"));
    EXPECT_FALSE(has("late"));
    for (std::size_t r = 1; r < rows.size(); ++r) ASSERT_EQ(rows[r].size(), header.size()) << "row " << r;
    // A column left out of a later row is written as nan under its name.
    if (disturb) {
      const auto phase = static_cast<std::size_t>(std::find(header.begin(), header.end(), "phase") - header.begin());
      ASSERT_LT(phase, header.size());
      int nan_rows = 0;
      for (std::size_t r = 1; r < rows.size(); ++r) nan_rows += rows[r][phase] == "nan" ? 1 : 0;
      EXPECT_EQ(nan_rows, 1);
      EXPECT_EQ(s.controller_log_columns_dropped, static_cast<uint64_t>(calls - 5));
      EXPECT_GT(s.controller_log_columns_dropped, 0u);
    } else {
      EXPECT_EQ(s.controller_log_columns_dropped, 0u);
    }
  }
}

// A walk the pipeline refuses at its start (here: a plan of no steps) runs no
// walk tick; the summary must still show the refusal, and the robot stands.
TEST(SimWholeBody, ARefusedWalkIsReported) {
  const auto& in = DefaultRobot();
  SimulationOptions options;
  UseWholeBodyController(options, kRobotDir + "controller.yaml");
  Scenario sc = NamedScenario("walk", 1.5);
  sc.steps = 0;
  sc.walk_start_s = 0.5;
  Simulation sim(in.model, in.can, in.settings, sc, options);
  sim.Run();
  const SimulationSummary& s = sim.Finish();
  EXPECT_FALSE(s.fell) << "fell at " << s.fall_time_s << " s: " << s.fall_reason;
  EXPECT_EQ(Statistic(s, "walks_refused"), 1.0);
  EXPECT_EQ(Statistic(s, "walks_finished"), 0.0);
}

// Walking in the pipeline (issue 8): a few steps of 0.175 m at 1.5 s per step
// on flat ground, every joint board and the estimator in the loop. The long
// gaits (THOR's 10 steps, 0.3 m strides, turning, backwards, sideways) are
// scenarios run from the CLI (docs/balance-walking.md).
TEST(SimWholeBody, WalksAFewSteps) {
  const auto& in = DefaultRobot();
  SimulationOptions options;
  UseWholeBodyController(options, kRobotDir + "controller.yaml");
  options.out_dir = ::testing::TempDir() + "/wbc_sim_walks_a_few_steps";
  std::filesystem::remove_all(options.out_dir);
  Scenario sc = NamedScenario("walk", 0.0);
  sc.steps = wbc::testing::CasesForThisBuild(3, 2, 2);
  sc.step_length_m = 0.175;
  sc.step_duration_s = 1.5;
  sc.swing_apex_m = 0.05;
  sc.walk_start_s = 0.5;
  // start, the first transfer (stretched to 1 s), the first swing, the other steps, the final
  // transfer and 1 s to settle (0.3 s was too short for the walk of 2 steps to report finished).
  sc.duration_s = 0.5 + 1.0 + 1.2 + 1.5 * (sc.steps - 1) + 1.5 + 1.0;
  Simulation sim(in.model, in.can, in.settings, sc, options);
  sim.Run();
  const SimulationSummary& s = sim.Finish();
  EXPECT_FALSE(s.fell) << "fell at " << s.fall_time_s << " s: " << s.fall_reason;
  EXPECT_EQ(Statistic(s, "qp_failures"), 0.0);
  EXPECT_EQ(Statistic(s, "walk_heel_strikes"), sc.steps);
  EXPECT_EQ(Statistic(s, "walks_finished"), 1.0);
  // The last step lands beside the other foot: the feet move (steps - 1) strides.
  EXPECT_NEAR(s.feet_travel_m[0], 0.175 * (sc.steps - 1), 0.03);
  EXPECT_NEAR(s.feet_travel_m[1], 0.0, 0.03);
  // 27.3 mm (21.7 mm with the angular_momentum weight 0.001; 44 mm before the
  // actuator feed-forward and the pelvis task: docs/balance-walking.md).
  EXPECT_LT(Statistic(s, "walk_dcm_error_max_m"), 0.035);
  // The measured CoP stays on the feet (the contact points' hull; ODE's contacts sit on the
  // sole boxes, within millimetres of it): a CoP or polygon computed off the feet fails this.
  // 17.8 mm inside now (18.5 mm with the angular_momentum weight 0.001, 1 mm
  // before the tracking fix).
  EXPECT_GT(s.cop_margin_min_m, 0.005);
  // CoP tracking (Feng Fig. 4): the measured CoP against the one the QP
  // commands; the heel strikes dominate (docs/balance-walking.md, "CoP
  // tracking"; 13.4 mm rms, 88 mm max measured on the host build). A
  // commanded CoP traced in another frame or instant fails this.
  EXPECT_GT(s.cop_tracking_error_rms_m, 0.0);
  EXPECT_LT(s.cop_tracking_error_rms_m, 0.02);
  // The percentiles are samples of the same error: ordered, and below the max.
  EXPECT_GT(s.cop_tracking_error_p95_m, 0.0);
  EXPECT_LE(s.cop_tracking_error_p95_m, s.cop_tracking_error_p99_m);
  EXPECT_LE(s.cop_tracking_error_p99_m, s.cop_tracking_error_max_m);
  // In double support no task asks the soles to push tangentially against
  // each other: the QP's commands (controller.csv) have no squeeze, the part
  // of fx or fy that one sole takes and the other gives back. With the force
  // regularisation at 1e-9 the solve left some: here 0.90 N rms, 8.1 N at
  // most (measured); 1.6-3.0 N rms, up to 15.6 N, in the scenarios' flat walks,
  // more than a sole landed on an edge holds (controller.yaml reg_force;
  // docs/unmodelled-terrain.md, "The soles' squeeze (session 16)").
  const std::string controller_csv = options.out_dir + "/controller.csv";
  const std::vector<double> l_fz = CsvColumn(controller_csv, "l_fz_cmd"), r_fz = CsvColumn(controller_csv, "r_fz_cmd");
  const std::vector<double> l_f[2] = {CsvColumn(controller_csv, "l_fx_cmd"), CsvColumn(controller_csv, "l_fy_cmd")};
  const std::vector<double> r_f[2] = {CsvColumn(controller_csv, "r_fx_cmd"), CsvColumn(controller_csv, "r_fy_cmd")};
  ASSERT_GT(l_fz.size(), 100u);
  for (const std::vector<double>* c : {&r_fz, &l_f[0], &l_f[1], &r_f[0], &r_f[1]}) ASSERT_EQ(c->size(), l_fz.size());
  double squeeze_sq = 0.0, squeeze_max = 0.0;
  int double_support_rows = 0;
  for (std::size_t r = 0; r < l_fz.size(); ++r) {
    if (!(l_fz[r] > 1.0 && r_fz[r] > 1.0)) continue;
    ++double_support_rows;
    for (int axis = 0; axis < 2; ++axis) {
      const double a = l_f[axis][r], b = r_f[axis][r];
      const double squeeze = a * b < 0.0 ? std::min(std::abs(a), std::abs(b)) : 0.0;
      squeeze_sq += squeeze * squeeze;
      squeeze_max = std::max(squeeze_max, squeeze);
    }
  }
  ASSERT_GT(double_support_rows, 50);
  const double squeeze_rms = std::sqrt(squeeze_sq / (2.0 * double_support_rows));
  EXPECT_LT(squeeze_rms, 0.3);
  EXPECT_LT(squeeze_max, 3.0);
  std::printf("walk %d steps: feet moved %.3f m, DCM error max %.4f m rms %.4f m, CoP margin min %.4f m, "
              "CoP tracking max %.4f m rms %.4f m p95 %.4f m p99 %.4f m; the soles' squeeze in double support "
              "rms %.2f N, max %.2f N\n",
              sc.steps, s.feet_travel_m[0], Statistic(s, "walk_dcm_error_max_m"), Statistic(s, "walk_dcm_error_rms_m"),
              s.cop_margin_min_m, s.cop_tracking_error_max_m, s.cop_tracking_error_rms_m, s.cop_tracking_error_p95_m,
              s.cop_tracking_error_p99_m, squeeze_rms, squeeze_max);
}

TEST(SimWholeBody, BadControllerFileNamesTheFile) {
  const std::string path = ::testing::TempDir() + "/bad_controller.yaml";
  std::ofstream(path) << "controller:\n  formulation: sideways\n";
  SimulationOptions options;
  try {
    UseWholeBodyController(options, path);
    FAIL() << "accepted a bad controller file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// The default controller file without the lines that start with any of `drop`, plus `extra`.
std::string ControllerFileWith(std::initializer_list<const char*> drop, const std::string& extra) {
  std::ifstream in(kRobotDir + "controller.yaml");
  std::stringstream text;
  for (std::string line; std::getline(in, line);) {
    bool keep = true;
    for (const char* d : drop) keep = keep && line.rfind(d, 0) != 0;
    if (keep) text << line << "\n";
  }
  return text.str() + extra;
}

TEST(SimWholeBody, BadSetupSectionsAreRefusedWithTheirKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"actuator_feedforward: {force_loop_kp: -1}\n", "actuator_feedforward.force_loop_kp"},
      {"actuator_feedforward: {series_elastic: .nan}\n", "actuator_feedforward.series_elastic"},
      {"actuator_feedforward: {rotor: 1}\n", "actuator_feedforward.rotor: unknown key"},
      {"actuator_feedforward: {rigid: fast}\n", "actuator_feedforward.rigid: expected a number"},
      {"actuator_feedforward: {lag_filter: 0}\n", "actuator_feedforward.lag_filter: a time constant above 0 s"},
      {"actuator_feedforward: {lag_compensation: -0.5}\n", "actuator_feedforward.lag_compensation: must be a finite"},
      {"actuator_feedforward: {force_loop_kp: 8, lag_compensation: 3}\n", "actuator_feedforward.lag_compensation: a share"},
      {"actuator_feedforward: {lag_compensation: 0.5}\n", "actuator_feedforward.lag_compensation: needs force_loop_kp"},
      {"actuator_feedforward: {force_loop_kp: 8, force_loop_damping_ratio: 0, lag_compensation: 0.5}\n",
       "actuator_feedforward.lag_compensation: needs force_loop_kp"},
      {"stand: {com_offset_gain: -0.5}\n", "stand.com_offset_gain: must be a finite number >= 0"},
      {"stand: {com_offset_limit: .inf}\n", "stand.com_offset_limit: must be a finite number >= 0"},
      {"stand: {integrator: 1}\n", "stand.integrator: unknown key (com_offset_gain, com_offset_limit)"},
      {"stand: 0.5\n", "stand: expected a map"},
      {"toe_off: {knee_soft: [0.3, 0.2]}\n", "toe_off.knee_soft: [min, max] finite, min < max"},
      {"toe_off: {ankle_soft: 0.5}\n", "toe_off.ankle_soft: expected [min, max]"},
      {"toe_off: {enabled: maybe}\n", "toe_off.enabled: expected true or false"},
      {"toe_off: {toe_strip: -0.01}\n", "toe_off.toe_strip: must be a finite number >= 0"},
      {"toe_off: {knee: 1}\n", "toe_off.knee: unknown key"},
      {"toe_off: [1]\n", "toe_off: expected a map"},
      {"edge_contact: {enabled: maybe}\n", "edge_contact.enabled: expected true or false"},
      {"edge_contact: {tilt: -0.002}\n", "edge_contact.tilt: must be a finite number >= 0"},
      {"edge_contact: {spring: 400}\n", "edge_contact.spring: unknown key"},
  };
  for (const auto& [section, key] : cases) {
    const std::string path = ::testing::TempDir() + "/bad_setup_section.yaml";
    std::ofstream(path) << ControllerFileWith({"actuator_feedforward:", "stand:", "toe_off:", "edge_contact:"}, section);
    SimulationOptions options;
    try {
      UseWholeBodyController(options, path);
      ADD_FAILURE() << "accepted " << section;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

// controller.yaml edge_contact: every key reaches its member of
// WalkingConfig::edge_contact (the default file has the section off).
TEST(SimWholeBody, TheEdgeContactSectionReachesTheWalkingConfig) {
  const std::string path = ::testing::TempDir() + "/edge_contact_section.yaml";
  std::ofstream(path) << ControllerFileWith({"edge_contact:"},
                                            "edge_contact: {enabled: true, edge_band: 0.02, min_force: 30, tilt: 0.004,"
                                            " stiffness: 100, damping: 20, overshoot: 0.001, window: 0.1, other_margin: 0.03}\n");
  central::WholeBodyRobotSetup<robots::default_robot::Model> setup;
  std::string error;
  ASSERT_TRUE(central::LoadWholeBodySetup(path, setup, error)) << error;
  const behaviour::EdgeContactConfig& c = setup.walking.edge_contact;
  EXPECT_TRUE(c.enabled);
  EXPECT_DOUBLE_EQ(c.edge_band_m, 0.02);
  EXPECT_DOUBLE_EQ(c.min_force_N, 30.0);
  EXPECT_DOUBLE_EQ(c.tilt_rad, 0.004);
  EXPECT_DOUBLE_EQ(c.stiffness_per_s2, 100.0);
  EXPECT_DOUBLE_EQ(c.damping_per_s, 20.0);
  EXPECT_DOUBLE_EQ(c.overshoot_rad, 0.001);
  EXPECT_DOUBLE_EQ(c.landing_window_s, 0.1);
  EXPECT_DOUBLE_EQ(c.other_sole_margin_m, 0.03);
  central::WholeBodyRobotSetup<robots::default_robot::Model> defaults;
  ASSERT_TRUE(central::LoadWholeBodySetup(kRobotDir + "controller.yaml", defaults, error)) << error;
  EXPECT_FALSE(defaults.walking.edge_contact.enabled);
}

// The central side's rotor feed-forward and torque lead (controller.yaml
// actuator_feedforward) assume the boards' force-loop gains; the simulator
// gives its boards robot.yaml's sim.sea_force_loop. Two files, one loop: per
// series-elastic joint, the lead is lag_compensation times the lag of the
// loop the simulator configures (its kd, friction and clamp included), and
// the feed-forward is series_elastic times the reflected inertia over 1 + kp.
TEST(SimWholeBody, TheFeedForwardAndTheLeadAssumeTheSimulatedForceLoops) {
  using Model = robots::default_robot::Model;
  central::WholeBodyRobotSetup<Model> setup;
  std::string error;
  ASSERT_TRUE(central::LoadWholeBodySetup(kRobotDir + "controller.yaml", setup, error)) << error;
  const YAML::Node shipped = YAML::LoadFile(kRobotDir + "controller.yaml")["actuator_feedforward"];
  ASSERT_TRUE(shipped.IsMap());
  const double lead = shipped["lag_compensation"].as<double>(), sea = shipped["series_elastic"].as<double>();
  EXPECT_GT(lead, 0.0);
  const auto& in = DefaultRobot();
  ASSERT_EQ(in.model.joint_bodies.size(), static_cast<std::size_t>(Model::kNumJoints));
  int series_elastic = 0;
  for (std::size_t j = 0; j < in.model.joint_bodies.size(); ++j) {
    const std::string name = Model::kJoints[j].name;
    ASSERT_EQ(in.model.bodies[static_cast<std::size_t>(in.model.joint_bodies[j])].joint_name, name);
    const ActuatorParameters p = ActuatorParametersOf(in.model.actuators[j], in.settings);
    if (!p.series_elastic) {
      EXPECT_EQ(setup.tau_lead_s[j], 0.0) << name;
      continue;
    }
    ++series_elastic;
    const double kp = in.settings.sea_force_kp;
    const double kd = SeaForceLoopKd(p, kp, in.settings.sea_force_damping_ratio);
    EXPECT_NEAR(setup.tau_lead_s[j], lead * SeaForceLoopRampLag(p, kp, kd), 1e-9) << name;
    EXPECT_NEAR(setup.tau_per_qdd[j], sea * p.ReflectedInertia() / (1.0 + kp), 1e-9) << name;
  }
  EXPECT_EQ(series_elastic, 12);  // the legs
}

// The force loops' lag compensation (controller.yaml actuator_feedforward
// lag_compensation, 0.5 by default): at 1.0 s/step the legs' force loops
// deliver the stance ankle's torque 14 ms late, 1 cm of CoP; half the lag,
// led, tracks the commanded CoP to 14.1 mm rms instead of 18.0 (seed 1,
// measured; docs/balance-walking.md, "The walk's start and the force loops'
// lag (session 15)"). The default file's keys reach the setup, and the walk
// tracks closer than with the lead switched off.
TEST(SimWholeBody, TheTorqueLeadTracksTheFastWalksCopCloser) {
  const std::string off = ::testing::TempDir() + "/torque_lead_off.yaml";
  std::ofstream(off) << ControllerFileWith({"actuator_feedforward:"},
                                           "actuator_feedforward: {force_loop_kp: 8, series_elastic: 1.0, rigid: 1.0,"
                                           " force_loop_damping_ratio: 0.8, lag_compensation: 0, lag_filter: 0.002}\n");
  central::WholeBodyRobotSetup<robots::default_robot::Model> setup;
  std::string error;
  ASSERT_TRUE(central::LoadWholeBodySetup(kRobotDir + "controller.yaml", setup, error)) << error;
  EXPECT_EQ(setup.tau_lead_s, (central::ForceLoopLag<robots::default_robot::Model>(8.0, 0.8, 0.5)));
  EXPECT_DOUBLE_EQ(setup.tau_lead_filter_s, 0.002);
  ASSERT_TRUE(central::LoadWholeBodySetup(off, setup, error)) << error;
  for (const double t : setup.tau_lead_s) EXPECT_EQ(t, 0.0);
  const auto& in = DefaultRobot();
  double rms[2] = {0.0, 0.0};
  for (const bool lead : {false, true}) {
    SimulationOptions options;
    UseWholeBodyController(options, lead ? kRobotDir + "controller.yaml" : off);
    Simulation sim(in.model, in.can, in.settings, NamedScenario("walk_fast_1s", 10.0), options);
    sim.Run();
    const SimulationSummary& s = sim.Finish();
    EXPECT_FALSE(s.fell) << (lead ? "with" : "without") << " the lead";
    rms[lead ? 1 : 0] = s.cop_tracking_error_rms_m;
  }
  std::printf("[figure] walk_fast_1s, seed 1: CoP tracking rms %.1f mm without the torque lead, %.1f mm with it\n",
              1e3 * rms[0], 1e3 * rms[1]);
  EXPECT_LT(rms[1], 0.87 * rms[0]);
}

// The walk's start (scenario key walk.start_vrp_bridge, off by default):
// without a bridge the first plan's reference VRP steps 44 mm sideways in
// the walk's first tick, the commanded CoP with it, and the measured CoP
// takes 30 ms to follow (49.9 mm, measured); the start's 0.2 s bridge
// starts the VRP under the CoM. The run: THOR's gait up to 1.5 s into it.
TEST(SimWholeBody, TheStartsBridgeKeepsTheFirstCommandedCopTracked) {
  const auto& in = DefaultRobot();
  double max_error[2] = {0.0, 0.0};
  for (const bool bridge : {false, true}) {
    SimulationOptions options;
    UseWholeBodyController(options, kRobotDir + "controller.yaml");
    Scenario scenario = NamedScenario("walk", 2.5);
    if (bridge) scenario.start_vrp_bridge_s = 0.2;
    Simulation sim(in.model, in.can, in.settings, scenario, options);
    sim.Run();
    const SimulationSummary& s = sim.Finish();
    EXPECT_FALSE(s.fell);
    max_error[bridge ? 1 : 0] = s.cop_tracking_error_max_m;
  }
  std::printf("[figure] THOR's gait, its first 1.5 s: CoP tracking max %.1f mm without the start's bridge, %.1f mm "
              "with 0.2 s\n", 1e3 * max_error[0], 1e3 * max_error[1]);
  EXPECT_GT(max_error[0], 0.03);
  EXPECT_LT(max_error[1], 0.01);
}

// Feng V-A.3: the desired-CoM offset integrated from the measured CoP puts
// the true CoM over the feet when the model's CoM is wrong. The plant's torso
// CoM is 6 cm ahead of the controller's model (the whole robot's 11.8 mm):
// without the integrator the DCM balance holds the model's CoM over the
// feet, so the true one and the measured CoP stay 11.8 mm ahead (measured);
// with it the measured CoP comes back to the feet's middle within 4 s (0.5 mm).
TEST(SimWholeBody, TheCopIntegratorCentresAnUnmodelledComOffset) {
  codegen::RobotModel plant = DefaultRobot().model;
  bool found = false;
  for (codegen::Body& b : plant.bodies) {
    if (b.name == "torso") {
      b.p_BCm.x() += 0.06;
      found = true;
    }
  }
  ASSERT_TRUE(found);
  double cop_ahead_m[2] = {0.0, 0.0};
  for (int on = 0; on < 2; ++on) {
    const std::string dir = ::testing::TempDir() + "/wbc_cop_integrator_" + std::to_string(on);
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/controller.yaml";
    std::ofstream(path) << ControllerFileWith({"stand:"}, on ? "stand: {com_offset_gain: 0.5, com_offset_limit: 0.03}\n"
                                                             : "stand: {com_offset_gain: 0}\n");
    SimulationOptions options;
    options.out_dir = dir;
    UseWholeBodyController(options, path);
    Simulation sim(plant, DefaultRobot().can, DefaultRobot().settings, NamedScenario("stand", 5.0), options);
    sim.Run();
    const SimulationSummary& s = sim.Finish();
    EXPECT_FALSE(s.fell) << "fell at " << s.fall_time_s << " s: " << s.fall_reason;
    // log.csv's last row: the measured CoP against the middle of the feet.
    auto value = [&](const std::string& name) { return LogColumn(dir, name).back(); };
    cop_ahead_m[on] = value("cop_x") - 0.5 * (value("l_foot_x") + value("r_foot_x"));
  }
  EXPECT_GT(cop_ahead_m[0], 0.008) << "the model error should show without the integrator";
  EXPECT_LT(std::abs(cop_ahead_m[1]), 0.003);
  std::printf("measured CoP ahead of the feet after 5 s: %.4f m without the integrator, %.4f m with it\n",
              cop_ahead_m[0], cop_ahead_m[1]);
}

}  // namespace
}  // namespace wbc::sim
