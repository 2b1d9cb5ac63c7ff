#pragma once
// Contact force parameterisations and their constraints, in the sole frame
// (z = contact normal). A contact's variables ρ give its wrench at the sole
// origin, sole axes, as w_local = L ρ (LocalWrenchMap):
//   kSurface  ρ = [f; m] itself (Feng III: a 6-D contact wrench),
//   kPoints   ρ = corner forces f_i, w = Σ [f_i; p_i × f_i],
//   kPyramid  ρ = generator magnitudes, f_i = Σ_k β_ik ρ_ik (Hopkins (11)),
// and the world-aligned wrench at the sole origin is blockdiag(R_WF, R_WF) w_local.
// Free functions over fixed-size blocks; no heap.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "control/wbc/controller_config.hpp"
#include "control/wbc/pivot_line.hpp"

namespace wbc::whole_body {

/// The most variables one contact can have (4 generators per corner).
inline constexpr int kMaxContactVars = 4 * kMaxCorners;
using LocalWrenchMatrix = Eigen::Matrix<double, 6, kMaxContactVars>;

constexpr int ContactNumVars(const ContactConfig& c) {
  switch (c.model) {
    case ContactModel::kSurface: return 6;
    case ContactModel::kPoints: return 3 * c.num_corners;
    case ContactModel::kPyramid: return 4 * c.num_corners;
  }
  return 0;
}

/// Inequality rows (beyond variable bounds) a contact adds to the QP.
constexpr int ContactNumRows(const ContactConfig& c) {
  switch (c.model) {
    case ContactModel::kSurface: return 16;                   // 4 friction + 4 CoP + 8 yaw moment
    case ContactModel::kPoints: return 4 * c.num_corners + 1;  // 4 friction per corner + total normal
    case ContactModel::kPyramid: return 1;                    // total normal force
  }
  return 0;
}

/// The sole rectangle spanned by the corners (CoP bounds d^-, d^+ of Feng III-B).
struct SoleRectangle {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

inline SoleRectangle SoleRectangleOf(const ContactConfig& c) {
  SoleRectangle r{c.corners[0][0], c.corners[0][0], c.corners[0][1], c.corners[0][1]};
  for (int i = 1; i < c.num_corners; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    r.x_min = std::min(r.x_min, c.corners[idx][0]);
    r.x_max = std::max(r.x_max, c.corners[idx][0]);
    r.y_min = std::min(r.y_min, c.corners[idx][1]);
    r.y_max = std::max(r.y_max, c.corners[idx][1]);
  }
  return r;
}

/// The CoP box a surface contact may use: the corners' rectangle inset by
/// cop_margin on every side (never past its centre line).
inline SoleRectangle CopRectangleOf(const ContactConfig& c) {
  SoleRectangle r = SoleRectangleOf(c);
  const double mx = std::min(c.cop_margin, 0.5 * (r.x_max - r.x_min));
  const double my = std::min(c.cop_margin, 0.5 * (r.y_max - r.y_min));
  return {r.x_min + mx, r.x_max - mx, r.y_min + my, r.y_max - my};
}

/// Generator k (0..3) of a corner's friction pyramid, unit length, sole axes:
/// (±μ, 0, 1) and (0, ±μ, 1) normalised (Hopkins (11)). Its normal share is
/// 1 / sqrt(1 + μ²), which the total-normal-force row uses.
inline Eigen::Vector3d PyramidGenerator(double mu, int k) {
  const double s = 1.0 / std::sqrt(1.0 + mu * mu);
  switch (k) {
    case 0: return {mu * s, 0.0, s};
    case 1: return {-mu * s, 0.0, s};
    case 2: return {0.0, mu * s, s};
    default: return {0.0, -mu * s, s};
  }
}

/// w_local = L ρ; the first ContactNumVars(c) columns are set, the rest zero.
inline void LocalWrenchMap(const ContactConfig& c, LocalWrenchMatrix& L) {
  L.setZero();
  auto corner = [&](int i) {
    const auto& p = c.corners[static_cast<std::size_t>(i)];
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  switch (c.model) {
    case ContactModel::kSurface:
      L.leftCols<6>().setIdentity();
      break;
    case ContactModel::kPoints:
      for (int i = 0; i < c.num_corners; ++i) {
        const Eigen::Vector3d p = corner(i);
        for (int a = 0; a < 3; ++a) {
          const Eigen::Vector3d e = Eigen::Vector3d::Unit(a);
          L.col(3 * i + a).head<3>() = e;
          L.col(3 * i + a).tail<3>() = p.cross(e);
        }
      }
      break;
    case ContactModel::kPyramid:
      for (int i = 0; i < c.num_corners; ++i) {
        const Eigen::Vector3d p = corner(i);
        for (int k = 0; k < 4; ++k) {
          const Eigen::Vector3d beta = PyramidGenerator(c.friction, k);
          L.col(4 * i + k).head<3>() = beta;
          L.col(4 * i + k).tail<3>() = p.cross(beta);
        }
      }
      break;
  }
}

/// The yaw moment a rectangular surface contact can take (Caron, Pham,
/// Nakamura 2015, "Stability of surface contacts for humanoid robots", the
/// contact wrench cone of a rectangle): the wrench of forces at the box's 4
/// corners, each in its linearised friction pyramid |f_t| <= μ f_n, has, with
/// X, Y the box's half-lengths and τ the moment about its centre,
///   τz >= -μ(X+Y) fz + |Y fx - μ τx| + |X fy - μ τy|,
///   τz <=  μ(X+Y) fz - |Y fx + μ τx| - |X fy + μ τy|;
/// each |.| unfolds into its two signs: 8 rows, linear in [f; m] at the sole
/// origin (τ = m - c × f for the box centre c). With the friction and CoP rows
/// they are that cone exactly. The box (the CoP box, inset or a partial
/// foothold's) lies inside the sole, so its cone is inside the sole's: a
/// conservative bound on the real contact. Without it a surface contact's
/// torsional moment was free, and the QP could put an internal yaw couple of
/// ±95 Nm on two soles that can take about 7 (docs/whole-body-controller.md,
/// "Torsional moment of the soles (session 8)").
using WrenchRow = Eigen::Matrix<double, 1, 6>;  ///< coefficients of [fx, fy, fz, mx, my, mz]

/// Row k (0..7) of the 8 rows above, each a · [f; m] >= 0.
inline WrenchRow YawMomentRow(const SoleRectangle& box, double mu, int k) {
  const double cx = 0.5 * (box.x_min + box.x_max), cy = 0.5 * (box.y_min + box.y_max);
  const double hx = 0.5 * (box.x_max - box.x_min), hy = 0.5 * (box.y_max - box.y_min);
  WrenchRow fx, fy, fz, tx, ty, tz;
  fx << 1, 0, 0, 0, 0, 0;
  fy << 0, 1, 0, 0, 0, 0;
  fz << 0, 0, 1, 0, 0, 0;
  tx << 0, 0, -cy, 1, 0, 0;   // τx = mx - cy fz
  ty << 0, 0, cx, 0, 1, 0;    // τy = my + cx fz
  tz << cy, -cx, 0, 0, 0, 1;  // τz = mz - cx fy + cy fx
  const double s1 = k < 4 ? 1.0 : -1.0;
  const double s2 = (k / 2) % 2 == 0 ? 1.0 : -1.0;
  if (k % 2 == 0) {
    // τz + μ(X+Y) fz - s1 (Y fx - μ τx) - s2 (X fy - μ τy) >= 0
    return tz + mu * (hx + hy) * fz - s1 * (hy * fx - mu * tx) - s2 * (hx * fy - mu * ty);
  }
  // μ(X+Y) fz - s1 (Y fx + μ τx) - s2 (X fy + μ τy) - τz >= 0
  return mu * (hx + hy) * fz - s1 * (hy * fx + mu * tx) - s2 * (hx * fy + mu * ty) - tz;
}

/// What each of a kSurface contact's rows bounds, in WriteContactConstraints'
/// order (reports), on the sole's CoP box and when pivoting (the rows of the
/// line's segment, in the line's axes: x across the line, y along it).
inline constexpr const char* kSurfaceContactRowNames[16] = {
    "fx <= mu fz",     "fx >= -mu fz",    "fy <= mu fz",     "fy >= -mu fz",
    "cop x <= x_max",  "cop x >= x_min",  "cop y <= y_max",  "cop y >= y_min",
    "yaw moment cone 0", "yaw moment cone 1", "yaw moment cone 2", "yaw moment cone 3",
    "yaw moment cone 4", "yaw moment cone 5", "yaw moment cone 6", "yaw moment cone 7"};
inline constexpr const char* kPivotingContactRowNames[16] = {
    "line: fx <= mu fz", "line: fx >= -mu fz", "line: fy <= mu fz", "line: fy >= -mu fz",
    "line: cop on the line (my = 0)", "line: unused row", "line: cop y <= segment end", "line: cop y >= segment start",
    "line: yaw moment cone 0", "line: yaw moment cone 1", "line: yaw moment cone 2", "line: yaw moment cone 3",
    "line: yaw moment cone 4", "line: yaw moment cone 5", "line: yaw moment cone 6", "line: yaw moment cone 7"};

/// Writes the contact's inequality rows into C (rows row.., columns col..)
/// with their sides, and its variable bounds into x_lower/x_upper (from
/// col), for a normal force in [fz_min, fz_max]. Returns the rows written
/// (ContactNumRows). The constraints, in sole axes:
///   kSurface: |fx|, |fy| <= μ fz (Feng III-B, linearised cone on the
///             resultant), x_min <= -my/fz <= x_max, y_min <= mx/fz <= y_max
///             (CoP in the sole, Feng III-B), fz in [fz_min, fz_max] (bound),
///             and the yaw moment inside the surface contact wrench cone of
///             the CoP box (YawMomentRow);
///   kPoints:  per corner |fx_i|, |fy_i| <= μ fz_i, fz_i >= 0 (bounds), Σ fz_i
///             in [fz_min, fz_max];
///   kPyramid: ρ >= 0 (bounds; Hopkins (16)), Σ normal in [fz_min, fz_max].
/// cop_box (kSurface only): a CoP box other than CopRectangleOf(c).
/// pivot (kSurface only; wins over cop_box): the contact pivots about a line
/// of its sole (pivot_line.hpp): the rows of the line's segment, the CoP on
/// the line.
/// An inactive contact (LQP (5), taken off) has no variables at all.
template <class MatC, class VecL, class VecU, class VecX>
int WriteContactConstraints(const ContactConfig& c, double fz_min, double fz_max, Eigen::Index col,
                            Eigen::Index row, MatC& C, VecL& c_lower, VecU& c_upper, VecX& x_lower,
                            VecX& x_upper, const SoleRectangle* cop_box = nullptr, const PivotFrame* pivot = nullptr) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double mu = c.friction;
  int r = 0;
  auto one_sided = [&](double lower, double upper) {
    c_lower(row + r) = lower;
    c_upper(row + r) = upper;
    ++r;
  };
  switch (c.model) {
    case ContactModel::kSurface: {
      // A pivoting contact's rows are those of its line's segment, in the
      // line frame, mapped onto the sole-frame variables (pivot_line.hpp).
      const bool pivoting = pivot != nullptr;
      const SoleRectangle s = pivoting ? SoleRectangle{0.0, 0.0, -pivot->half_length_m, pivot->half_length_m}
                              : cop_box != nullptr ? *cop_box  // a partial foothold's box
                                                   : CopRectangleOf(c);
      const Eigen::Matrix<double, 6, 6> T =
          pivoting ? SoleToLineWrench(*pivot) : Eigen::Matrix<double, 6, 6>::Identity();
      auto row_of = [&](double lower, double upper, const WrenchRow& a) {
        const WrenchRow a_S = pivoting ? WrenchRow(a * T) : a;
        for (Eigen::Index k = 0; k < 6; ++k) C(row + r, col + k) = a_S(k);
        one_sided(lower, upper);
      };
      const Eigen::Index fz = col + 2;
      for (Eigen::Index k = 0; k < 6; ++k) {
        x_lower(col + k) = -kInf;
        x_upper(col + k) = kInf;
      }
      x_lower(fz) = fz_min;
      x_upper(fz) = fz_max;
      // fx - μ fz <= 0, fx + μ fz >= 0, and the same for fy.
      for (int t : {0, 1}) {
        WrenchRow a = WrenchRow::Zero();
        a(t) = 1.0;
        a(2) = -mu;
        row_of(-kInf, 0.0, a);
        a(2) = mu;
        row_of(0.0, kInf, a);
      }
      // x_min fz <= -my <= x_max fz; y_min fz <= mx <= y_max fz. On a pivot
      // line x_min = x_max = 0: one row my_L = 0 (and an empty one, so
      // that the contact's row count stays ContactNumRows).
      WrenchRow a = WrenchRow::Zero();
      a(4) = -1.0;
      if (pivoting) {
        row_of(0.0, 0.0, a);
        row_of(-kInf, kInf, WrenchRow::Zero());
      } else {
        a(2) = -s.x_max;
        row_of(-kInf, 0.0, a);
        a(2) = -s.x_min;
        row_of(0.0, kInf, a);
      }
      a.setZero();
      a(3) = 1.0;
      a(2) = -s.y_max;
      row_of(-kInf, 0.0, a);
      a(2) = -s.y_min;
      row_of(0.0, kInf, a);
      for (int k = 0; k < 8; ++k) row_of(0.0, kInf, YawMomentRow(s, mu, k));
      break;
    }
    case ContactModel::kPoints: {
      const Eigen::Index total = row + 4 * c.num_corners;
      for (int i = 0; i < c.num_corners; ++i) {
        const Eigen::Index base = col + 3 * i;
        x_lower(base) = -kInf;
        x_upper(base) = kInf;
        x_lower(base + 1) = -kInf;
        x_upper(base + 1) = kInf;
        x_lower(base + 2) = 0.0;
        x_upper(base + 2) = std::max(0.0, fz_max);
        for (Eigen::Index t : {base, base + 1}) {
          C(row + r, t) = 1.0;
          C(row + r, base + 2) = -mu;
          one_sided(-kInf, 0.0);
          C(row + r, t) = 1.0;
          C(row + r, base + 2) = mu;
          one_sided(0.0, kInf);
        }
        C(total, base + 2) = 1.0;
      }
      one_sided(fz_min, fz_max);
      break;
    }
    case ContactModel::kPyramid: {
      const double normal = 1.0 / std::sqrt(1.0 + mu * mu);
      for (int k = 0; k < 4 * c.num_corners; ++k) {
        x_lower(col + k) = 0.0;
        x_upper(col + k) = kInf;
        C(row, col + k) = normal;
      }
      one_sided(fz_min, fz_max);
      break;
    }
  }
  return r;
}

}  // namespace wbc::whole_body
