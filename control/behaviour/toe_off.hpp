#pragma once
// Reactive toe-off (Hopkins et al. 2015, IV-B.2) in the whole-body
// contacts: what the step machine's contact modes (step_state_machine.hpp)
// become for the QP's sole contact, and the toe pitch the machine reads.
//
//   kToeShifted: the CoP box is a strip at the toe, the last toe_strip_m of
//     the QP's box (the heel contacts moved to the toe: the CoP bound moves
//     forward). If a partial foothold had shrunk the box (partial_foothold.hpp)
//     the strip is cut to it: the sole's support is where the foothold says,
//     and the toe strip is the part of it the toe-off may load. Only if the
//     two do not overlap (the foothold's support is all behind the strip)
//     does the strip win, since the machine asked for toe-off.
//   kToePivot: the contact pivots about the toe edge (whole_body
//     SetContactPivotLine): the line x = the sole's front edge (the corners'
//     rectangle: where the real foot turns), across the box's width.
// The toe pitch: the sole's rotation about its own y axis since the toe-off
// began (the heel rising is positive).
//
// Plain arithmetic, no heap.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "control/behaviour/partial_foothold.hpp"

namespace wbc::behaviour {

struct ToeOffConfig {
  double toe_strip_m = 0.04;           // kToeShifted: the CoP box's last this much, towards the toe
  double hold_damping_per_s = 20.0;    // hold_toe_pitch: the pivot's rotation damped to rest at this rate
};

struct ToeOffContact {
  CopBox box{};            // kToeShifted: the toe strip
  Eigen::Vector2d a_S = Eigen::Vector2d::Zero(), b_S = Eigen::Vector2d::Zero();  // kToePivot: the toe line
};

/// sole_S: the corners' rectangle; cop_box_S: the QP's box (sole_S less the
/// contact's cop_margin); foothold_S: a partial foothold's box, or nullptr.
inline ToeOffContact ToeOffContactOf(const CopBox& sole_S, const CopBox& cop_box_S, const CopBox* foothold_S,
                                     const ToeOffConfig& config) {
  const double strip = std::isfinite(config.toe_strip_m) ? std::max(0.0, config.toe_strip_m) : 0.0;
  CopBox b = cop_box_S;
  b.x_min = std::max(cop_box_S.x_min, cop_box_S.x_max - strip);
  if (foothold_S != nullptr) {
    const CopBox f = *foothold_S;
    const CopBox cut{std::max(b.x_min, f.x_min), std::min(b.x_max, f.x_max), std::max(b.y_min, f.y_min),
                     std::min(b.y_max, f.y_max)};
    if (cut.x_min <= cut.x_max && cut.y_min <= cut.y_max) b = cut;
  }
  ToeOffContact c;
  c.box = b;
  c.a_S = Eigen::Vector2d(sole_S.x_max, b.y_min);
  c.b_S = Eigen::Vector2d(sole_S.x_max, b.y_max);
  return c;
}

/// The rotation about the sole's y axis from R_WS_start to R_WS (heel up > 0).
inline double ToePitch(const Eigen::Matrix3d& R_WS_start, const Eigen::Matrix3d& R_WS) {
  const Eigen::Matrix3d R = R_WS_start.transpose() * R_WS;
  return std::atan2(R(0, 2), R(0, 0));
}

}  // namespace wbc::behaviour
