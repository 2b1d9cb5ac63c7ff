#pragma once
// QPS reader: MPS (free or fixed, whitespace-separated fields, so names
// without blanks) with a quadratic section, the format of the
// Maros-Meszaros set.
//   ROWS      N (the first is the objective; later N rows are free and dropped), E, L, G
//   COLUMNS   col row value [row value]; integer MARKER lines are rejected
//   RHS       [set] row value [row value]; a value on the objective row is minus the constant
//   RANGES    [set] row value [row value]: E [b, b+R] (R > 0) or [b+R, b], L [b-|R|, b], G [b, b+|R|]
//   BOUNDS    type [set] col [value]: UP, LO, FX, FR, MI, PL (default 0 <= x < inf; UP < 0 with
//             no LO makes the lower bound -inf, as CPLEX and HiGHS do); BV/LI/UI/SC rejected
//   QUADOBJ   col1 col2 value: lower triangle, mirrored
//   QMATRIX / QSECTION   col1 col2 value: every entry of the matrix, both triangles
//   OBJSENSE  MIN or MAX (on the same or the next line); MAX negates the cost
// Values of magnitude >= 1e20 are infinite. Any malformed line throws
// ParseError naming the file and line.
#include <istream>
#include <string>

#include "tools/wbc-qp/qp_file.hpp"

namespace wbc::qp_tool {

QpData ReadQps(std::istream& in, const std::string& file_name);
QpData ReadQpsFile(const std::string& path);

}  // namespace wbc::qp_tool
