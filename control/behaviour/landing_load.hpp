#pragma once
// The QP's weight split between the feet right after a heel strike, from
// what the soles measure (Feng et al. 2014 III-A.3, the weight-distribution
// term, here used only through the landing).
//
// At a heel strike the landing foot already carries 150-500 N (its sole
// sensor) while the QP's distribution, following the plan whose CoP is still
// on the stance foot and the contact ramp that has only started, puts
// 0-120 N on it: the ID's torques then assume contact forces the robot does
// not have, and the commanded CoP is off by up to 0.15 m for 10-50 ms
// (docs/balance-walking.md, "CoP tracking"). For duration_s after the heel
// strike the weight-distribution task asks for the measured split, with a
// weight that fades linearly from `weight` to 0, so that the QP's own
// distribution (plan, DCM law) takes over smoothly.
#include <algorithm>
#include <array>
#include <cmath>

namespace wbc::behaviour {

struct LandingLoadConfig {
  double duration_s = 0.0;  ///< window after the heel strike; 0: off
  double weight = 0.0;      ///< weight of the split task at the heel strike (fades to 0)
  double min_total_force_N = 100.0;  ///< below this total the measured split means nothing
};

struct LandingLoadTarget {
  bool active = false;
  double share_left = 0.5;  ///< Fz_left / (Fz_left + Fz_right), measured
  double weight = 0.0;
};

/// time_since_heel_strike_s: < 0 or non-finite when no landing is under way.
/// sole_force_z_N: measured normal forces (non-finite: the window is skipped
/// this tick, never a made-up split).
inline LandingLoadTarget LandingLoad(const LandingLoadConfig& config, double time_since_heel_strike_s,
                                     const std::array<double, 2>& sole_force_z_N) {
  LandingLoadTarget out;
  const double T = config.duration_s;
  const double t = time_since_heel_strike_s;
  if (!(std::isfinite(T) && T > 0.0 && std::isfinite(config.weight) && config.weight > 0.0)) return out;
  if (!(std::isfinite(t) && t >= 0.0 && t < T)) return out;
  const double fl = sole_force_z_N[0], fr = sole_force_z_N[1];
  if (!(std::isfinite(fl) && std::isfinite(fr))) return out;
  const double l = std::max(fl, 0.0), r = std::max(fr, 0.0);
  if (!(l + r >= config.min_total_force_N)) return out;
  out.active = true;
  out.share_left = l / (l + r);
  out.weight = config.weight * (1.0 - t / T);
  return out;
}

}  // namespace wbc::behaviour
