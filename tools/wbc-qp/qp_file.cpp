#include "tools/wbc-qp/qp_file.hpp"

#include <fstream>
#include <sstream>

#include "tools/wbc-qp/dense_text_reader.hpp"
#include "tools/wbc-qp/qps_reader.hpp"

namespace wbc::qp_tool {

DynamicProblem ToProblem(const QpData& data) {
  const int n = data.num_vars(), me = data.num_eq(), mi = data.num_ineq();
  DynamicProblem problem(n, me, mi);
  problem.Reset(n, me, mi);
  problem.H = data.H;
  problem.g = data.g;
  if (data.R.size() > 0) {
    problem.cost_form = qp::CostForm::kFactor;
    problem.R = data.R;
    problem.factor_rhs = data.factor_rhs;
  }
  problem.A_eq = data.A_eq;
  problem.b_eq = data.b_eq;
  problem.C = data.C;
  problem.c_lower = data.c_lower;
  problem.c_upper = data.c_upper;
  problem.x_lower = data.x_lower;
  problem.x_upper = data.x_upper;
  return problem;
}

QpData ReadQpFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open file");
  // The first line that is neither blank nor a comment decides the format.
  std::string line;
  bool dense = false;
  while (std::getline(in, line)) {
    std::istringstream stream(line);
    std::string token;
    if (!(stream >> token) || token[0] == '#' || token[0] == '*') continue;
    dense = token == "wbc-qp-dense";
    break;
  }
  in.clear();
  in.seekg(0);
  return dense ? ReadDenseText(in, path) : ReadQps(in, path);
}

}  // namespace wbc::qp_tool
