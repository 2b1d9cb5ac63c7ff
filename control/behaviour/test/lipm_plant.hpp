#pragma once
// The behaviours' own test plant: a point mass (the robot's total mass at
// its CoM) on massless feet. The whole-body controller is idealised away:
// the net contact force is the one the DCM tracker asks for (its vertical
// part clamped to [0, 3 m g]), except that the CoP is clamped to the support
// polygon (the convex hull of the corners of the feet in contact), which is
// what limits a real robot. The swing foot follows its reference exactly;
// a foot touching the ground while the controller still treats it as swing
// reads a touchdown load, so heel strikes come from "sole force sensing".
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "control/behaviour/footstep_plan.hpp"
#include "control/behaviour/step_state_machine.hpp"

namespace wbc::behaviour::test_plant {

struct Polygon {
  std::array<Eigen::Vector2d, 8> v{};
  int n = 0;
};

inline double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain over at most 8 points, counter-clockwise.
inline Polygon ConvexHull(std::array<Eigen::Vector2d, 8> p, int n) {
  std::sort(p.begin(), p.begin() + n,
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::array<Eigen::Vector2d, 16> h{};
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && Cross(h[static_cast<std::size_t>(k - 2)], h[static_cast<std::size_t>(k - 1)], p[static_cast<std::size_t>(i)]) <= 0) --k;
    h[static_cast<std::size_t>(k++)] = p[static_cast<std::size_t>(i)];
  }
  for (int i = n - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && Cross(h[static_cast<std::size_t>(k - 2)], h[static_cast<std::size_t>(k - 1)], p[static_cast<std::size_t>(i)]) <= 0) --k;
    h[static_cast<std::size_t>(k++)] = p[static_cast<std::size_t>(i)];
  }
  Polygon poly;
  poly.n = std::max(0, k - 1);
  for (int i = 0; i < poly.n; ++i) poly.v[static_cast<std::size_t>(i)] = h[static_cast<std::size_t>(i)];
  return poly;
}

// Signed distance to the boundary (positive inside) and the closest point inside.
inline double SignedDistance(const Polygon& poly, const Eigen::Vector2d& x, Eigen::Vector2d* projection) {
  double best = 1e9;
  Eigen::Vector2d closest = x;
  bool inside = poly.n >= 3;
  for (int i = 0; i < poly.n; ++i) {
    const Eigen::Vector2d a = poly.v[static_cast<std::size_t>(i)], b = poly.v[static_cast<std::size_t>((i + 1) % poly.n)];
    if (Cross(a, b, x) < 0) inside = false;
    const Eigen::Vector2d ab = b - a;
    const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d c = a + s * ab;
    const double d = (x - c).norm();
    if (d < best) {
      best = d;
      closest = c;
    }
  }
  if (projection != nullptr) *projection = inside ? x : closest;
  return inside ? best : -best;
}

struct LipmPlant {
  double mass_kg = 61.0;
  double gravity = 9.81;
  double half_length = 0.12, half_width = 0.06;  // the default robot's sole (robot.yaml contact corners)
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  std::array<SolePose, 2> sole{};
  std::array<bool, 2> support{true, true};
  Eigen::Vector3d cop = Eigen::Vector3d::Zero();
  double command_margin = 0.0;  // signed distance of the commanded CoP to the support boundary
  std::array<double, 2> force_z{};

  Polygon SupportPolygon() const {
    std::array<Eigen::Vector2d, 8> pts{};
    int n = 0;
    for (std::size_t f = 0; f < 2; ++f) {
      if (!support[f]) continue;
      for (int c = 0; c < 4; ++c) {
        const Eigen::Vector3d corner(c < 2 ? half_length : -half_length, (c == 0 || c == 3) ? half_width : -half_width, 0);
        pts[static_cast<std::size_t>(n++)] = (sole[f].p_W + sole[f].q_W * corner).head<2>();
      }
    }
    return ConvexHull(pts, n);
  }

  /// One step: the commanded eCMP (on the ground) and vertical force, an
  /// external force on the CoM, the contact modes from the controller.
  void Step(const Eigen::Vector3d& p_WCmp_cmd, double f_z_cmd, const Eigen::Vector3d& f_ext,
            const std::array<FootContact, 2>& contacts, double dt) {
    for (std::size_t f = 0; f < 2; ++f) {
      const bool down = sole[f].p_W.z() <= GroundZ(f) + 1e-4;
      support[f] = down && contacts[f].mode != ContactMode::kSwing;
    }
    const Polygon poly = SupportPolygon();
    Eigen::Vector2d c2;
    command_margin = SignedDistance(poly, p_WCmp_cmd.head<2>(), &c2);
    double ground = 0.0;
    int n = 0;
    for (std::size_t f = 0; f < 2; ++f) {
      if (support[f]) {
        ground += sole[f].p_W.z();
        ++n;
      }
    }
    ground = n > 0 ? ground / n : 0.0;
    cop = Eigen::Vector3d(c2.x(), c2.y(), ground);
    const double fz = n > 0 ? std::clamp(f_z_cmd, 0.0, 3.0 * mass_kg * gravity) : 0.0;
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    f.z() = fz;
    f.head<2>() = fz * (p.head<2>() - cop.head<2>()) / (p.z() - cop.z());  // force line through the CoM
    const Eigen::Vector3d a = (f + f_ext) / mass_kg - gravity * Eigen::Vector3d::UnitZ();
    v += dt * a;  // semi-implicit Euler
    p += dt * v;
    // Sole forces: the lever rule along the line between the feet.
    force_z = {0.0, 0.0};
    if (support[0] && support[1]) {
      const Eigen::Vector2d a0 = sole[0].p_W.head<2>(), a1 = sole[1].p_W.head<2>();
      const double s = std::clamp((cop.head<2>() - a0).dot(a1 - a0) / (a1 - a0).squaredNorm(), 0.0, 1.0);
      force_z = {fz * (1.0 - s), fz * s};
    } else {
      for (std::size_t f2 = 0; f2 < 2; ++f2) {
        if (support[f2]) force_z[f2] = fz;
      }
    }
    // A foot on the ground that the controller still swings: touchdown load.
    for (std::size_t f2 = 0; f2 < 2; ++f2) {
      if (!support[f2] && sole[f2].p_W.z() <= GroundZ(f2) + 1e-4) force_z[f2] = 0.3 * mass_kg * gravity;
    }
  }

  // Flat ground, with an optional platform of platform_height for x > platform_x.
  double platform_x = 1e9, platform_height = 0.0;
  double GroundAt(const Eigen::Vector3d& p_W) const { return p_W.x() > platform_x ? platform_height : 0.0; }
  double GroundZ(std::size_t f) const { return GroundAt(sole[f].p_W); }

  /// The swing foot follows its reference, never into the ground.
  void MoveFoot(Foot foot, const Eigen::Vector3d& p_W, const Eigen::Matrix3d& R_W) {
    const std::size_t f = static_cast<std::size_t>(Index(foot));
    sole[f].p_W = p_W;
    sole[f].p_W.z() = std::max(p_W.z(), GroundZ(f));
    sole[f].q_W = Eigen::Quaterniond(R_W);
  }

  Eigen::Vector3d Dcm(double omega) const { return p + v / omega; }
};

}  // namespace wbc::behaviour::test_plant
