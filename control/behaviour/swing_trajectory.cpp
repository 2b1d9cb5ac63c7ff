#include "control/behaviour/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace wbc::behaviour {

bool SwingTrajectory::Configure(const SolePose& lift_off, const SolePose& foothold, const SwingParameters& p) {
  if (!lift_off.p_W.allFinite() || !foothold.p_W.allFinite() || !lift_off.q_W.coeffs().allFinite() ||
      !foothold.q_W.coeffs().allFinite() || !std::isfinite(p.duration_s) || !(p.duration_s > 0.0) ||
      !std::isfinite(p.apex_m) || p.apex_m < 0.0 || !std::isfinite(p.touchdown_speed_mps) ||
      p.touchdown_speed_mps < 0.0 || !std::isfinite(p.max_extension_m) || p.max_extension_m < 0.0) {
    return false;
  }
  const double T = p.duration_s;
  Quintic x, y, up, down;
  MinJerkOrientation o;
  const double apex = std::max(lift_off.p_W.z(), foothold.p_W.z()) + p.apex_m;
  if (!x.Configure(T, {lift_off.p_W.x(), 0, 0}, {foothold.p_W.x(), 0, 0}) ||
      !y.Configure(T, {lift_off.p_W.y(), 0, 0}, {foothold.p_W.y(), 0, 0}) ||
      !up.Configure(0.5 * T, {lift_off.p_W.z(), 0, 0}, {apex, 0, 0}) ||
      !down.Configure(0.5 * T, {apex, 0, 0}, {foothold.p_W.z(), -p.touchdown_speed_mps, 0}) ||
      !o.Configure(T, lift_off.q_W.normalized().toRotationMatrix(), foothold.q_W.normalized().toRotationMatrix())) {
    return false;
  }
  x_ = x;
  y_ = y;
  up_ = up;
  down_ = down;
  orientation_ = o;
  params_ = p;
  foothold_z_ = foothold.p_W.z();
  return true;
}

SwingState SwingTrajectory::Evaluate(double t) const {
  const double T = params_.duration_s;
  if (!std::isfinite(t)) t = 0.0;
  t = std::max(t, 0.0);
  SwingState s;
  const AxisState ax = x_.Evaluate(t), ay = y_.Evaluate(t);
  AxisState az;
  if (t < 0.5 * T) {
    az = up_.Evaluate(t);
  } else if (t <= T) {
    az = down_.Evaluate(t - 0.5 * T);
  } else {
    // Late heel strike: keep going down at the touchdown speed, bounded.
    const double extension = std::min(params_.touchdown_speed_mps * (t - T), params_.max_extension_m);
    az.p = foothold_z_ - extension;
    az.v = extension < params_.max_extension_m ? -params_.touchdown_speed_mps : 0.0;
    az.a = 0.0;
  }
  s.p_W = Eigen::Vector3d(ax.p, ay.p, az.p);
  s.v_W = Eigen::Vector3d(ax.v, ay.v, az.v);
  s.a_W = Eigen::Vector3d(ax.a, ay.a, az.a);
  const OrientationState o = orientation_.Evaluate(t);
  s.R_W = o.R;
  s.w_W = o.w;
  s.w_dot_W = o.w_dot;
  return s;
}

}  // namespace wbc::behaviour
