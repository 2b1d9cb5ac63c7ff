#include "control/dcm/dcm_tracker.hpp"

#include <cmath>

namespace wbc::dcm {

namespace {

bool ReferenceUsable(const DcmReference& r) {
  return r.xi.allFinite() && r.xi_dot.allFinite() && r.p_WVrp.allFinite() && std::isfinite(r.omega) &&
         std::isfinite(r.omega_dot) && r.omega > 0.0 && (r.omega - r.omega_dot / r.omega) > 0.0;
}

}  // namespace

bool DcmTracker::Update(const DcmTrackerInput& in, double dt_s, DcmTrackerOutput& out) {
  const DcmReference& r = in.reference;
  const bool reference_ok = ReferenceUsable(r) && std::isfinite(in.mass_kg) && in.mass_kg > 0.0 &&
                            std::isfinite(in.gravity_mps2);
  const bool measured_ok = in.p_WCom.allFinite() && in.v_WCom.allFinite() && in.k_WCom.allFinite() &&
                           std::isfinite(dt_s) && dt_s >= 0.0;
  if (!reference_ok) {
    ++rejected_;
    out = last_valid_;
    out.valid = false;
    return false;
  }
  const double w = r.omega;
  const double a = w - r.omega_dot / w;      // omega - omega'/omega > 0 (checked)
  const double c = w * w - r.omega_dot;      // omega^2 - omega'
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  if (!measured_ok) {
    // Feed-forward only: the planned VRP, no feedback from a broken estimate.
    ++rejected_;
    out.xi = r.xi;
    out.p_WVrp = r.p_WVrp;
    out.p_WCmp = r.p_WVrp - e_z * (in.gravity_mps2 / c);
    out.l_dot_W = in.mass_kg * c * (r.p_WCom - r.p_WVrp);
    out.k_dot_W.setZero();
    out.f_W = out.l_dot_W + in.mass_kg * in.gravity_mps2 * e_z;
    out.integral_ms = integral_;
    out.valid = false;
    return false;
  }
  const Eigen::Vector3d xi = in.p_WCom + in.v_WCom / w;  // Hopkins (1)
  const Eigen::Vector3d error = r.xi - xi;
  if (in.integrate) {
    integral_ += dt_s * error;
    integral_ = integral_.cwiseMax(-gains_.integral_limit_ms).cwiseMin(gains_.integral_limit_ms);
  }
  // Hopkins II-B.
  const Eigen::Vector3d xi_dot_cmd =
      r.xi_dot + gains_.k_xi.cwiseProduct(error) + gains_.k_integral.cwiseProduct(integral_);
  out.xi = xi;
  out.p_WVrp = xi - xi_dot_cmd / a;
  out.p_WCmp = out.p_WVrp - e_z * (in.gravity_mps2 / c);  // Hopkins (5)
  out.l_dot_W = in.mass_kg * c * (in.p_WCom - out.p_WVrp);  // Hopkins (19)
  out.k_dot_W = -gains_.angular_momentum_damping * in.k_WCom;
  out.f_W = out.l_dot_W + in.mass_kg * in.gravity_mps2 * e_z;
  out.integral_ms = integral_;
  out.valid = true;
  last_valid_ = out;
  return true;
}

}  // namespace wbc::dcm
