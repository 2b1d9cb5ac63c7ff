#pragma once
// The simulator's QP report (wbc-sim --qp-report T): one tick's whole-body
// QP laid open. Its cost terms at the solution, the contact wrenches, and
// every active inequality and bound with its multiplier split among the cost
// terms (control/qp/multiplier_attribution.hpp): which task holds a sole's
// CoP in its corner, or a torque at its limit. Host only; allocates.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "control/qp/multiplier_attribution.hpp"
#include "control/wbc/contact_model.hpp"
#include "control/wbc/whole_body_controller.hpp"

namespace wbc::sim {

/// Names of X's variables: q̈ (base, joints), τ (kFull), each contact's ρ.
template <class Wbc>
std::vector<std::string> QpVariableNames(const Wbc& wbc) {
  using Model = typename Wbc::ModelType;
  constexpr int kNv = Model::kNv, kNj = Model::kNumJoints, kB = kNv - kNj;
  const int n = wbc.NumVariables();
  std::vector<std::string> names(static_cast<std::size_t>(n));
  const char* base[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  // The base's q̈ is [v̇_B; ω̇_B] in the base frame (codegen/CONVENTIONS.md).
  for (int k = 0; k < kB && k < n; ++k) names[static_cast<std::size_t>(k)] = std::string("qdd base_B ") + base[k % 6];
  const bool full = wbc.config().formulation == whole_body::Formulation::kFull;
  for (int j = 0; j < kNj; ++j) {
    const std::string joint = Model::kJoints[static_cast<std::size_t>(j)].name;
    if (kB + j < n) names[static_cast<std::size_t>(kB + j)] = "qdd " + joint;
    if (full && kNv + j < n) names[static_cast<std::size_t>(kNv + j)] = "tau " + joint;
  }
  const char* wrench[6] = {"fx", "fy", "fz", "mx", "my", "mz"};
  for (int c = 0; c < wbc.config().num_contacts; ++c) {
    const int col = wbc.ContactFirstColumn(c);
    if (col < 0) continue;
    const whole_body::ContactConfig& k = wbc.config().contacts[static_cast<std::size_t>(c)];
    const int vars = whole_body::ContactNumVars(k);
    for (int v = 0; v < vars && col + v < n; ++v) {
      std::string what;
      if (k.model == whole_body::ContactModel::kSurface) what = wrench[v];
      else if (k.model == whole_body::ContactModel::kPoints) what = "corner " + std::to_string(v / 3) + " " + wrench[v % 3];
      else what = "rho " + std::to_string(v);
      names[static_cast<std::size_t>(col + v)] = std::string(k.name) + " " + what;
    }
  }
  for (int v = 0; v < n; ++v) {
    if (names[static_cast<std::size_t>(v)].empty()) names[static_cast<std::size_t>(v)] = "x" + std::to_string(v);
  }
  return names;
}

/// The name of row `row` of C.
template <class Wbc>
std::string QpInequalityRowName(const Wbc& wbc, int row) {
  using Model = typename Wbc::ModelType;
  for (int c = 0; c < wbc.config().num_contacts; ++c) {
    const whole_body::ContactConfig& k = wbc.config().contacts[static_cast<std::size_t>(c)];
    const int first = wbc.ContactFirstInequalityRow(c);
    if (first < 0 || row < first || row >= first + whole_body::ContactNumRows(k)) continue;
    const int i = row - first;
    if (k.model == whole_body::ContactModel::kSurface) {
      const bool pivoting = wbc.outputs().pivoting[static_cast<std::size_t>(c)];
      return std::string(k.name) + " " +
             (pivoting ? whole_body::kPivotingContactRowNames : whole_body::kSurfaceContactRowNames)[i];
    }
    if (k.model == whole_body::ContactModel::kPoints && i < 4 * k.num_corners) {
      return std::string(k.name) + " corner " + std::to_string(i / 4) + " friction " + std::to_string(i % 4);
    }
    return std::string(k.name) + " total normal force";
  }
  // kReduced: the torque rows come first, one per joint with a limit (qp_assembly.hpp).
  const whole_body::ControllerConfig& config = wbc.config();
  if (config.formulation == whole_body::Formulation::kReduced && config.torque_limits) {
    int r = 0;
    for (const model::JointData& joint : Model::kJoints) {
      if (!(joint.torque_limit * config.torque_limit_scale > 0.0)) continue;
      if (r++ == row) return std::string("tau ") + joint.name + " limit";
    }
  }
  return "inequality " + std::to_string(row);
}

/// The name of one cost term (Wbc::CostTerm).
template <class Wbc>
std::string CostTermName(const Wbc& wbc, const typename Wbc::CostTerm& term) {
  using Model = typename Wbc::ModelType;
  using Term = typename Wbc::CostTerm;
  const auto i = static_cast<std::size_t>(term.index);
  switch (term.kind) {
    case Term::kTask: return wbc.config().tasks[i].name;
    case Term::kMergedTorque: return "torque tasks (merged)";
    case Term::kContactNoAcceleration: return std::string(wbc.config().contacts[i].name) + " no-acceleration";
    case Term::kSoftJointLimit: return std::string("soft limit ") + Model::kJoints[i].name;
  }
  return "term";
}

/// The name of row r of a cost term: a joint for the posture and the torque
/// regularisation, a variable of X for the other regularisations, else the
/// row's index (a frame, CoM or momentum task's selected axes in order, x y z
/// in the world frame when all are).
template <class Wbc>
std::string CostRowName(const Wbc& wbc, const typename Wbc::CostTerm& term, const std::vector<std::string>& vars,
                        int r) {
  using Model = typename Wbc::ModelType;
  constexpr int kNv = Model::kNv, kNj = Model::kNumJoints;
  const std::string index = "[" + std::to_string(r) + "]";
  if (term.kind != Wbc::CostTerm::kTask) return index;
  const whole_body::TaskType type = wbc.config().tasks[static_cast<std::size_t>(term.index)].type;
  const bool full = wbc.config().formulation == whole_body::Formulation::kFull;
  int var = -1;
  if ((type == whole_body::TaskType::kPosture || type == whole_body::TaskType::kRegularizeTorque) && r < kNj) {
    return std::string("[") + Model::kJoints[static_cast<std::size_t>(r)].name + "]";
  }
  if (type == whole_body::TaskType::kRegularizeAcceleration) var = r;
  if (type == whole_body::TaskType::kRegularizeForce) var = (full ? kNv + kNj : kNv) + r;
  if (var >= 0 && var < static_cast<int>(vars.size())) return "[" + vars[static_cast<std::size_t>(var)] + "]";
  return index;
}

/// Writes the report of the controller's last tick to `out`. `min_share`: a
/// term's share of a multiplier is listed when at least this fraction of the
/// largest share of that constraint.
template <class Wbc>
void WriteQpReport(Wbc& wbc, double t_s, std::FILE* out, double min_share = 0.01) {
  std::fprintf(out, "# QP report at t = %.4f s (wbc-sim --qp-report): the last tick's whole-body QP\n", t_s);
  if (!wbc.CostBuilt()) {
    std::fprintf(out, "no QP built yet (the controller has not run a tick with its state)\n");
    return;
  }
  const auto& p = wbc.problem();
  const auto& s = wbc.solution();
  const int n = p.num_vars;
  const Eigen::VectorXd x = s.x.head(n);

  const std::vector<std::string> vars = QpVariableNames(wbc);
  // The cost, term by term, as the tick folded it.
  struct Row {
    std::string name;
    double weight;
    int rows;
    double cost, residual;
  };
  std::vector<Row> terms;
  // The multipliers are split by row, and a term's share is the sum of its
  // rows' (the split is linear in the gradient): a row says which axis of a
  // task leans on a bound.
  std::vector<std::string> row_names;
  std::vector<std::size_t> row_term;  // the term each row belongs to
  std::vector<Eigen::VectorXd> row_gradients;
  double constant = 0.0;
  wbc.ForEachCostTerm([&](const typename Wbc::CostTerm& term, const auto& A, const auto& b) {
    const Eigen::MatrixXd Ad = A;
    const Eigen::VectorXd bd = b;
    const Eigen::VectorXd e = Ad * x - bd;  // the term's residual, for its cost
    const std::string name = CostTermName(wbc, term);
    for (Eigen::Index r = 0; r < Ad.rows(); ++r) {
      row_names.push_back(name + CostRowName(wbc, term, vars, static_cast<int>(r)));
      row_term.push_back(terms.size());
      row_gradients.push_back(qp::LeastSquaresGradient(term.weight, Ad.row(r), bd.segment(r, 1), x));
    }
    terms.push_back({name, term.weight, static_cast<int>(Ad.rows()), term.weight * e.squaredNorm(), e.norm()});
    constant += term.weight * bd.squaredNorm();
  });
  Eigen::MatrixXd G(n, static_cast<Eigen::Index>(row_gradients.size()));
  for (std::size_t i = 0; i < row_gradients.size(); ++i) G.col(static_cast<Eigen::Index>(i)) = row_gradients[i];
  const std::vector<qp::ActiveConstraint> active = qp::ActiveConstraintsOf(p, s);
  const qp::MultiplierAttribution by_row = qp::AttributeMultipliers(qp::ActiveNormals(p, active), G);
  Eigen::MatrixXd term_share = Eigen::MatrixXd::Zero(by_row.share.rows(), static_cast<Eigen::Index>(terms.size()));
  for (std::size_t i = 0; i < row_term.size(); ++i) {
    term_share.col(static_cast<Eigen::Index>(row_term[i])) += by_row.share.col(static_cast<Eigen::Index>(i));
  }
  double total_cost = 0.0;
  for (const Row& r : terms) total_cost += r.cost;

  const auto& o = wbc.outputs();
  std::fprintf(out, "tick %s, solver %s, iterations %d, variables %d, equalities %d, rows of C %d%s\n",
               whole_body::ToString(o.status), qp::ToString(s.status), s.iterations, n, p.num_eq, p.num_ineq,
               o.joint_limits_relaxed ? ", joint limits relaxed" : "");
  std::fprintf(out, "objective %.9g; the terms' sum less their constant %.9g (equal when the terms are the cost)\n",
               s.objective, total_cost - constant);
  std::fprintf(out, "gradient left unheld by the active set (stationarity of the split) %.3g\n", by_row.stationarity);

  std::fprintf(out, "\n## cost terms at the solution: w |A x - b|^2\n");
  std::fprintf(out, "%-28s %10s %5s %14s %7s %14s\n", "term", "weight", "rows", "cost", "share", "|A x - b|");
  for (const Row& r : terms) {
    std::fprintf(out, "%-28s %10.3g %5d %14.6g %6.1f%% %14.6g\n", r.name.c_str(), r.weight, r.rows, r.cost,
                 total_cost > 0.0 ? 100.0 * r.cost / total_cost : 0.0, r.residual);
  }

  std::fprintf(out, "\n## contacts: the tick's wrench in the contact's axes [fx fy fz mx my mz], its CoP, its normal-force bounds\n");
  for (int c = 0; c < wbc.config().num_contacts; ++c) {
    const int col = wbc.ContactFirstColumn(c);
    if (col < 0) continue;
    const auto cu = static_cast<std::size_t>(c);
    const whole_body::ContactConfig& k = wbc.config().contacts[cu];
    const auto& w = o.wrench_local[cu];
    std::fprintf(out, "%s: fx %.4g fy %.4g fz %.4g mx %.4g my %.4g mz %.4g", k.name, w(0), w(1), w(2), w(3), w(4), w(5));
    if (w(2) > 1e-6) std::fprintf(out, "; cop (%.1f, %.1f) mm", 1e3 * o.cop[cu].x(), 1e3 * o.cop[cu].y());
    // A surface contact's fz is its own variable, bounded; the other models
    // bound their total normal force on their last row of C.
    const int last_row = wbc.ContactFirstInequalityRow(c) + whole_body::ContactNumRows(k) - 1;
    const bool surface = k.model == whole_body::ContactModel::kSurface;
    std::fprintf(out, "; fz in [%.4g, %.4g]%s\n", surface ? p.x_lower(col + 2) : p.c_lower(last_row),
                 surface ? p.x_upper(col + 2) : p.c_upper(last_row), o.pivoting[cu] ? "; pivoting about its line" : "");
  }

  std::fprintf(out, "\n## active inequalities and bounds: the multiplier (> 0 at a lower side) split by term\n");
  std::fprintf(out, "# a share of the multiplier's sign pushes x onto the constraint, the opposite sign pulls it off;\n");
  std::fprintf(out, "# the shares depend on the variables' units (multiplier_attribution.hpp), their sum does not\n");
  for (std::size_t k = 0; k < active.size(); ++k) {
    const qp::ActiveConstraint& c = active[k];
    if (c.kind == qp::ActiveConstraint::kEquality) continue;
    // A one-sided row's name says its sense; a two-sided one's needs the side.
    const bool two_sided = c.kind == qp::ActiveConstraint::kInequality && std::isfinite(p.c_lower(c.index)) &&
                           std::isfinite(p.c_upper(c.index)) && p.c_lower(c.index) != p.c_upper(c.index);
    const char* side = !two_sided ? "" : c.side > 0 ? " (at its lower side)" : " (at its upper side)";
    const std::string name = c.kind == qp::ActiveConstraint::kBound
                                 ? vars[static_cast<std::size_t>(c.index)] + (c.side > 0 ? " >= lower" : " <= upper")
                                 : QpInequalityRowName(wbc, c.index) + side;
    const auto row = static_cast<Eigen::Index>(k);
    std::fprintf(out, "%-34s value %11.5g  multiplier %11.4g (split's sum %11.4g):", name.c_str(), c.value,
                 c.multiplier, by_row.multiplier(row));
    // The largest shares first, down to min_share of the largest, at most `limit`.
    const auto print_shares = [&](const Eigen::MatrixXd& share, const auto& name_of, std::size_t limit) {
      std::vector<std::pair<double, Eigen::Index>> order;
      double largest = 0.0;
      for (Eigen::Index i = 0; i < share.cols(); ++i) {
        order.push_back({share(row, i), i});
        largest = std::max(largest, std::abs(share(row, i)));
      }
      std::sort(order.begin(), order.end(), [](const auto& l, const auto& r) { return std::abs(l.first) > std::abs(r.first); });
      for (std::size_t rank = 0; rank < order.size() && rank < limit; ++rank) {
        const auto& [v, i] = order[rank];
        if (std::abs(v) < min_share * largest || v == 0.0) break;
        std::fprintf(out, " %s %+.4g", name_of(i).c_str(), v);
      }
      std::fprintf(out, "\n");
    };
    print_shares(term_share, [&](Eigen::Index i) { return terms[static_cast<std::size_t>(i)].name; }, terms.size());
    std::fprintf(out, "%-34s by row:", "");
    print_shares(by_row.share, [&](Eigen::Index i) { return row_names[static_cast<std::size_t>(i)]; }, 8);
  }
}

}  // namespace wbc::sim
