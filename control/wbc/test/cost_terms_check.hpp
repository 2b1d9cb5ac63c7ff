#pragma once
// Test helper: walks a controller's cost terms (ForEachCostTerm) at its
// last solution and adds them up, for the checks that the terms are the
// cost the solver minimised.
#include <Eigen/Core>
#include <set>

#include "control/qp/kkt_residuals.hpp"

namespace wbc::whole_body::testing {

struct CostTermsSum {
  double terms_less_constant = 0.0;  ///< Σ w |A x - b|^2 - Σ w |b|^2
  double objective = 0.0;            ///< the solver's 1/2 x'Hx + g'x
  double gradient_gap = 0.0;         ///< |Σ 2 w A'(A x - b) - (H x + g)|_inf
  double gradient_scale = 1.0;       ///< max(1, |H x + g|_inf)
  std::set<int> kinds;               ///< the CostTerm kinds visited
  int columns_wrong = 0;             ///< terms whose A is not NumVariables() wide
};

template <class Controller>
CostTermsSum SumCostTerms(Controller& ctrl) {
  CostTermsSum out;
  const auto& p = ctrl.problem();
  const int n = p.num_vars;
  const Eigen::VectorXd x = ctrl.solution().x.head(n);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);
  double constant = 0.0, cost = 0.0;
  ctrl.ForEachCostTerm([&](const typename Controller::CostTerm& term, const auto& A, const auto& b) {
    if (A.cols() != n) {
      ++out.columns_wrong;
      return;
    }
    const Eigen::VectorXd e = A * x - b;
    cost += term.weight * e.squaredNorm();
    constant += term.weight * b.squaredNorm();
    gradient += 2.0 * term.weight * A.transpose() * e;
    out.kinds.insert(static_cast<int>(term.kind));
  });
  out.terms_less_constant = cost - constant;
  out.objective = ctrl.solution().objective;
  typename Controller::Cap::VectorN Hx = Controller::Cap::VectorN::Zero();
  qp::MultiplyHessian(p, ctrl.solution().x, Hx);
  const Eigen::VectorXd expected = Hx.head(n) + p.g.head(n);
  out.gradient_gap = n > 0 ? (gradient - expected).cwiseAbs().maxCoeff() : 0.0;
  out.gradient_scale = n > 0 ? std::max(1.0, expected.cwiseAbs().maxCoeff()) : 1.0;
  return out;
}

}  // namespace wbc::whole_body::testing
