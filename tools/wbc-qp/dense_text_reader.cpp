#include "tools/wbc-qp/dense_text_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "control/qp/least_squares_cost.hpp"

namespace wbc::qp_tool {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

class DenseParser {
 public:
  DenseParser(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {}

  QpData Parse() {
    std::vector<std::string> t = NextLine();
    if (t.size() != 2 || t[0] != "wbc-qp-dense" || t[1] != "1") Fail("first line must be 'wbc-qp-dense 1'");
    bool have_dims = false;
    bool have_cost = false;
    bool have_tasks = false;
    std::set<std::string> seen;
    for (;;) {
      t = NextLine();
      if (t.empty()) Fail("missing 'end'");
      const std::string key = t[0];
      if (key == "end") break;
      if (key == "name") {
        data_.name = rest_of_line_;
        continue;
      }
      if (key == "dims") {
        if (have_dims) Fail("dims given twice");
        if (t.size() != 4) Fail("dims needs: n n_eq n_ineq");
        n_ = Count(t[1], 1);
        me_ = Count(t[2], 0);
        mi_ = Count(t[3], 0);
        Allocate();
        have_dims = true;
        continue;
      }
      if (!have_dims) Fail("'" + key + "' before dims");
      if (key == "task") {
        if (have_cost) Fail("task after H: give the cost either as H and g or as tasks");
        if (t.size() != 3) Fail("task needs: rows weight");
        const int rows = Count(t[1], 1);
        const double weight = Number(t[2]);
        if (!(weight >= 0) || !std::isfinite(weight)) Fail("task weight must be finite and >= 0");
        Eigen::MatrixXd A_task(rows, n_);
        Eigen::VectorXd b_task(rows);
        for (int r = 0; r < rows; ++r) {
          const Eigen::VectorXd row = ReadRow(n_ + 1, false);
          A_task.row(r) = row.head(n_).transpose();
          b_task(r) = row(n_);
        }
        data_.objective_constant += qp::AddLeastSquaresTask(task_problem_, A_task, b_task, weight, scratch_);
        have_tasks = true;
        continue;
      }
      if (t.size() != 1 && key != "constant") Fail("unexpected text after '" + key + "'");
      if (!seen.insert(key).second) Fail("section '" + key + "' given twice");
      if (key == "H") {
        if (have_tasks) Fail("H after task: give the cost either as H and g or as tasks");
        for (int r = 0; r < n_; ++r) data_.H.row(r) = ReadRow(n_, false).transpose();
        const double asymmetry = (data_.H - data_.H.transpose()).cwiseAbs().maxCoeff();
        if (asymmetry > 1e-12 * std::max(1.0, data_.H.cwiseAbs().maxCoeff())) {
          Fail("H is not symmetric (largest difference " + std::to_string(asymmetry) + ")");
        }
        have_cost = true;
      } else if (key == "g") {
        if (have_tasks) Fail("g after task: tasks carry their own linear term");
        data_.g = ReadRow(n_, false);
      } else if (key == "constant") {
        if (t.size() != 2) Fail("constant needs one value");
        data_.objective_constant += Number(t[1]);
      } else if (key == "A_eq") {
        for (int r = 0; r < me_; ++r) data_.A_eq.row(r) = ReadRow(n_, false).transpose();
      } else if (key == "b_eq") {
        data_.b_eq = ReadRow(me_, false);
      } else if (key == "C") {
        for (int r = 0; r < mi_; ++r) data_.C.row(r) = ReadRow(n_, false).transpose();
      } else if (key == "c_lower") {
        data_.c_lower = ReadRow(mi_, true);
      } else if (key == "c_upper") {
        data_.c_upper = ReadRow(mi_, true);
      } else if (key == "x_lower") {
        data_.x_lower = ReadRow(n_, true);
      } else if (key == "x_upper") {
        data_.x_upper = ReadRow(n_, true);
      } else {
        Fail("unknown section '" + key + "'");
      }
    }
    if (!have_dims) Fail("no dims");
    if (have_tasks) {
      data_.R = task_problem_.R.topLeftCorner(n_, n_);
      data_.factor_rhs = task_problem_.factor_rhs.head(n_);
      data_.g = task_problem_.g.head(n_);
      data_.H = data_.R.transpose() * data_.R;  // for the KKT check and the H-form writer
    }
    for (int i = 0; i < mi_; ++i) {
      if (data_.c_lower(i) > data_.c_upper(i)) Fail("c_lower > c_upper in row " + std::to_string(i));
    }
    return data_;
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const { throw ParseError(file_, line_number_, message); }

  /// The next line's tokens, skipping blank and comment lines; empty at EOF.
  std::vector<std::string> NextLine() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_number_;
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      std::istringstream stream(line);
      std::vector<std::string> tokens;
      std::string token;
      while (stream >> token) tokens.push_back(token);
      if (tokens.empty()) continue;
      const std::size_t start = line.find(tokens[0]) + tokens[0].size();
      const std::size_t text = line.find_first_not_of(" \t", start);
      rest_of_line_ = text == std::string::npos ? "" : line.substr(text);
      while (!rest_of_line_.empty() && (rest_of_line_.back() == ' ' || rest_of_line_.back() == '\r')) rest_of_line_.pop_back();
      return tokens;
    }
    return {};
  }

  double Number(const std::string& text, bool allow_infinite = false) const {
    if (text == "inf" || text == "+inf") {
      if (!allow_infinite) Fail("infinite value where a finite one is needed");
      return kInfinity;
    }
    if (text == "-inf") {
      if (!allow_infinite) Fail("infinite value where a finite one is needed");
      return -kInfinity;
    }
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
      Fail("not a number: '" + text + "'");
    }
    return value;
  }

  int Count(const std::string& text, int minimum) const {
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || value < minimum || value > 100000) {
      Fail("not a valid count: '" + text + "'");
    }
    return static_cast<int>(value);
  }

  Eigen::VectorXd ReadRow(int count, bool allow_infinite) {
    Eigen::VectorXd row(count);
    if (count == 0) return row;
    const std::vector<std::string> t = NextLine();
    if (t.empty()) Fail("unexpected end of file");
    if (static_cast<int>(t.size()) != count) {
      Fail("expected " + std::to_string(count) + " numbers, found " + std::to_string(t.size()));
    }
    for (int k = 0; k < count; ++k) row(k) = Number(t[static_cast<std::size_t>(k)], allow_infinite);
    return row;
  }

  void Allocate() {
    data_.H = Eigen::MatrixXd::Zero(n_, n_);
    data_.g = Eigen::VectorXd::Zero(n_);
    data_.A_eq = Eigen::MatrixXd::Zero(me_, n_);
    data_.b_eq = Eigen::VectorXd::Zero(me_);
    data_.C = Eigen::MatrixXd::Zero(mi_, n_);
    data_.c_lower = Eigen::VectorXd::Constant(mi_, -kInfinity);
    data_.c_upper = Eigen::VectorXd::Constant(mi_, kInfinity);
    data_.x_lower = Eigen::VectorXd::Constant(n_, -kInfinity);
    data_.x_upper = Eigen::VectorXd::Constant(n_, kInfinity);
    task_problem_ = DynamicProblem(n_, 0, 0);
    task_problem_.Reset(n_, 0, 0);
    qp::BeginLeastSquaresCost(task_problem_);
    scratch_ = Eigen::VectorXd::Zero(n_);
  }

  std::istream& in_;
  std::string file_;
  int line_number_ = 0;
  std::string rest_of_line_;
  int n_ = 0, me_ = 0, mi_ = 0;
  QpData data_;
  DynamicProblem task_problem_{1, 0, 0};
  Eigen::VectorXd scratch_;
};

void WriteRow(std::ostream& out, const Eigen::VectorXd& row) {
  for (Eigen::Index k = 0; k < row.size(); ++k) {
    if (k > 0) out << ' ';
    if (std::isinf(row(k))) {
      out << (row(k) > 0 ? "inf" : "-inf");
    } else {
      out << row(k);
    }
  }
  out << '\n';
}

}  // namespace

QpData ReadDenseText(std::istream& in, const std::string& file_name) { return DenseParser(in, file_name).Parse(); }

QpData ReadDenseTextFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open file");
  return ReadDenseText(in, path);
}

void WriteDenseText(const QpData& data, std::ostream& out) {
  out << std::setprecision(17);
  out << "wbc-qp-dense 1\n";
  if (!data.name.empty()) out << "name " << data.name << '\n';
  out << "dims " << data.num_vars() << ' ' << data.num_eq() << ' ' << data.num_ineq() << '\n';
  out << "H\n";
  for (Eigen::Index r = 0; r < data.H.rows(); ++r) WriteRow(out, data.H.row(r).transpose());
  out << "g\n";
  WriteRow(out, data.g);
  if (data.objective_constant != 0.0) out << "constant " << data.objective_constant << '\n';
  if (data.num_eq() > 0) {
    out << "A_eq\n";
    for (Eigen::Index r = 0; r < data.A_eq.rows(); ++r) WriteRow(out, data.A_eq.row(r).transpose());
    out << "b_eq\n";
    WriteRow(out, data.b_eq);
  }
  if (data.num_ineq() > 0) {
    out << "C\n";
    for (Eigen::Index r = 0; r < data.C.rows(); ++r) WriteRow(out, data.C.row(r).transpose());
    out << "c_lower\n";
    WriteRow(out, data.c_lower);
    out << "c_upper\n";
    WriteRow(out, data.c_upper);
  }
  out << "x_lower\n";
  WriteRow(out, data.x_lower);
  out << "x_upper\n";
  WriteRow(out, data.x_upper);
  out << "end\n";
}

}  // namespace wbc::qp_tool
