#pragma once
// The support polygon of the feet in contact (the convex hull of their
// contact points, world xy) and the signed distance of a point to it:
// positive inside (the margin to the nearest edge), negative outside (the
// distance to the polygon). Host-side measurement of the simulator (heap use
// is fine here): the CoP margin of summary.json.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace wbc::sim {

/// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
inline std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

/// Signed distance of x to the convex polygon `hull` (counter-clockwise, >= 3
/// points): > 0 inside, < 0 outside. NaN for a degenerate polygon.
inline double SignedDistanceToPolygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& x) {
  if (hull.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  double min_edge = std::numeric_limits<double>::infinity();  // distance to the nearest edge segment
  bool inside = true;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = b - a;
    const double side = e.x() * (x - a).y() - e.y() * (x - a).x();  // > 0: left of the edge (inside)
    if (side < 0) inside = false;
    const double s = std::clamp((x - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    min_edge = std::min(min_edge, (a + s * e - x).norm());
  }
  return inside ? min_edge : -min_edge;
}

}  // namespace wbc::sim
