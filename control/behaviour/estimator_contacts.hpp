#pragma once
// Which feet the state estimator may treat as fixed to the ground (its leg
// odometry) while walking.
//
// The step machine counts a foot as in contact from its heel strike on, but
// a foot in contact can still be unloaded: after a heel strike the QP may put
// ~0 N on the landed foot (the DCM law moving the CoP onto the stance foot),
// and an unloaded sole rebounds and slides (40 mm in 0.2 s measured, THOR's
// gait, docs/balance-walking.md). Counted as fixed, a sliding foot makes the
// estimated base velocity, hence the DCM, jump, and the DCM law unloads the
// foot further. So a foot counts only while its sole measures at least
// min_force_N; when no foot does, the machine's contacts are kept (the
// estimator always has a foot while one is down).
#include <array>
#include <cmath>
#include <cstddef>

namespace wbc::behaviour {

/// in_contact: the step machine's (not swinging); sole_force_z_N: measured
/// (a non-finite sample counts as unloaded). min_force_N <= 0 or non-finite:
/// in_contact unchanged.
inline std::array<bool, 2> LoadedContacts(const std::array<bool, 2>& in_contact,
                                          const std::array<double, 2>& sole_force_z_N, double min_force_N) {
  if (!(std::isfinite(min_force_N) && min_force_N > 0.0)) return in_contact;
  std::array<bool, 2> loaded{};
  for (std::size_t i = 0; i < 2; ++i) {
    const double f = sole_force_z_N[i];
    loaded[i] = in_contact[i] && std::isfinite(f) && f >= min_force_N;
  }
  return loaded[0] || loaded[1] ? loaded : in_contact;
}

}  // namespace wbc::behaviour
