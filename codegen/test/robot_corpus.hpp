#pragma once
// What the model tests share: the robots they run on (the default robot and
// every URDF in ../shared/robots/*/, globbed at run time, so a robot added
// there is covered without a rebuild), the relative error they measure, and
// a table of the worst error per robot and check, printed once at the end so
// that a run shows its margins, not only pass or fail.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wbc::codegen::testing {

/// The default robot first, then the shared robots in name order.
inline std::vector<std::string> RobotUrdfs(const std::string& source_dir, const std::string& shared_robots_dir) {
  std::vector<std::string> out = {source_dir + "/boards/default_robot/default_robot.urdf"};
  const std::filesystem::path dir(shared_robots_dir);
  if (std::filesystem::exists(dir)) {
    for (const auto& d : std::filesystem::directory_iterator(dir)) {
      if (!d.is_directory()) continue;
      for (const auto& f : std::filesystem::directory_iterator(d.path())) {
        if (f.path().extension() == ".urdf") out.push_back(f.path().string());
      }
    }
  }
  std::sort(out.begin() + 1, out.end());
  return out;
}

/// Parameter name of a URDF-parameterised test: the file's stem.
inline std::string UrdfTestName(const ::testing::TestParamInfo<std::string>& info) {
  return std::filesystem::path(info.param).stem().string();
}

/// |a - b| / max(1, |b|): relative for large quantities, absolute near zero.
inline double Rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

/// Worst error per "robot check", printed by the gtest environment that
/// RegisterWorstErrorReport installs.
inline std::map<std::string, double>& WorstErrors() {
  static std::map<std::string, double> worst;
  return worst;
}
inline void Record(const std::string& robot, const std::string& check, double error) {
  double& w = WorstErrors()[robot + " " + check];
  w = std::max(w, error);
}
inline const ::testing::Environment* RegisterWorstErrorReport(const char* title) {
  class Report : public ::testing::Environment {
   public:
    explicit Report(const char* t) : title_(t) {}
    void TearDown() override {
      for (const auto& [k, v] : WorstErrors()) std::printf("%s %-50s %.3e\n", title_, k.c_str(), v);
    }

   private:
    const char* title_;
  };
  return ::testing::AddGlobalTestEnvironment(new Report(title));
}

}  // namespace wbc::codegen::testing
