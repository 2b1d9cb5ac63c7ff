#pragma once
// A QP read from a file, in the solver's problem form (qp_problem.hpp) plus
// what files carry beyond it: a name, an objective constant, variable names.
// Readers: qps_reader.hpp (QPS / MPS with QUADOBJ or QMATRIX) and
// dense_text_reader.hpp (the project's own text format for captured QPs).
// Host only: these throw ParseError with "file:line: message".
#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/qp/qp_problem.hpp"

namespace wbc::qp_tool {

class ParseError : public std::runtime_error {
 public:
  ParseError(const std::string& file, int line, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + message), line_(line) {}
  int line() const { return line_; }

 private:
  int line_;
};

struct QpData {
  std::string name;
  /// Cost 1/2 x'Hx + g'x + objective_constant; H symmetric (full).
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  double objective_constant = 0.0;
  /// When the cost came as least-squares tasks, their factor form (R upper
  /// triangular, H = R'R, g = -R' factor_rhs); empty otherwise.
  Eigen::MatrixXd R;
  Eigen::VectorXd factor_rhs;
  Eigen::MatrixXd A_eq;
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd C;
  Eigen::VectorXd c_lower, c_upper;
  Eigen::VectorXd x_lower, x_upper;
  std::vector<std::string> variable_names;

  int num_vars() const { return static_cast<int>(g.size()); }
  int num_eq() const { return static_cast<int>(b_eq.size()); }
  int num_ineq() const { return static_cast<int>(c_lower.size()); }
};

using DynamicProblem = qp::Problem<qp::DynamicCapacity<double>>;

/// Copies the data into a runtime-capacity problem of exactly its size.
DynamicProblem ToProblem(const QpData& data);

/// Reads a file, choosing the reader by content: a first meaningful line of
/// "wbc-qp-dense" means the dense text format, anything else is read as QPS.
QpData ReadQpFile(const std::string& path);

}  // namespace wbc::qp_tool
