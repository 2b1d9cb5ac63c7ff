#pragma once
// Time-varying DCM tracking (Hopkins, Hong, Leonessa 2015, II-B) and the
// momentum rate objectives of the stand behaviour (IV-A.1, eq. (19)).
//
//   r_vrp = xi - 1/(omega - omega'/omega) [ xi_r' + k_xi (xi_r - xi) + k_Xi integral(xi_r - xi) dt ]   (II-B)
//   l'_d  = m (omega^2 - omega') (x - r_vrp)                                                       (19)
//   k'_d  = -b_k k                                                                                 (19)
//
// The first term cancels the DCM drift, the bracket is a PI law with unity
// feed-forward: under it the DCM error e = xi - xi_r obeys
// e' = -k_xi e - k_Xi integral(e), whatever omega(t) does (as long as
// omega - omega'/omega > 0, checked). The measured DCM uses the reference
// omega: xi = x + x'/omega (Hopkins (1)).
//
// Bad input (NaN/Inf, omega - omega'/omega <= 0, m <= 0) is counted and never
// applied: the output falls back to the planned VRP (the feed-forward alone,
// no feedback) and valid = false; if even the reference is bad, the last
// valid output is held.
#include <Eigen/Core>
#include <cstdint>

#include "control/dcm/time_varying_dcm_planner.hpp"

namespace wbc::dcm {

struct DcmTrackerGains {
  // THOR's values (Hopkins V): k_xi = 2.5 horizontal, 7.5 vertical, k_Xi = 0.75.
  Eigen::Vector3d k_xi = Eigen::Vector3d(2.5, 2.5, 7.5);
  Eigen::Vector3d k_integral = Eigen::Vector3d(0.75, 0.75, 0.75);
  // Anti-windup: |integral(xi_r - xi)| per axis, m s.
  Eigen::Vector3d integral_limit_ms = Eigen::Vector3d(0.05, 0.05, 0.05);
  double angular_momentum_damping = 0.0;  // b_k >= 0 in (19)
};

struct DcmTrackerInput {
  DcmReference reference;                                // xi_r, xi_r', omega, omega', planned VRP
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();      // measured CoM
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();      // measured CoM velocity
  Eigen::Vector3d k_WCom = Eigen::Vector3d::Zero();      // measured angular momentum about the CoM
  double mass_kg = 0.0;
  double gravity_mps2 = 9.81;
  bool integrate = true;  // false freezes the integral (e.g. while the reference jumps)
};

struct DcmTrackerOutput {
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();                // measured DCM
  Eigen::Vector3d p_WVrp = Eigen::Vector3d::Zero();            // desired VRP
  Eigen::Vector3d p_WCmp = Eigen::Vector3d::Zero();            // desired eCMP = VRP - e_z g/(omega^2 - omega'), (5)
  Eigen::Vector3d l_dot_W = Eigen::Vector3d::Zero();           // desired linear momentum rate, (19)
  Eigen::Vector3d k_dot_W = Eigen::Vector3d::Zero();           // desired angular momentum rate, (19)
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();               // the net contact force l'_d + m g
  Eigen::Vector3d integral_ms = Eigen::Vector3d::Zero();       // the PI integral state
  bool valid = false;
};

class DcmTracker {
 public:
  explicit DcmTracker(const DcmTrackerGains& gains = {}) : gains_(gains) {}

  void SetGains(const DcmTrackerGains& gains) { gains_ = gains; }
  const DcmTrackerGains& Gains() const { return gains_; }
  void Reset() { integral_.setZero(); }

  /// One control tick of length dt_s; returns output.valid.
  bool Update(const DcmTrackerInput& input, double dt_s, DcmTrackerOutput& output);

  std::uint32_t RejectedInputs() const { return rejected_; }

 private:
  DcmTrackerGains gains_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  DcmTrackerOutput last_valid_{};
  std::uint32_t rejected_ = 0;
};

}  // namespace wbc::dcm
