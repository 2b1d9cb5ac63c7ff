#pragma once
// The net centre of pressure the soles' force/torque sensors measure, in the
// world frame: what Feng's desired-CoM offset integrator (V-A.3) compares
// with the nominal CoM, and what the walk's per-sole edge rule reads sole by
// sole.
//
// Each sensor reports the wrench at its sole frame's origin in sole axes
// (z: the sole's normal), so its CoP in the sole plane is
// (-τ_y / f_z, τ_x / f_z); the net CoP is the soles' CoPs weighted by their
// normal forces. A sole that is not loaded (f_z below min_force_N), or whose
// sample is invalid or not finite, is left out; with no sole loaded there is
// no CoP (NaN), which the integrator counts and ignores.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>

#include "control/behaviour/footstep_plan.hpp"

namespace wbc::behaviour {

/// One sole sensor's sample: force and torque at the sole origin, sole axes.
struct SoleWrenchSample {
  bool valid = false;
  Eigen::Vector3d f_S_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_S_Nm = Eigen::Vector3d::Zero();
};

/// The CoP of one sole in its own frame (z = 0); NaN unless loaded.
inline Eigen::Vector2d SoleCop_S(const SoleWrenchSample& w, double min_force_N) {
  const double fz = w.f_S_N.z();
  if (!w.valid || !w.f_S_N.allFinite() || !w.tau_S_Nm.allFinite() || !(fz > min_force_N)) {
    return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return {-w.tau_S_Nm.y() / fz, w.tau_S_Nm.x() / fz};
}

/// The net CoP in world coordinates of the soles that carry more than
/// min_force_N; NaN when none does.
inline Eigen::Vector3d NetMeasuredCop_W(const std::array<SolePose, 2>& sole,
                                       const std::array<SoleWrenchSample, 2>& wrench, double min_force_N) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double fz_sum = 0.0;
  for (std::size_t s = 0; s < 2; ++s) {
    const Eigen::Vector2d c_S = SoleCop_S(wrench[s], min_force_N);
    if (!c_S.allFinite()) continue;
    const double fz = wrench[s].f_S_N.z();
    sum += fz * (sole[s].p_W + sole[s].q_W * Eigen::Vector3d(c_S.x(), c_S.y(), 0.0));
    fz_sum += fz;
  }
  if (!(fz_sum > 0.0)) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  return sum / fz_sum;
}

}  // namespace wbc::behaviour
