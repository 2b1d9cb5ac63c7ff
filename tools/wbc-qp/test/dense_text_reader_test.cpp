// The dense text format: what the writer writes the reader reads back
// exactly, least-squares tasks become the factor form, and malformed input
// fails with its line number.
#include "tools/wbc-qp/dense_text_reader.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

#include "control/qp/solver_instances.hpp"

namespace wbc::qp_tool {
namespace {

int FailingLine(const std::string& text) {
  std::istringstream in(text);
  try {
    ReadDenseText(in, "t.txt");
  } catch (const ParseError& error) {
    return error.line();
  }
  return -1;
}

TEST(DenseTextReader, RoundTripIsExact) {
  QpData data;
  data.name = "round trip";
  data.H = (Eigen::MatrixXd(2, 2) << 2.0, 0.1, 0.1, 1.0 / 3.0).finished();
  data.g = Eigen::Vector2d(-1.0, 1e-13);
  data.objective_constant = 0.25;
  data.A_eq = Eigen::MatrixXd(1, 2);
  data.A_eq << 1.0, 1.0;
  data.b_eq = Eigen::VectorXd::Constant(1, 0.7);
  data.C = Eigen::MatrixXd(1, 2);
  data.C << 1.0, -1.0;
  data.c_lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
  data.c_upper = Eigen::VectorXd::Constant(1, 0.1);
  data.x_lower = Eigen::Vector2d(0.0, -std::numeric_limits<double>::infinity());
  data.x_upper = Eigen::Vector2d(std::numeric_limits<double>::infinity(), 5.0);
  std::stringstream text;
  WriteDenseText(data, text);
  const QpData back = ReadDenseText(text, "memory");
  EXPECT_EQ(back.name, data.name);
  EXPECT_EQ(back.H, data.H);
  EXPECT_EQ(back.g, data.g);
  EXPECT_EQ(back.objective_constant, data.objective_constant);
  EXPECT_EQ(back.A_eq, data.A_eq);
  EXPECT_EQ(back.b_eq, data.b_eq);
  EXPECT_EQ(back.C, data.C);
  EXPECT_EQ(back.c_lower, data.c_lower);
  EXPECT_EQ(back.c_upper, data.c_upper);
  EXPECT_EQ(back.x_lower, data.x_lower);
  EXPECT_EQ(back.x_upper, data.x_upper);
}

TEST(DenseTextReader, TasksBecomeTheFactorFormAndSolve) {
  // min 1 |x0 + x1 - 2|^2 + 1e-6 (|x0|^2 + |x1 - 1|^2) s.t. x0 <= 0.5
  std::istringstream in(
      "wbc-qp-dense 1\n# captured\ndims 2 0 1\n"
      "task 1 1.0\n1 1 2\n"
      "task 2 1e-6\n1 0 0\n0 1 1\n"
      "C\n1 0\nc_upper\n0.5\nend\n");
  const QpData data = ReadDenseText(in, "memory");
  ASSERT_EQ(data.R.rows(), 2);
  const DynamicProblem problem = ToProblem(data);
  qp::Workspace<qp::DynamicCapacity<double>> workspace(2, 0, 1);
  qp::Solution<qp::DynamicCapacity<double>> solution(2, 0, 1);
  ASSERT_EQ(workspace.Solve(problem, qp::Options<double>{}, solution), qp::Status::kOptimal);
  // Unconstrained the split between x0 and x1 is set by the small task (x0 ~ 0.5,
  // x1 ~ 1.5): x0 = 0.5 is then on the bound or just inside it.
  EXPECT_NEAR(solution.x(0) + solution.x(1), 2.0, 1e-5);
  EXPECT_LE(solution.x(0), 0.5 + 1e-9);
  // Objective with the constant equals the task sum at x.
  const double x0 = solution.x(0), x1 = solution.x(1);
  const double direct = (x0 + x1 - 2) * (x0 + x1 - 2) + 1e-6 * (x0 * x0 + (x1 - 1) * (x1 - 1));
  EXPECT_NEAR(solution.objective + data.objective_constant, direct, 1e-12);
}

TEST(DenseTextReader, MalformedInputFailsWithItsLineNumber) {
  EXPECT_EQ(FailingLine("wbc-qp-dense 2\n"), 1);
  EXPECT_EQ(FailingLine("wbc-qp-dense 1\nH\n"), 2);  // before dims
  EXPECT_EQ(FailingLine("wbc-qp-dense 1\ndims 2 0 0\nH\n1 0\n0\nend\n"), 5);  // short row
  EXPECT_EQ(FailingLine("wbc-qp-dense 1\ndims 2 0 0\nH\n1 0\n1 1\nend\n"), 5);  // asymmetric
  EXPECT_EQ(FailingLine("wbc-qp-dense 1\ndims 2 0 0\ng\n1 x\nend\n"), 4);  // not a number
  EXPECT_EQ(FailingLine("wbc-qp-dense 1\n# c\n\ndims 2 0 0\ng\n1 inf\nend\n"), 6);  // inf in g
  EXPECT_EQ(FailingLine("wbc-qp-dense 1\ndims 2 0 0\nfoo\nend\n"), 3);  // unknown section
  EXPECT_EQ(FailingLine("wbc-qp-dense 1\ndims 2 0 0\ng\n1 2\n"), 4);  // no end
  EXPECT_EQ(FailingLine("wbc-qp-dense 1\ndims 0 0 0\nend\n"), 2);  // zero variables
  EXPECT_EQ(FailingLine("wbc-qp-dense 1\ndims 1 0 0\ntask 1 -1\n1 1\nend\n"), 3);  // weight
}

}  // namespace
}  // namespace wbc::qp_tool
