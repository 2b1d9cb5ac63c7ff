// Every QPS file in ../shared/qp/maros_meszaros (a file added there is
// covered) against reference.csv: strictly convex problems must be solved
// without regularisation to the reference objective within 1e-6 relative
// (scaled by max(1, |ref|), the folder README's rule); semidefinite ones must
// reach it too with proximal regularisation (the default), and be reported
// kNotStrictlyConvex when regularisation is off. Skips with a message when
// the shared data are absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "control/qp/solver_instances.hpp"
#include "control/qp/kkt_residuals.hpp"
#include "tools/wbc-qp/qps_reader.hpp"

#ifndef WBC_SHARED_DIR
#error "WBC_SHARED_DIR must name the shared data folder"
#endif

namespace wbc::qp_tool {
namespace {

namespace fs = std::filesystem;
using Cap = qp::DynamicCapacity<double>;

struct Reference {
  bool strictly_convex = false;
  double objective = 0.0;
};

std::map<std::string, Reference> ReadReferences(const fs::path& csv) {
  std::map<std::string, Reference> out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  EXPECT_EQ(line, "name,n,n_eq,n_ineq_rows,n_bounded_vars,strictly_convex,optimal_objective");
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
    if (fields.size() != 7) {
      ADD_FAILURE() << "bad reference line: " << line;
      continue;
    }
    out[fields[0]] = Reference{fields[5] == "yes", std::stod(fields[6])};
  }
  return out;
}

TEST(MarosMeszaros, EveryProblemReachesItsReferenceOrDocumentedStatus) {
  const fs::path folder = fs::path(WBC_SHARED_DIR) / "qp" / "maros_meszaros";
  if (!fs::exists(folder / "reference.csv")) {
    GTEST_SKIP() << "no Maros-Meszaros data at " << folder;
  }
  const std::map<std::string, Reference> references = ReadReferences(folder / "reference.csv");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".QPS" || ext == ".qps") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  int solved = 0;
  for (const fs::path& file : files) {
    const std::string name = file.stem().string();
    SCOPED_TRACE(name);
    const auto reference = references.find(name);
    ASSERT_NE(reference, references.end()) << "no reference objective for " << file;
    const QpData data = ReadQpsFile(file.string());
    const DynamicProblem problem = ToProblem(data);
    const int n = data.num_vars(), me = data.num_eq(), mi = data.num_ineq();
    qp::Workspace<Cap> workspace(n, me, mi);
    qp::Solution<Cap> solution(n, me, mi);
    qp::Options<double> options;
    options.warm_start = false;

    options.semidefinite = qp::SemidefiniteHandling::kReport;
    const qp::Status strict_status = workspace.Solve(problem, options, solution);
    if (reference->second.strictly_convex) {
      EXPECT_EQ(strict_status, qp::Status::kOptimal) << qp::ToString(strict_status);
    } else {
      EXPECT_EQ(strict_status, qp::Status::kNotStrictlyConvex) << qp::ToString(strict_status);
    }

    options.semidefinite = qp::SemidefiniteHandling::kProximal;
    const qp::Status status = workspace.Solve(problem, options, solution);
    ASSERT_EQ(status, qp::Status::kOptimal) << qp::ToString(status);
    if (reference->second.strictly_convex) {
      EXPECT_EQ(solution.proximal_iterations, 0);
    }
    const double objective = solution.objective + data.objective_constant;
    const double expected = reference->second.objective;
    EXPECT_NEAR(objective, expected, 1e-6 * std::max(1.0, std::abs(expected)))
        << "iterations " << solution.iterations << " proximal " << solution.proximal_iterations;
    Cap::VectorN s1 = Cap::VectorN::Zero(n), s2 = Cap::VectorN::Zero(n);
    const qp::KktResiduals<double> kkt = qp::ComputeKktResiduals(problem, solution, s1, s2, options.infinity);
    EXPECT_LT(kkt.Max(), 1e-6);
    ++solved;
  }
  EXPECT_EQ(solved, static_cast<int>(files.size()));
}

}  // namespace
}  // namespace wbc::qp_tool
