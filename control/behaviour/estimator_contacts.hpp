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
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>

#include "control/behaviour/partial_foothold.hpp"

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

/// A measured CoP (sole frame) at least edge_margin_m inside the sole's
/// rectangle; a non-finite one is not.
inline bool CopInsideSole(const Eigen::Vector2d& c, const CopBox& b, double edge_margin_m) {
  return c.allFinite() && c.x() >= b.x_min + edge_margin_m && c.x() <= b.x_max - edge_margin_m &&
         c.y() >= b.y_min + edge_margin_m && c.y() <= b.y_max - edge_margin_m;
}

/// The same rule, and a loaded sole must also stand on its area: its
/// measured CoP (sole F/T, sole frame) at least edge_margin_m inside its
/// sole rectangle. A sole whose CoP sits on an edge rotates about that edge
/// (the trailing foot tipping back onto its heel, a foot across a step's
/// edge): its origin moves, and as a fixed point it would drag the base
/// velocity, hence the DCM, with it. One rule for flat and rough ground.
/// A non-finite CoP counts as on the edge; edge_margin_m <= 0 or non-finite:
/// the CoP is not looked at. When no foot qualifies, in_contact is kept.
inline std::array<bool, 2> LoadedContacts(const std::array<bool, 2>& in_contact,
                                          const std::array<double, 2>& sole_force_z_N,
                                          const std::array<Eigen::Vector2d, 2>& cop_measured_S,
                                          const std::array<CopBox, 2>& sole_S, double min_force_N,
                                          double edge_margin_m) {
  const std::array<bool, 2> loaded = LoadedContacts(in_contact, sole_force_z_N, min_force_N);
  if (!(std::isfinite(edge_margin_m) && edge_margin_m > 0.0)) return loaded;
  std::array<bool, 2> standing{};
  for (std::size_t i = 0; i < 2; ++i) {
    standing[i] = loaded[i] && CopInsideSole(cop_measured_S[i], sole_S[i], edge_margin_m);
  }
  return standing[0] || standing[1] ? standing : loaded;
}

}  // namespace wbc::behaviour
