// wbc-sim --qp-report (host_sim/qp_report.hpp) on the whole-body pipeline in
// the simulator: the report of a walk's ticks, checked against the solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "host_sim/test/csv_files.hpp"
#include "host_sim/test/default_robot_inputs.hpp"
#include "host_sim/whole_body_factory.hpp"

namespace wbc::sim {
namespace {

using testing::DefaultRobot;
using testing::NamedScenario;
using testing::ReadFile;
const std::string kRobotDir = testing::kDefaultRobotDir;

// wbc-sim --qp-report: the tick's QP laid open. The terms it lists are the
// cost the solver minimised (their sum less its constant is the objective),
// the active set holds the whole gradient, and each active constraint's
// multiplier is the sum of its terms' shares; and the run is the same with
// and without it. 4.85 s is 50 ms after the walk's first left landing, the
// sole still ramping in.
TEST(SimWholeBody, TheQpReportLaysOpenTheTicksProblem) {
  const auto& in = DefaultRobot();
  const std::string dir = ::testing::TempDir() + "/wbc_sim_qp_report";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  SimulationOptions options;
  options.out_dir = dir;
  options.capture = false;
  options.qp_report_times_s = {0.0, 2.0, 4.85};
  UseWholeBodyController(options, kRobotDir + "controller.yaml");
  Simulation sim(in.model, in.can, in.settings, NamedScenario("walk", 4.9), options);
  sim.Run();
  sim.Finish();
  // The first central cycle has heard no joint yet: no QP to report.
  EXPECT_NE(ReadFile(dir + "/qp_report_0.000.txt").find("no QP built yet"), std::string::npos);
  int constraints = 0, row_splits = 0;
  for (const char* name : {"/qp_report_2.000.txt", "/qp_report_4.850.txt"}) {
    const std::string text = ReadFile(dir + name);
    ASSERT_FALSE(text.empty()) << name;
    double objective = 0.0, terms = 1e9, unheld = 1e9;
    std::stringstream lines(text);
    std::set<std::string> names;
    bool in_terms = false;
    for (std::string line; std::getline(lines, line);) {
      std::sscanf(line.c_str(), "objective %lf; the terms' sum less their constant %lf", &objective, &terms);
      std::sscanf(line.c_str(), "gradient left unheld by the active set (stationarity of the split) %lf", &unheld);
      if (line.rfind("## ", 0) == 0) in_terms = line.find("cost terms") != std::string::npos;
      if (in_terms && !line.empty() && line[0] != '#') names.insert(line.substr(0, line.find(' ')));
      double multiplier = 0.0, sum = 0.0;
      const std::size_t at = line.find(" multiplier ");
      if (at != std::string::npos &&
          std::sscanf(line.c_str() + at, " multiplier %lf (split's sum %lf)", &multiplier, &sum) == 2) {
        EXPECT_NEAR(sum, multiplier, 1e-6 * std::max(1.0, std::abs(multiplier))) << name << ": " << line;
        ++constraints;
      }
      if (line.find(" by row: ") != std::string::npos) ++row_splits;
    }
    EXPECT_NEAR(terms, objective, 1e-6 * std::max(1.0, std::abs(objective))) << name;
    EXPECT_LT(unheld, 1e-6) << name;
    for (const char* task : {"com", "torso", "posture", "reg_qdd", "reg_force"}) EXPECT_TRUE(names.count(task)) << name << " " << task;
    EXPECT_NE(text.find("l_sole: fx"), std::string::npos) << name;
    EXPECT_NE(text.find("r_sole: fx"), std::string::npos) << name;
  }
  EXPECT_GT(constraints, 0);  // a landing sole holds some of its bounds
  EXPECT_EQ(row_splits, constraints);  // each split by term comes with its split by row
  // The report only reads the controller (and its row scratch, rewritten
  // every tick): the run is the same without it, byte for byte.
  const std::string plain = dir + "/plain";
  std::filesystem::create_directories(plain);
  SimulationOptions without = options;
  without.out_dir = plain;
  without.qp_report_times_s.clear();
  Simulation again(in.model, in.can, in.settings, NamedScenario("walk", 4.9), without);
  again.Run();
  again.Finish();
  const std::string log = ReadFile(dir + "/log.csv");
  ASSERT_GT(log.size(), 1000u);
  EXPECT_TRUE(log == ReadFile(plain + "/log.csv"));
  EXPECT_TRUE(ReadFile(dir + "/controller.csv") == ReadFile(plain + "/controller.csv"));
}

}  // namespace
}  // namespace wbc::sim
