#pragma once
// A surface contact that pivots about a line of its sole: a toe-off (the heel
// lifted, the foot rotating about its toe edge; Hopkins et al. 2015, IV-B.2),
// or any edge the caller names.
//
// The line, two points a, b of the sole plane (sole frame S, z = 0), has the
// line frame L: origin its middle c, y_L along b - a, z_L the sole normal,
// x_L = y_L x z_L. A pivoting contact
//  - holds the line, not the sole: its no-acceleration rows (J q̈ + J̇v = 0
//    of a flat contact, qp_assembly.hpp) become the linear acceleration of c
//    (3 rows) and the angular acceleration about x_L and z_L (2 rows), world
//    axes. The rotation about the line (y_L) is free; with hold_rotation a
//    sixth row damps it to rest, α·y_L = -hold_damping_per_s ω·y_L (the
//    step machine's hold_toe_pitch). With c held and α, ω along y_L, every
//    point c + s y_L of the line is still: a = a_c + α x s y_L + ω x (ω x s y_L) = 0.
//  - takes its wrench on the line only: in L the CoP box is the segment
//    x = 0, |y| <= half_length, so the moment about the line is zero (the
//    line cannot resist a rotation about itself). The friction, CoP and
//    yaw-moment rows of that segment (contact_model.hpp) are written in L
//    and mapped onto the contact's variables, the wrench at the sole origin
//    in sole axes, by w_L = T w_S (SoleToLineWrench).
// The contact's variables and force maps (G, W_com) do not change: only its
// rows. Fixed-size, no heap.
#include <Eigen/Core>
#include <cmath>

namespace wbc::whole_body {

/// A pivot line of a contact, in its sole frame (z = 0 plane).
struct PivotLine {
  Eigen::Vector2d a_S = Eigen::Vector2d::Zero();
  Eigen::Vector2d b_S = Eigen::Vector2d::Zero();
  /// The rotation about the line damped to rest instead of free.
  bool hold_rotation = false;
  double hold_damping_per_s = 20.0;
  /// With hold_rotation: an angular acceleration about the line added to the
  /// damping (rad/s^2), e.g. a landing sole's spring towards flat.
  double hold_acceleration_rad_per_s2 = 0.0;
};

/// The line frame L in the sole frame S.
struct PivotFrame {
  Eigen::Matrix3d R_SL = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_SL = Eigen::Vector3d::Zero();  ///< c, the line's middle
  double half_length_m = 0.0;
};

/// False (out unchanged) for non-finite points, a line shorter than 1 mm,
/// or a hold damping not finite or < 0.
inline bool MakePivotFrame(const PivotLine& line, PivotFrame& out) {
  if (!line.a_S.allFinite() || !line.b_S.allFinite() || !std::isfinite(line.hold_damping_per_s) ||
      line.hold_damping_per_s < 0.0 || !std::isfinite(line.hold_acceleration_rad_per_s2)) {
    return false;
  }
  const Eigen::Vector2d d = line.b_S - line.a_S;
  const double length = d.norm();
  if (!(length >= 1e-3)) return false;
  const Eigen::Vector3d y(d.x() / length, d.y() / length, 0.0);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  out.R_SL.col(0) = y.cross(z);
  out.R_SL.col(1) = y;
  out.R_SL.col(2) = z;
  out.p_SL = Eigen::Vector3d(0.5 * (line.a_S.x() + line.b_S.x()), 0.5 * (line.a_S.y() + line.b_S.y()), 0.0);
  out.half_length_m = 0.5 * length;
  return true;
}

inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// T with w_L = T w_S: [f; m] at the sole origin in sole axes to [f; m] at c
/// in line axes (f_L = R_SLᵀ f, m_L = R_SLᵀ (m - c x f)).
inline Eigen::Matrix<double, 6, 6> SoleToLineWrench(const PivotFrame& p) {
  Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
  const Eigen::Matrix3d Rt = p.R_SL.transpose();
  T.topLeftCorner<3, 3>() = Rt;
  T.bottomLeftCorner<3, 3>() = -Rt * Skew(p.p_SL);
  T.bottomRightCorner<3, 3>() = Rt;
  return T;
}

/// The pivot's rows A q̈ = b over q̈ (columns 0..nv), from the sole frame's
/// terms (model_terms.hpp: R_WS; J world-aligned at the sole origin,
/// [linear; angular]; velocity = J v; bias = J̇v, the classical acceleration
/// at q̈ = 0), written at row.. of A and b. Returns the rows written: 5, or
/// 6 with hold_rotation.
template <class Jac, class MatA, class VecB>
int WritePivotAccelerationRows(const Eigen::Matrix3d& R_WS, const Jac& J, const Eigen::Matrix<double, 6, 1>& velocity,
                               const Eigen::Matrix<double, 6, 1>& bias, const PivotFrame& p, const PivotLine& line,
                               Eigen::Index row, MatA& A, VecB& b) {
  const Eigen::Index nv = J.cols();
  const Eigen::Vector3d r_W = R_WS * p.p_SL;  // sole origin -> c
  const Eigen::Vector3d w = velocity.template tail<3>();
  const Eigen::Vector3d alpha_bias = bias.template tail<3>();
  // ṗ_c = ṗ_S + ω x r: J_c = J_lin - [r]x J_ang; its bias a_S + α x r + ω x (ω x r).
  A.block(row, 0, 3, nv) = J.template topRows<3>() - Skew(r_W) * J.template bottomRows<3>();
  b.template segment<3>(row) = -(bias.template head<3>() + alpha_bias.cross(r_W) + w.cross(w.cross(r_W)));
  const Eigen::Matrix3d R_WL = R_WS * p.R_SL;
  int r = 3;
  for (const int axis : {0, 2}) {
    const Eigen::Vector3d e = R_WL.col(axis);
    A.block(row + r, 0, 1, nv) = e.transpose() * J.template bottomRows<3>();
    b(row + r) = -e.dot(alpha_bias);
    ++r;
  }
  if (line.hold_rotation) {
    const Eigen::Vector3d e = R_WL.col(1);
    A.block(row + r, 0, 1, nv) = e.transpose() * J.template bottomRows<3>();
    b(row + r) = -e.dot(alpha_bias) - line.hold_damping_per_s * e.dot(w) + line.hold_acceleration_rad_per_s2;
    ++r;
  }
  return r;
}

}  // namespace wbc::whole_body
