#pragma once
// The project's dense text format for QPs captured from the controller
// (documented in docs/readme-qp.md, "Dense text format"):
//
//   wbc-qp-dense 1
//   name <text>
//   dims <n> <n_eq> <n_ineq>
//   H            then n lines of n numbers (symmetric)       \ either H (+ g)
//   g            then 1 line of n numbers                    /
//   task <rows> <weight>  then <rows> lines of n+1 numbers (a, b)   or least-squares tasks
//   constant <value>
//   A_eq         then n_eq lines of n numbers
//   b_eq         then 1 line of n_eq numbers
//   C            then n_ineq lines of n numbers
//   c_lower      then 1 line of n_ineq numbers     (inf, -inf allowed)
//   c_upper      ...
//   x_lower      then 1 line of n numbers
//   x_upper      ...
//   end
//
// '#' starts a comment. Sections after dims come in any order; missing ones
// are zero (H, g, A_eq, C) or infinite (bounds). Malformed input throws
// ParseError with the line.
#include <istream>
#include <ostream>
#include <string>

#include "tools/wbc-qp/qp_file.hpp"

namespace wbc::qp_tool {

QpData ReadDenseText(std::istream& in, const std::string& file_name);
QpData ReadDenseTextFile(const std::string& path);
/// Writes data in the same format (the H form; tasks are written as H and g).
void WriteDenseText(const QpData& data, std::ostream& out);

}  // namespace wbc::qp_tool
