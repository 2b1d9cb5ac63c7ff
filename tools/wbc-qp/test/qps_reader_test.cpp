// The QPS reader: the conventions of the Maros-Meszaros files (QUADOBJ
// mirrored, objective constant = -RHS of the objective row, RANGES rules,
// default bounds 0 <= x < inf) and line numbers on malformed input.
#include "tools/wbc-qp/qps_reader.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

namespace wbc::qp_tool {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QpData Parse(const std::string& text) {
  std::istringstream in(text);
  return ReadQps(in, "test.qps");
}

/// The line number a malformed text fails on (-1 when it parses).
int FailingLine(const std::string& text, std::string* message = nullptr) {
  try {
    Parse(text);
  } catch (const ParseError& error) {
    if (message != nullptr) *message = error.what();
    return error.line();
  }
  return -1;
}

const char* const kExample =
    "NAME          QP example\n"
    "ROWS\n"
    " N  obj\n"
    " G  r1\n"
    " L  r2\n"
    " E  r3\n"
    " E  r4\n"
    "COLUMNS\n"
    "    c1        r1                 2.0   r2                -1.0\n"
    "    c1        obj                1.5   r3  1.0\n"
    "    c2        r1                 1.0   r2                 2.0\n"
    "    c2        obj               -2.0   r4  1.0\n"
    "RHS\n"
    "    rhs1      r1                 2.0   r2                 6.0\n"
    "    rhs1      obj                4.0   r3  1.0\n"
    "RANGES\n"
    "    rng       r1  3.0   r2  2.0\n"
    "    rng       r3  -0.5\n"
    "BOUNDS\n"
    " UP bnd1      c1                20.0\n"
    " MI bnd1      c2\n"
    "QUADOBJ\n"
    "    c1        c1                 8.0\n"
    "    c1        c2                 2.0\n"
    "    c2        c2                10.0\n"
    "ENDATA\n";

TEST(QpsReader, ReadsTheMarosMeszarosConventions) {
  const QpData data = Parse(kExample);
  EXPECT_EQ(data.name, "QP example");
  ASSERT_EQ(data.num_vars(), 2);
  EXPECT_EQ(data.H(0, 0), 8.0);
  EXPECT_EQ(data.H(1, 0), 2.0);
  EXPECT_EQ(data.H(0, 1), 2.0);  // mirrored
  EXPECT_EQ(data.H(1, 1), 10.0);
  EXPECT_EQ(data.g(0), 1.5);
  EXPECT_EQ(data.g(1), -2.0);
  EXPECT_EQ(data.objective_constant, -4.0);
  // r4 is the only plain equality; r3 (E with a range) becomes two-sided.
  ASSERT_EQ(data.num_eq(), 1);
  EXPECT_EQ(data.A_eq(0, 1), 1.0);
  EXPECT_EQ(data.b_eq(0), 0.0);
  ASSERT_EQ(data.num_ineq(), 3);
  // G with range 3: [2, 5]; L with range 2: [4, 6]; E with range -0.5: [0.5, 1].
  EXPECT_EQ(data.c_lower(0), 2.0);
  EXPECT_EQ(data.c_upper(0), 5.0);
  EXPECT_EQ(data.c_lower(1), 4.0);
  EXPECT_EQ(data.c_upper(1), 6.0);
  EXPECT_EQ(data.c_lower(2), 0.5);
  EXPECT_EQ(data.c_upper(2), 1.0);
  EXPECT_EQ(data.C(0, 0), 2.0);
  EXPECT_EQ(data.C(1, 0), -1.0);
  EXPECT_EQ(data.x_lower(0), 0.0);  // default lower bound
  EXPECT_EQ(data.x_upper(0), 20.0);
  EXPECT_EQ(data.x_lower(1), -kInf);
  EXPECT_EQ(data.x_upper(1), kInf);
}

TEST(QpsReader, ReadsFreeFormatAndQmatrix) {
  const QpData data = Parse(
      "NAME free\nROWS\n N obj\n L c\nCOLUMNS\n x c 1 obj -1\n y c 1\nRHS\n c 4\n"
      "BOUNDS\n FR B x\n UP B y -1\nQMATRIX\n x x 2\n x y 1\n y x 1\n y y 2\nENDATA\n");
  EXPECT_EQ(data.H(0, 1), 1.0);
  EXPECT_EQ(data.c_upper(0), 4.0);
  EXPECT_EQ(data.x_lower(0), -kInf);
  EXPECT_EQ(data.x_lower(1), -kInf);  // UP < 0 without LO
  EXPECT_EQ(data.x_upper(1), -1.0);
}

TEST(QpsReader, MalformedInputFailsWithItsLineNumber) {
  const std::string head = "NAME t\nROWS\n N obj\n G r1\nCOLUMNS\n";  // lines 1-5
  std::string message;
  EXPECT_EQ(FailingLine(head + " x r1 abc\nENDATA\n", &message), 6);
  EXPECT_NE(message.find("test.qps:6:"), std::string::npos) << message;
  EXPECT_NE(message.find("not a number"), std::string::npos) << message;
  EXPECT_EQ(FailingLine(head + " x r2 1.0\nENDATA\n"), 6);                      // unknown row
  EXPECT_EQ(FailingLine(head + " x r1 1.0 obj\nENDATA\n"), 6);                  // odd field count
  EXPECT_EQ(FailingLine(head + " x r1 1\nRHS\n rhs r1 1 r1\nENDATA\n"), 8);     // dangling name
  EXPECT_EQ(FailingLine(head + " x r1 1\nBOUNDS\n XX B x 1\nENDATA\n"), 8);     // bound type
  EXPECT_EQ(FailingLine(head + " x r1 1\nBOUNDS\n UP B z 1\nENDATA\n"), 8);     // unknown column
  EXPECT_EQ(FailingLine(head + " x r1 1\nQUADOBJ\n x x 1\n x x 2\nENDATA\n"), 9);  // duplicate
  EXPECT_EQ(FailingLine(head + " x r1 1\nFOO\nENDATA\n"), 7);                   // unknown section
  EXPECT_EQ(FailingLine(head + " x r1 1\n"), 6);                                // no ENDATA
  EXPECT_EQ(FailingLine("NAME t\nROWS\n Q obj\nENDATA\n"), 3);                  // row type
  EXPECT_EQ(FailingLine(head + " MARKER 'MARKER' 'INTORG'\nENDATA\n"), 6);      // integers
}

}  // namespace
}  // namespace wbc::qp_tool
