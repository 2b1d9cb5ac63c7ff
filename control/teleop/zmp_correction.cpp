#include "control/teleop/zmp_correction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wbc::teleop {
namespace {
double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

double SupportPolygon::Depth(const Eigen::Vector2d& p) const {
  double depth = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) depth = std::min(depth, offset[i] - normal[i].dot(p));
  return count >= 3 ? depth : -std::numeric_limits<double>::infinity();
}

bool BuildSupportPolygon(const Eigen::Vector2d* points, int num_points, SupportPolygon& polygon) {
  polygon.count = 0;
  if (points == nullptr || num_points < 3 || num_points > kMaxPolygonPoints) return false;
  std::array<Eigen::Vector2d, kMaxPolygonPoints> sorted{};
  for (int i = 0; i < num_points; ++i) {
    if (!points[i].allFinite()) return false;
    sorted[i] = points[i];
  }
  std::sort(sorted.begin(), sorted.begin() + num_points, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  // Andrew's monotone chain: lower hull then upper hull, counter-clockwise.
  std::array<Eigen::Vector2d, 2 * kMaxPolygonPoints> hull{};
  int k = 0;
  for (int i = 0; i < num_points; ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], sorted[i]) <= 1e-12) --k;
    hull[k++] = sorted[i];
  }
  for (int i = num_points - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], sorted[i]) <= 1e-12) --k;
    hull[k++] = sorted[i];
  }
  const int n = k - 1;  // the last point repeats the first
  if (n < 3) return false;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d edge = hull[i + 1] - hull[i];
    polygon.vertex[i] = hull[i];
    polygon.normal[i] = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
    polygon.offset[i] = polygon.normal[i].dot(hull[i]);
  }
  polygon.count = n;
  return true;
}

namespace {
/// The point of the polygon shrunk by `margin` nearest to p (a few projection rounds; exact for boxes).
Eigen::Vector2d ProjectInside(const SupportPolygon& polygon, double margin, Eigen::Vector2d p) {
  for (int round = 0; round < 8 && polygon.Depth(p) < margin - 1e-12; ++round) {
    for (int i = 0; i < polygon.count; ++i) {
      const double excess = polygon.normal[i].dot(p) - (polygon.offset[i] - margin);
      if (excess > 0.0) p -= excess * polygon.normal[i];
    }
  }
  return p;
}
}  // namespace

void ZmpCorrection::Reset(const Eigen::Vector2d& p_com) {
  p_ = p_com;
  v_.setZero();
  v_ff_.setZero();
  p_des_prev_ = p_com;
  v_des_prev_.setZero();
  started_ = true;
  workspace_.ClearWarmStart();
}

bool ZmpCorrection::Solve(const Eigen::Vector2d& a, double k, double tau, const SupportPolygon& polygon, bool capture,
                          const Eigen::Vector2d& target_zmp, Eigen::Vector2d& zmp) {
  const int rows = polygon.count * (capture ? 2 : 1);
  problem_.Reset(2, 0, rows);
  problem_.H.topLeftCorner<2, 2>().setIdentity();
  problem_.g.head<2>() = -target_zmp;
  for (int i = 0; i < polygon.count; ++i) {
    const double bound = polygon.offset[i] - config_.margin_m;
    problem_.C.row(i).head<2>() = polygon.normal[i].transpose();
    problem_.c_upper(i) = bound;
    if (capture) {
      // n' (p + tau (a - k z)) <= bound, divided by tau k.
      const int r = polygon.count + i;
      problem_.C.row(r).head<2>() = -polygon.normal[i].transpose();
      const double xi_bound = polygon.offset[i] - std::max(config_.com_margin_m, config_.margin_m);
      problem_.c_upper(r) = (xi_bound - polygon.normal[i].dot(p_ + tau * a)) / (tau * k);
    }
  }
  const qp::Status status = workspace_.Solve(problem_, options_, solution_);
  if (status != qp::Status::kOptimal) return false;
  zmp = solution_.x.head<2>();
  return zmp.allFinite();
}

bool ZmpCorrection::Update(const Eigen::Vector2d& p_des, const SupportPolygon& polygon, double dt,
                           double measured_height_m, ZmpCorrectionOutput& out) {
  if (!started_) Reset(p_des);
  ++stats_.updates;
  const double h = measured_height_m > 0.05 ? measured_height_m : config_.com_height_m;
  const double omega2 = config_.gravity_mps2 / h;
  const double omega = std::sqrt(omega2);
  const double k = dt * omega2;
  const double tau = dt + 1.0 / omega;
  if (!(dt > 0.0) || !p_des.allFinite() || polygon.count < 3) {
    ++stats_.qp_failures;
    out.p_com = p_;
    out.v_com = v_;
    return false;
  }
  // The uncorrected command's velocity (low-passed) and LIPM ZMP.
  const double blend = std::min(1.0, dt / std::max(config_.velocity_filter_s, dt));
  v_ff_ += blend * ((p_des - p_des_prev_) / dt - v_ff_);
  const Eigen::Vector2d v_des_ff = v_ff_;
  out.p_zmp_desired = p_des - (v_des_ff - v_des_prev_) / (dt * omega2);
  if (!polygon.Contains(out.p_zmp_desired)) ++stats_.desired_zmp_outside;
  p_des_prev_ = p_des;
  v_des_prev_ = v_des_ff;

  Eigen::Vector2d v_des = v_des_ff + (p_des - p_) / config_.tracking_time_s;
  const double speed = v_des.norm();
  if (speed > config_.max_com_speed_mps) v_des *= config_.max_com_speed_mps / speed;
  out.capture_point_dropped = false;
  const double xi_margin = std::max(config_.com_margin_m, config_.margin_m);
  if (config_.capture_point_constraint && polygon.Depth(p_ + v_ / omega) < xi_margin - 1e-9) {
    // Not viable: move the commanded state back (CoM inside, xi on the edge).
    out.capture_point_dropped = true;
    ++stats_.capture_point_dropped;
    p_ = ProjectInside(polygon, xi_margin, p_);
    v_ = omega * (ProjectInside(polygon, xi_margin, p_ + v_ / omega) - p_);
  }
  Eigen::Vector2d a = v_ + k * p_;  // v_next = a - k z
  Eigen::Vector2d target_zmp = (a - v_des) / k;
  Eigen::Vector2d zmp = target_zmp;
  bool solved = Solve(a, k, tau, polygon, config_.capture_point_constraint, target_zmp, zmp);
  if (!solved && config_.capture_point_constraint) {
    // The discrete step missed by rounding: stop the commanded CoM, solve again.
    out.capture_point_dropped = true;
    ++stats_.capture_point_dropped;
    v_.setZero();
    a = k * p_;
    target_zmp = (a - v_des) / k;
    solved = Solve(a, k, tau, polygon, true, target_zmp, zmp);
  }
  if (!solved) {
    ++stats_.qp_failures;
    v_.setZero();
    out.p_com = p_;
    out.v_com = v_;
    return false;
  }
  out.active = (zmp - target_zmp).norm() > 1e-9;
  if (out.active) ++stats_.active;
  v_ = a - k * zmp;
  p_ += dt * v_;
  out.p_com = p_;
  out.v_com = v_;
  out.p_zmp = zmp;
  stats_.max_correction_m = std::max(stats_.max_correction_m, (p_ - p_des).norm());
  return true;
}

}  // namespace wbc::teleop
