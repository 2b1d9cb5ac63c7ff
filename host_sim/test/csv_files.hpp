#pragma once
// Test helpers: a run's output files read whole or as CSV columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace wbc::sim::testing {

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every row of a CSV file (the header first), split into cells.
inline std::vector<std::vector<std::string>> CsvRows(const std::string& path) {
  std::stringstream file(ReadFile(path));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(file, line);) {
    std::stringstream ss(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// One column of a CSV file with a header row, every row; a missing column fails the test.
inline std::vector<double> CsvColumn(const std::string& path, const std::string& name) {
  const std::vector<std::vector<std::string>> rows = CsvRows(path);
  const std::vector<std::string> names = rows.empty() ? std::vector<std::string>{} : rows.front();
  const auto k = static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  if (k == names.size()) {
    ADD_FAILURE() << "no column " << name << " in " << path;
    return {0.0};
  }
  std::vector<double> column;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (k < rows[r].size()) column.push_back(std::stod(rows[r][k]));
  }
  if (column.empty()) column.push_back(0.0);
  return column;
}

}  // namespace wbc::sim::testing
