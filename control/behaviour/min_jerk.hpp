#pragma once
// Fifth-order minimum-jerk polynomials (Hopkins et al. 2015, IV-A.3: "pelvis
// and swing foot trajectories are generated using piecewise 5th order
// minimum jerk polynomials"). A quintic is the unique polynomial meeting
// position, velocity and acceleration at both ends; with zero end velocity
// and acceleration it is the minimum-jerk profile 10s^3 - 15s^4 + 6s^5.
//
// Header only, no heap; Evaluate() clamps t to [0, T] (before: the start
// state, after: the end state).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "control/math/so3.hpp"

namespace wbc::behaviour {

/// A state on one axis: position, velocity, acceleration.
struct AxisState {
  double p = 0.0, v = 0.0, a = 0.0;
};

/// p(t) = sum c_i t^i, i = 0..5, on [0, T].
class Quintic {
 public:
  /// False (and unchanged) if T is not finite and positive or a boundary value is not finite.
  bool Configure(double T, const AxisState& start, const AxisState& end) {
    if (!std::isfinite(T) || !(T > 0.0)) return false;
    for (double x : {start.p, start.v, start.a, end.p, end.v, end.a}) {
      if (!std::isfinite(x)) return false;
    }
    // c0..c2 from the start; c3..c5 from the end conditions (closed form of
    // the 3x3 solve, see e.g. Craig, Introduction to Robotics, 7.3).
    const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const double dp = end.p - start.p - start.v * T - 0.5 * start.a * T2;
    const double dv = end.v - start.v - start.a * T;
    const double da = end.a - start.a;
    c_[0] = start.p;
    c_[1] = start.v;
    c_[2] = 0.5 * start.a;
    c_[3] = (10.0 * dp - 4.0 * dv * T + 0.5 * da * T2) / T3;
    c_[4] = (-15.0 * dp + 7.0 * dv * T - da * T2) / T4;
    c_[5] = (6.0 * dp - 3.0 * dv * T + 0.5 * da * T2) / T5;
    T_ = T;
    return true;
  }

  AxisState Evaluate(double t) const {
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, T_);
    AxisState s;
    s.p = c_[0] + t * (c_[1] + t * (c_[2] + t * (c_[3] + t * (c_[4] + t * c_[5]))));
    s.v = c_[1] + t * (2.0 * c_[2] + t * (3.0 * c_[3] + t * (4.0 * c_[4] + t * 5.0 * c_[5])));
    s.a = 2.0 * c_[2] + t * (6.0 * c_[3] + t * (12.0 * c_[4] + t * 20.0 * c_[5]));
    return s;
  }

  double Duration() const { return T_; }

 private:
  double c_[6] = {0, 0, 0, 0, 0, 0};
  double T_ = 1.0;
};

/// The rest-to-rest minimum-jerk phase s(t) in [0, 1] with its derivatives.
inline AxisState MinJerkPhase(double t, double T) {
  AxisState s;
  if (!(T > 0.0) || !std::isfinite(t)) return s;
  const double x = std::clamp(t / T, 0.0, 1.0);
  const double x2 = x * x, x3 = x2 * x;
  s.p = 10.0 * x3 - 15.0 * x3 * x + 6.0 * x3 * x2;
  s.v = (30.0 * x2 - 60.0 * x3 + 30.0 * x3 * x) / T;
  s.a = (60.0 * x - 180.0 * x2 + 120.0 * x3) / (T * T);
  return s;
}

/// Position (per-axis quintic) and velocity/acceleration of a 3-D point.
struct PointTrajectoryState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
};

/// An orientation rest-to-rest: R(t) = R_0 Exp(s(t) theta), theta = Log(R_0^T R_1),
/// so the angular velocity (world) is s'(t) R_0 theta and the acceleration s'' R_0 theta.
struct OrientationState {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), w_dot = Eigen::Vector3d::Zero();  // world frame
};

class MinJerkOrientation {
 public:
  bool Configure(double T, const Eigen::Matrix3d& R_start, const Eigen::Matrix3d& R_end) {
    if (!std::isfinite(T) || !(T > 0.0) || !R_start.allFinite() || !R_end.allFinite()) return false;
    R0_ = R_start;
    theta_ = math::Log<double>(R_start.transpose() * R_end);
    T_ = T;
    return theta_.allFinite();
  }
  OrientationState Evaluate(double t) const {
    const AxisState s = MinJerkPhase(t, T_);
    OrientationState o;
    o.R = R0_ * math::Exp<double>(s.p * theta_);
    const Eigen::Vector3d axis_W = R0_ * theta_;  // Exp(s theta) keeps theta fixed: body and world axes agree
    o.w = s.v * axis_W;
    o.w_dot = s.a * axis_W;
    return o;
  }

 private:
  Eigen::Matrix3d R0_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d theta_ = Eigen::Vector3d::Zero();
  double T_ = 1.0;
};

}  // namespace wbc::behaviour
