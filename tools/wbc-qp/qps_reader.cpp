#include "tools/wbc-qp/qps_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace wbc::qp_tool {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kMpsInfinity = 1e20;

enum class Section { kNone, kName, kRows, kColumns, kRhs, kRanges, kBounds, kQuadLower, kQuadFull, kObjSense, kEnd };

struct Row {
  char type;  // 'N', 'E', 'L', 'G'
  double rhs = 0.0;
  double range = 0.0;
  bool has_range = false;
};

class QpsParser {
 public:
  QpsParser(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {}

  QpData Parse() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_number_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '*') continue;
      std::vector<std::string> tokens = Split(line);
      if (tokens.empty()) continue;
      if (line[0] != ' ' && line[0] != '\t') {
        StartSection(tokens, line);
        if (section_ == Section::kEnd) break;
        continue;
      }
      ParseDataLine(tokens);
    }
    if (section_ != Section::kEnd) Fail("missing ENDATA");
    if (!have_objective_) Fail("no objective (N) row in ROWS");
    return Build();
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const { throw ParseError(file_, line_number_, message); }

  static std::vector<std::string> Split(const std::string& line) {
    std::vector<std::string> tokens;
    std::istringstream stream(line);
    std::string token;
    while (stream >> token) tokens.push_back(token);
    return tokens;
  }

  double Number(const std::string& text) const {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE || std::isnan(value)) {
      Fail("not a number: '" + text + "'");
    }
    if (value >= kMpsInfinity) return kInfinity;
    if (value <= -kMpsInfinity) return -kInfinity;
    return value;
  }

  void StartSection(const std::vector<std::string>& tokens, const std::string& line) {
    const std::string& key = tokens[0];
    if (key == "NAME") {
      // The name may contain blanks (QPTEST: "QP example"): take the rest of the line.
      const std::size_t start = line.find_first_not_of(" \t", 4);
      name_ = start == std::string::npos ? "" : line.substr(start);
      while (!name_.empty() && (name_.back() == ' ' || name_.back() == '\t')) name_.pop_back();
      section_ = Section::kName;
    } else if (key == "ROWS") {
      section_ = Section::kRows;
    } else if (key == "COLUMNS") {
      section_ = Section::kColumns;
    } else if (key == "RHS") {
      section_ = Section::kRhs;
    } else if (key == "RANGES") {
      section_ = Section::kRanges;
    } else if (key == "BOUNDS") {
      section_ = Section::kBounds;
    } else if (key == "QUADOBJ") {
      section_ = Section::kQuadLower;
    } else if (key == "QMATRIX" || key == "QSECTION") {
      section_ = Section::kQuadFull;
    } else if (key == "OBJSENSE") {
      section_ = Section::kObjSense;
      if (tokens.size() > 1) SetSense(tokens[1]);
    } else if (key == "ENDATA") {
      section_ = Section::kEnd;
    } else {
      Fail("unknown section '" + key + "'");
    }
    if (section_ != Section::kName && section_ != Section::kObjSense && tokens.size() > 1) {
      Fail("unexpected text after section name '" + key + "'");
    }
  }

  void SetSense(const std::string& sense) {
    if (sense == "MIN" || sense == "MINIMIZE") {
      maximise_ = false;
    } else if (sense == "MAX" || sense == "MAXIMIZE") {
      maximise_ = true;
    } else {
      Fail("OBJSENSE must be MIN or MAX, not '" + sense + "'");
    }
  }

  int RowIndex(const std::string& name) const {
    const auto it = row_index_.find(name);
    if (it == row_index_.end()) Fail("unknown row '" + name + "'");
    return it->second;
  }
  int ColumnIndex(const std::string& name) const {
    const auto it = column_index_.find(name);
    if (it == column_index_.end()) Fail("unknown column '" + name + "'");
    return it->second;
  }

  void ParseDataLine(const std::vector<std::string>& t) {
    switch (section_) {
      case Section::kRows: ParseRow(t); break;
      case Section::kColumns: ParseColumn(t); break;
      case Section::kRhs: ParsePairs(t, /*ranges=*/false); break;
      case Section::kRanges: ParsePairs(t, /*ranges=*/true); break;
      case Section::kBounds: ParseBound(t); break;
      case Section::kQuadLower:
      case Section::kQuadFull: ParseQuad(t); break;
      case Section::kObjSense:
        if (t.size() != 1) Fail("OBJSENSE takes one word");
        SetSense(t[0]);
        break;
      default: Fail("data line outside a section");
    }
  }

  void ParseRow(const std::vector<std::string>& t) {
    if (t.size() != 2) Fail("ROWS line needs a type and a name");
    const std::string& type = t[0];
    if (type.size() != 1 || std::string("NELG").find(type[0]) == std::string::npos) {
      Fail("row type must be N, E, L or G, not '" + type + "'");
    }
    if (row_index_.count(t[1]) != 0 || t[1] == objective_name_) Fail("duplicate row '" + t[1] + "'");
    if (type[0] == 'N') {
      if (!have_objective_) {
        have_objective_ = true;
        objective_name_ = t[1];
      } else {
        free_rows_.insert({t[1], 0});  // a later N row is a free row: read and dropped
      }
      return;
    }
    row_index_[t[1]] = static_cast<int>(rows_.size());
    rows_.push_back(Row{type[0]});
  }

  /// Returns -1 for the objective row, -2 for a dropped free row.
  int RowOrObjective(const std::string& name) const {
    if (have_objective_ && name == objective_name_) return -1;
    if (free_rows_.count(name) != 0) return -2;
    return RowIndex(name);
  }

  void ParseColumn(const std::vector<std::string>& t) {
    if (t.size() >= 2 && t[1] == "'MARKER'") Fail("integer MARKER lines are not supported (continuous QPs only)");
    if (t.size() != 3 && t.size() != 5) Fail("COLUMNS line needs: column row value [row value]");
    auto it = column_index_.find(t[0]);
    int column;
    if (it == column_index_.end()) {
      column = static_cast<int>(column_names_.size());
      column_index_[t[0]] = column;
      column_names_.push_back(t[0]);
      linear_.push_back(0.0);
    } else {
      column = it->second;
    }
    for (std::size_t k = 1; k + 1 < t.size(); k += 2) {
      const int row = RowOrObjective(t[k]);
      const double value = Number(t[k + 1]);
      if (!std::isfinite(value)) Fail("infinite coefficient");
      if (row == -1) {
        linear_[static_cast<std::size_t>(column)] = value;
      } else if (row >= 0) {
        if (!entries_.emplace(std::make_pair(row, column), value).second) {
          Fail("duplicate entry for row '" + t[k] + "' in column '" + t[0] + "'");
        }
      }
    }
  }

  void ParsePairs(const std::vector<std::string>& t, bool ranges) {
    // [set] row value [row value]: an odd count has the set name first.
    std::size_t first = 0;
    if (t.size() == 3 || t.size() == 5) {
      first = 1;
    } else if (t.size() != 2 && t.size() != 4) {
      Fail(std::string(ranges ? "RANGES" : "RHS") + " line needs: [set] row value [row value]");
    }
    for (std::size_t k = first; k + 1 < t.size(); k += 2) {
      const int row = RowOrObjective(t[k]);
      const double value = Number(t[k + 1]);
      if (!std::isfinite(value)) Fail("infinite right-hand side or range");
      if (row == -2) continue;
      if (row == -1) {
        if (ranges) Fail("a range on the objective row");
        objective_constant_ = -value;
        continue;
      }
      Row& r = rows_[static_cast<std::size_t>(row)];
      if (ranges) {
        r.range = value;
        r.has_range = true;
      } else {
        r.rhs = value;
      }
    }
  }

  void ParseBound(const std::vector<std::string>& t) {
    if (t.empty()) Fail("empty BOUNDS line");
    const std::string& type = t[0];
    const bool needs_value = type == "UP" || type == "LO" || type == "FX";
    const bool no_value = type == "FR" || type == "MI" || type == "PL";
    if (type == "BV" || type == "LI" || type == "UI" || type == "SC") {
      Fail("bound type " + type + " is for integer or semicontinuous variables (not supported)");
    }
    if (!needs_value && !no_value) Fail("unknown bound type '" + type + "'");
    const std::size_t expected_with_set = needs_value ? 4 : 3;
    std::size_t column_token;
    if (t.size() == expected_with_set) {
      column_token = 2;
    } else if (t.size() == expected_with_set - 1) {
      column_token = 1;
    } else {
      Fail("BOUNDS line needs: type [set] column" + std::string(needs_value ? " value" : ""));
    }
    const std::size_t column = static_cast<std::size_t>(ColumnIndex(t[column_token]));
    EnsureBounds();
    if (type == "FR") {
      lower_[column] = -kInfinity;
      upper_[column] = kInfinity;
    } else if (type == "MI") {
      lower_[column] = -kInfinity;
    } else if (type == "PL") {
      upper_[column] = kInfinity;
    } else {
      const double value = Number(t[column_token + 1]);
      if (type == "UP") {
        upper_[column] = value;
        if (value < 0 && !lower_set_[column]) lower_[column] = -kInfinity;
      } else if (type == "LO") {
        lower_[column] = value;
        lower_set_[column] = true;
      } else {  // FX
        if (!std::isfinite(value)) Fail("FX bound must be finite");
        lower_[column] = upper_[column] = value;
        lower_set_[column] = true;
      }
    }
  }

  void EnsureBounds() {
    while (lower_.size() < column_names_.size()) {
      lower_.push_back(0.0);
      upper_.push_back(kInfinity);
      lower_set_.push_back(false);
    }
  }

  void ParseQuad(const std::vector<std::string>& t) {
    if (t.size() != 3) Fail("quadratic line needs: column column value");
    const int i = ColumnIndex(t[0]);
    const int j = ColumnIndex(t[1]);
    const double value = Number(t[2]);
    if (!std::isfinite(value)) Fail("infinite quadratic coefficient");
    if (section_ == Section::kQuadLower) {
      // Lower triangle, mirrored; an entry listed twice is an error.
      const auto key = std::make_pair(std::max(i, j), std::min(i, j));
      if (!quad_.emplace(key, value).second) Fail("duplicate QUADOBJ entry");
    } else {
      // Full matrix: both triangles are listed; they must agree.
      const auto key = std::make_pair(std::max(i, j), std::min(i, j));
      const auto [it, inserted] = quad_.emplace(key, value);
      if (!inserted && it->second != value && i != j) Fail("QMATRIX is not symmetric");
    }
  }

  QpData Build() {
    EnsureBounds();
    QpData data;
    data.name = name_;
    const int n = static_cast<int>(column_names_.size());
    if (n == 0) Fail("no columns");
    data.variable_names = column_names_;
    data.g = Eigen::Map<const Eigen::VectorXd>(linear_.data(), n);
    data.H = Eigen::MatrixXd::Zero(n, n);
    for (const auto& [key, value] : quad_) {
      data.H(key.first, key.second) = value;
      data.H(key.second, key.first) = value;
    }
    data.objective_constant = objective_constant_;
    if (maximise_) {
      data.H = -data.H;
      data.g = -data.g;
      data.objective_constant = -data.objective_constant;
    }
    std::vector<int> eq_rows, ineq_rows;
    for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
      const Row& row = rows_[static_cast<std::size_t>(r)];
      (row.type == 'E' && !row.has_range ? eq_rows : ineq_rows).push_back(r);
    }
    std::vector<int> position(rows_.size(), 0);
    data.A_eq = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(eq_rows.size()), n);
    data.b_eq.resize(static_cast<Eigen::Index>(eq_rows.size()));
    data.C = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(ineq_rows.size()), n);
    data.c_lower.resize(static_cast<Eigen::Index>(ineq_rows.size()));
    data.c_upper.resize(static_cast<Eigen::Index>(ineq_rows.size()));
    for (std::size_t k = 0; k < eq_rows.size(); ++k) {
      position[static_cast<std::size_t>(eq_rows[k])] = static_cast<int>(k);
      data.b_eq(static_cast<Eigen::Index>(k)) = rows_[static_cast<std::size_t>(eq_rows[k])].rhs;
    }
    for (std::size_t k = 0; k < ineq_rows.size(); ++k) {
      const Row& row = rows_[static_cast<std::size_t>(ineq_rows[k])];
      position[static_cast<std::size_t>(ineq_rows[k])] = static_cast<int>(k);
      double lo = -kInfinity, hi = kInfinity;
      const double b = row.rhs, range = row.range;
      if (row.type == 'L') {
        hi = b;
        if (row.has_range) lo = b - std::abs(range);
      } else if (row.type == 'G') {
        lo = b;
        if (row.has_range) hi = b + std::abs(range);
      } else {  // E with a range
        lo = range > 0 ? b : b + range;
        hi = range > 0 ? b + range : b;
      }
      data.c_lower(static_cast<Eigen::Index>(k)) = lo;
      data.c_upper(static_cast<Eigen::Index>(k)) = hi;
    }
    for (const auto& [key, value] : entries_) {
      const std::size_t row = static_cast<std::size_t>(key.first);
      const Row& r = rows_[row];
      if (r.type == 'E' && !r.has_range) {
        data.A_eq(position[row], key.second) = value;
      } else {
        data.C(position[row], key.second) = value;
      }
    }
    data.x_lower = Eigen::Map<const Eigen::VectorXd>(lower_.data(), n);
    data.x_upper = Eigen::Map<const Eigen::VectorXd>(upper_.data(), n);
    return data;
  }

  std::istream& in_;
  std::string file_;
  int line_number_ = 0;
  Section section_ = Section::kNone;
  std::string name_;
  bool have_objective_ = false;
  bool maximise_ = false;
  std::string objective_name_;
  std::map<std::string, int> row_index_, column_index_, free_rows_;
  std::vector<Row> rows_;
  std::vector<std::string> column_names_;
  std::vector<double> linear_;
  std::map<std::pair<int, int>, double> entries_;
  std::map<std::pair<int, int>, double> quad_;
  double objective_constant_ = 0.0;
  std::vector<double> lower_, upper_;
  std::vector<bool> lower_set_;
};

}  // namespace

QpData ReadQps(std::istream& in, const std::string& file_name) { return QpsParser(in, file_name).Parse(); }

QpData ReadQpsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open file");
  return ReadQps(in, path);
}

}  // namespace wbc::qp_tool
