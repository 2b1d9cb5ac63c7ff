// wbc-tune's units without the optimiser loop: the tuning file (errors name
// file:line), the controller template (paths, levels, what it emits loads
// through the project's loader), the checkpoint (bit-exact round trip), the
// Pareto front and the forked worker map. The end-to-end runs (determinism,
// MPI == one process, resume) are the wbc_tune_cli_* cases.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "control/teleop/motion_file.hpp"
#include "control/teleop/synthetic_motion.hpp"
#include "tools/wbc-tune/controller_template.hpp"
#include "tools/wbc-tune/evaluator.hpp"
#include "tools/wbc-tune/report.hpp"
#include "tools/wbc-tune/scenario_run.hpp"
#include "tools/wbc-tune/tuner.hpp"
#include "tools/wbc-tune/tuning_file.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::tune {
namespace {

const std::string kSource = WBC_SOURCE_DIR;
const std::string kTiny = std::string(WBC_TUNE_TEST_DIR) + "/tiny.yaml";

std::string Scratch() {
  const std::string dir = ::testing::TempDir() + "/wbc_tune_test_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  return dir;
}

/// tiny.yaml with `from` replaced by `to`, in the test's temporary folder.
std::string Variant(const std::string& from, const std::string& to) {
  std::ifstream in(kTiny);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  // Outside the source tree: the starting configuration by absolute path (same line).
  const std::string relative = "../../../boards/default_robot/controller.yaml";
  const size_t c = text.find(relative);
  if (c != std::string::npos) text.replace(c, relative.size(), kSource + "/boards/default_robot/controller.yaml");
  const std::string path = Scratch() + "/variant.yaml";
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& path) {
  try {
    const TuningSpec spec = LoadTuningFile(path, kSource);
    ControllerTemplate t(spec);
    t.CheckAgainstLoader(Scratch());
  } catch (const TuningError& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "";
}

TEST(TuningFile, LoadsTheExampleFiles) {
  const TuningSpec spec = LoadTuningFile(kTiny, kSource);
  EXPECT_EQ(spec.parameters.size(), 3u);
  EXPECT_EQ(spec.training.size(), 1u);
  EXPECT_EQ(spec.held_out.size(), 1u);
  EXPECT_EQ(spec.objectives.size(), 2u);
  EXPECT_EQ(spec.optimizer.seed, 7u);
  EXPECT_TRUE(spec.parameters[1].log_scale);
  EXPECT_EQ(spec.parameters[2].kind, ParameterKind::kLevel);
  EXPECT_EQ(spec.parameters[2].levels, (std::vector<int>{-1, 0}));
  EXPECT_TRUE(std::filesystem::exists(spec.controller_yaml));
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/boards/default_robot/tuning")) {
    SCOPED_TRACE(e.path().string());
    const TuningSpec s = LoadTuningFile(e.path().string(), kSource);
    ControllerTemplate t(s);
    EXPECT_NO_THROW(t.CheckAgainstLoader(Scratch()));
  }
}

TEST(TuningFile, UnknownParameterNamesTheLineAndTheKnownNames) {
  const std::string e = ErrorOf(Variant("controller.tasks.torso.weight", "controller.tasks.torsoo.weight"));
  EXPECT_NE(e.find(".yaml:8: controller.tasks.torsoo.weight: unknown parameter: no 'torsoo'"), std::string::npos) << e;
  EXPECT_NE(e.find("(known: com, torso,"), std::string::npos) << e;
  EXPECT_NE(e.find(", posture,"), std::string::npos) << e;
}

TEST(TuningFile, UnknownLeafIsRefusedByTheProjectLoader) {
  const std::string e = ErrorOf(Variant("controller.tasks.com.kp", "controller.tasks.com.kpp"));
  EXPECT_NE(e.find(".yaml:7: controller.tasks.com.kpp: the controller loader refuses"), std::string::npos) << e;
}

TEST(TuningFile, EmptyRange) {
  const std::string e = ErrorOf(Variant("min: 20, max: 120", "min: 120, max: 20"));
  EXPECT_NE(e.find(".yaml:7: parameters[0]: empty range"), std::string::npos) << e;
  const std::string l = ErrorOf(Variant("levels: [off, 0]", "levels: []"));
  EXPECT_NE(l.find(".yaml:9: parameters[2].levels: empty range"), std::string::npos) << l;
}

TEST(TuningFile, MissingScenario) {
  const std::string e = ErrorOf(Variant("scenario: push,", "scenario: pussh,"));
  EXPECT_NE(e.find(".yaml:12: scenarios.training[0]: missing scenario 'pussh'"), std::string::npos) << e;
  EXPECT_NE(e.find("known: "), std::string::npos) << e;
}

// The slides tune over replays of teleoperated sequences: a run can name a
// recorded operator motion; a missing file is refused with its line, and the
// rollout goes through the teleop pipeline (RunScenario throws when the
// teleop hook reported nothing).
TEST(TuningFile, MotionRunsReplayTheOperatorThroughTheTeleopPipeline) {
  const std::string e = ErrorOf(Variant("scenario: push,", "scenario: teleop, motion: nowhere.motion,"));
  EXPECT_NE(e.find(".yaml:12: scenarios.training[0].motion: missing motion file"), std::string::npos) << e;

  teleop::SyntheticMotion motion;
  ASSERT_TRUE(motion.Add({teleop::MotionSegmentKind::kStill, 0.5, 1, 0.0}));
  ASSERT_TRUE(motion.Add({teleop::MotionSegmentKind::kWave, 1.0, 1, 0.0}));
  std::vector<teleop::HumanMotionFrame> frames;
  for (int k = 0; k <= static_cast<int>(motion.Duration() * 100.0); ++k) {
    frames.push_back(motion.Frame(k / 100.0));
    frames.back().time_s = k / 100.0;
  }
  const std::string file = Scratch() + "/wave.motion";
  std::string error;
  ASSERT_TRUE(teleop::SaveMotionFile(file, frames, error)) << error;
  ScenarioRun run;
  run.name = "teleop";
  run.path = kSource + "/host_sim/scenarios/teleop.yaml";
  run.motion = file;
  run.duration_s = 3.0;
  const RobotContext robot(kSource + "/boards/default_robot/robot.yaml");
  const Metrics m = RunScenario(robot, run, kSource + "/boards/default_robot/controller.yaml");
  EXPECT_EQ(m[static_cast<size_t>(MetricIndex("fall"))], 0.0);
  const double joint_rms = m[static_cast<size_t>(MetricIndex("joint_rms"))];
  EXPECT_TRUE(std::isfinite(joint_rms) && joint_rms >= 0.0 && joint_rms < 0.5) << joint_rms;
  std::filesystem::remove(file);
}

TEST(TuningFile, OtherMistakes) {
  EXPECT_NE(ErrorOf(Variant("joint_rms: 1", "joint_rmss: 1")).find("unknown metric"), std::string::npos);
  EXPECT_NE(ErrorOf(Variant("scale: log", "scale: lg")).find("linear or log"), std::string::npos);
  EXPECT_NE(ErrorOf(Variant("population: 8", "population: 6")).find("multiple of 4"), std::string::npos);
  EXPECT_NE(ErrorOf(Variant("optimizer:", "optimiser:")).find("tuning.optimiser: unknown key"), std::string::npos);
  EXPECT_NE(ErrorOf(Variant("min: 1, max: 100, scale: log", "min: 0, max: 100, scale: log")).find("min > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Variant("controller.tasks.torso.level", "controller.tasks.torso.kd")).find("task's level"),
            std::string::npos);
  // A value the project's loader refuses (a negative weight) at a bound.
  EXPECT_NE(ErrorOf(Variant("com.kp, min: 20", "com.weight, min: -20")).find("refuses the value -20"), std::string::npos);
}

TEST(ControllerTemplate, DecisionLayoutDefaultsAndEmit) {
  const TuningSpec spec = LoadTuningFile(kTiny, kSource);
  const ControllerTemplate t(spec);
  ASSERT_EQ(t.Dimension(), 3u);
  EXPECT_EQ(t.IntegerDimension(), 1u);
  EXPECT_EQ(t.Lower(), (std::vector<double>{20, 0, 0}));
  EXPECT_EQ(t.Upper(), (std::vector<double>{120, 2, 1}));
  // controller.yaml: com kp 50, torso weight 10 (log10 = 1), torso enabled at level 0 (index 1).
  EXPECT_EQ(t.DefaultDecision(), (std::vector<double>{50, 1, 1}));
  const YAML::Node tuned = YAML::Load(t.Emit({77.5, 2, 0}));
  bool seen_com = false, seen_torso = false;
  for (const auto& task : tuned["controller"]["tasks"]) {
    if (task["name"].as<std::string>() == "com") {
      EXPECT_DOUBLE_EQ(task["kp"].as<double>(), 77.5);
      EXPECT_DOUBLE_EQ(task["weight"].as<double>(), 100.0);  // untouched
      seen_com = true;
    }
    if (task["name"].as<std::string>() == "torso") {
      EXPECT_DOUBLE_EQ(task["weight"].as<double>(), 100.0);  // 10^2
      EXPECT_FALSE(task["enabled"].as<bool>());              // level index 0 = off
      seen_torso = true;
    }
  }
  EXPECT_TRUE(seen_com && seen_torso);
  EXPECT_TRUE(tuned["joint_output"]);  // a complete file: wbc-sim and the firmware read it as it is
  EXPECT_EQ(LoadThroughProjectLoader(t.Emit({77.5, 2, 0}), Scratch() + "/emit.yaml"), "");
  const YAML::Node on = YAML::Load(t.Emit({50, 1, 1}));
  for (const auto& task : on["controller"]["tasks"]) {
    if (task["name"].as<std::string>() == "torso") {
      EXPECT_TRUE(task["enabled"].as<bool>());
      EXPECT_EQ(task["level"].as<int>(), 0);
    }
  }
}

TEST(Checkpoint, RoundTripIsBitExactAndChecksTheFile) {
  const TuningSpec spec = LoadTuningFile(kTiny, kSource);
  TuningState s;
  s.seed = spec.optimizer.seed;
  s.generation = 3;
  s.evaluations = 32;
  s.default_f = {0.1, 1.0 / 3.0};
  s.controller_fingerprint = ControllerTemplate(spec).BaseFingerprint();
  for (int i = 0; i < spec.optimizer.population; ++i) {
    s.population.push_back({{20.0 + i / 7.0, std::sqrt(2.0) * i / 8.0, static_cast<double>(i % 2)},
                            {std::exp(-i / 3.0), 1e-17 * i}});
  }
  const std::string path = Scratch() + "/checkpoint.txt";
  WriteCheckpoint(path, spec, s);
  const TuningState r = ReadCheckpoint(path, spec, 3);
  EXPECT_EQ(r.generation, 3);
  EXPECT_EQ(r.evaluations, 32u);
  EXPECT_EQ(r.default_f, s.default_f);
  EXPECT_EQ(r.controller_fingerprint, s.controller_fingerprint);
  EXPECT_EQ(r.controller_fingerprint.size(), 16u);
  ASSERT_EQ(r.population.size(), s.population.size());
  for (size_t i = 0; i < s.population.size(); ++i) {
    EXPECT_EQ(r.population[i].x, s.population[i].x);  // == on doubles: bit-exact
    EXPECT_EQ(r.population[i].f, s.population[i].f);
  }
  TuningSpec other = spec;
  other.optimizer.seed = 8;
  EXPECT_THROW(ReadCheckpoint(path, other, 3), TuningError);
  EXPECT_THROW(ReadCheckpoint(path + ".none", spec, 3), TuningError);
}

TEST(ParetoFront, NonDominatedSortedAndDeduplicated) {
  std::vector<Individual> pop = {{{}, {1, 5}}, {{}, {2, 2}}, {{}, {3, 3}}, {{}, {0.5, 9}}, {{}, {2, 2}}, {{}, {4, 1}}};
  EXPECT_EQ(ParetoFront(pop), (std::vector<size_t>{3, 0, 1, 5}));
}

// The default chosen again (nothing on the front improved on it) must not
// read as a trade-off.
TEST(Report, VerdictAgainstTheDefault) {
  EXPECT_EQ(VerdictAgainstDefault({1, 2}, {1, 2}), "scores the same as the default on every objective");
  EXPECT_EQ(VerdictAgainstDefault({1, 1.5}, {1, 2}), "dominates the default (no objective worse, one better)");
  EXPECT_EQ(VerdictAgainstDefault({1, 2.5}, {1, 2}), "is dominated by the default");
  EXPECT_EQ(VerdictAgainstDefault({0.5, 2.5}, {1, 2}), "trades one objective against another with the default");
}

/// A scenario run as the tuning file would give it, by name.
ScenarioRun NamedRun(const std::string& name, double duration_s) {
  ScenarioRun run;
  run.name = name;
  run.path = kSource + "/host_sim/scenarios/" + name + ".yaml";
  run.duration_s = duration_s;
  return run;
}

Metrics RunWithTheDefaultController(const ScenarioRun& run) {
  const RobotContext robot(kSource + "/boards/default_robot/robot.yaml");
  return RunScenario(robot, run, kSource + "/boards/default_robot/controller.yaml");
}

double Metric(const Metrics& m, const char* name) {
  const int k = MetricIndex(name);
  EXPECT_GE(k, 0) << name;
  return k >= 0 ? m[static_cast<size_t>(k)] : std::nan("");
}

// The walk metrics come from the walk's own statistics: a two-step walk
// reports a DCM error against its plan and the steps it landed; a run that
// does not walk reports zero for them (not the distance walked, which the
// standing metrics com_rms / dcm_rms measure on a walk).
TEST(ScenarioRun, WalkMetricsComeFromTheWalksStatistics) {
  // One step under the sanitizer (the pipeline is ~10x slower there).
  const int steps = wbc::testing::CasesForThisBuild(2, 1, 1);
  ScenarioRun walk = NamedRun("walk_fast_1s", 1.6 + steps);
  walk.steps = steps;
  const Metrics w = RunWithTheDefaultController(walk);
  EXPECT_EQ(Metric(w, "fall"), 0.0);
  EXPECT_GT(Metric(w, "walk_dcm_rms"), 0.0);
  EXPECT_GE(Metric(w, "walk_dcm_max"), Metric(w, "walk_dcm_rms"));
  EXPECT_LT(Metric(w, "walk_dcm_max"), 0.1);
  EXPECT_EQ(Metric(w, "steps_missed"), 0.0);
  // Commanded against measured CoP: nonzero, and within the sole's size.
  EXPECT_GT(Metric(w, "cop_tracking_rms"), 0.0);
  EXPECT_LT(Metric(w, "cop_tracking_rms"), 0.05);
  // Walking 0.3 m a stride moves the CoM away from where it stood (after one
  // step, 2.6 s, it is 0.09 m on under ASan: the walk has not settled).
  EXPECT_GT(Metric(w, "com_max"), 0.05 * steps);

  const Metrics s = RunWithTheDefaultController(NamedRun("stand", 0.6));
  EXPECT_EQ(Metric(s, "walk_dcm_rms"), 0.0);
  EXPECT_EQ(Metric(s, "walk_dcm_max"), 0.0);
  EXPECT_EQ(Metric(s, "steps_missed"), 0.0);
  EXPECT_GT(Metric(s, "cop_tracking_rms"), 0.0);
}

TEST(ForkMap, KeepsOrderAndScoresAFailedChildAsNaN) {
  const auto r = ForkMap(2, 5, 2, [](size_t i) {
    if (i == 3) throw std::runtime_error("refused on purpose");
    return std::vector<double>{static_cast<double>(i), static_cast<double>(::getpid())};
  });
  ASSERT_EQ(r.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    if (i == 3) {
      EXPECT_TRUE(std::isnan(r[i][0]));
    } else {
      EXPECT_EQ(r[i][0], static_cast<double>(i));
      EXPECT_NE(r[i][1], static_cast<double>(::getpid()));  // ran in a child
    }
  }
}

}  // namespace
}  // namespace wbc::tune
