// wbc-qp FILE: solves a QP from a QPS/MPS file or a dense text file (see
// docs/readme-qp.md) with the project's solver and prints JSON:
//   {"file", "name", "status", "objective", "iterations", "warm_start_additions",
//    "proximal_iterations", "num_active", "solve_time_us", "n", "n_eq", "n_ineq", "x"}
// objective includes the file's constant; it is null unless status is optimal.
// Options: --no-proximal (report singular H as not_strictly_convex),
//          --repeat N (solve N times cold, report the fastest time).
// Exit code: 0 optimal, 1 any other status, 2 unreadable file or bad usage.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "control/qp/solver_instances.hpp"
#include "tools/wbc-qp/qp_file.hpp"

namespace {

int Usage() {
  std::cerr << "usage: wbc-qp [--no-proximal] [--repeat N] FILE\n"
               "  FILE: QPS/MPS (QUADOBJ or QMATRIX) or wbc-qp dense text\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using Cap = wbc::qp::DynamicCapacity<double>;
  std::string path;
  int repeat = 1;
  wbc::qp::Options<double> options;
  options.warm_start = false;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--no-proximal") {
      options.semidefinite = wbc::qp::SemidefiniteHandling::kReport;
    } else if (arg == "--repeat" && k + 1 < argc) {
      repeat = std::atoi(argv[++k]);
      if (repeat < 1) return Usage();
    } else if (!arg.empty() && arg[0] == '-') {
      return Usage();
    } else if (path.empty()) {
      path = arg;
    } else {
      return Usage();
    }
  }
  if (path.empty()) return Usage();

  wbc::qp_tool::QpData data;
  try {
    data = wbc::qp_tool::ReadQpFile(path);
  } catch (const wbc::qp_tool::ParseError& error) {
    std::cerr << "wbc-qp: " << error.what() << '\n';
    return 2;
  }
  const int n = data.num_vars(), me = data.num_eq(), mi = data.num_ineq();
  const wbc::qp_tool::DynamicProblem problem = wbc::qp_tool::ToProblem(data);
  wbc::qp::Workspace<Cap> workspace(n, me, mi);
  wbc::qp::Solution<Cap> solution(n, me, mi);
  double best_us = std::numeric_limits<double>::infinity();
  for (int k = 0; k < repeat; ++k) {
    const auto start = std::chrono::steady_clock::now();
    workspace.Solve(problem, options, solution);
    const auto stop = std::chrono::steady_clock::now();
    best_us = std::min(best_us, std::chrono::duration<double, std::micro>(stop - start).count());
  }

  nlohmann::ordered_json out;
  out["file"] = path;
  out["name"] = data.name;
  out["status"] = wbc::qp::ToString(solution.status);
  if (solution.status == wbc::qp::Status::kOptimal) {
    out["objective"] = solution.objective + data.objective_constant;
  } else {
    out["objective"] = nullptr;
  }
  out["iterations"] = solution.iterations;
  out["warm_start_additions"] = solution.warm_start_additions;
  out["proximal_iterations"] = solution.proximal_iterations;
  out["num_active"] = solution.num_active;
  out["solve_time_us"] = best_us;
  out["n"] = n;
  out["n_eq"] = me;
  out["n_ineq"] = mi;
  nlohmann::ordered_json x = nlohmann::ordered_json::array();
  for (int j = 0; j < n; ++j) x.push_back(solution.x(j));
  out["x"] = x;
  std::cout << out.dump(2) << '\n';
  return solution.status == wbc::qp::Status::kOptimal ? 0 : 1;
}
