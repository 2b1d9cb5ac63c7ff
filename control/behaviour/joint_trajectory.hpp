#pragma once
// Upper-body joint trajectories for the stand behaviour (Hopkins et al.
// 2015, IV-A.2): knots (time, joint positions) joined by rest-to-rest
// minimum-jerk quintics, tracked by the PD law (20)
//   q''_d = q''_r + k_q (q_r - q) + b_q (q'_r - q'),
// the joint-space acceleration objective handed to the whole-body QP.
// Fixed capacity: up to kMaxTrajectoryJoints joints, kMaxTrajectoryKnots knots.
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "control/behaviour/min_jerk.hpp"

namespace wbc::behaviour {

inline constexpr int kMaxTrajectoryJoints = 24;
inline constexpr int kMaxTrajectoryKnots = 16;
using JointVector = Eigen::Matrix<double, kMaxTrajectoryJoints, 1>;

struct JointReference {
  JointVector q = JointVector::Zero(), qd = JointVector::Zero(), qdd = JointVector::Zero();
};

class JointTrajectory {
 public:
  /// Starts a trajectory of `num_joints` joints holding `q0` from time 0.
  bool Reset(int num_joints, const JointVector& q0) {
    if (num_joints < 0 || num_joints > kMaxTrajectoryJoints || !q0.head(num_joints).allFinite()) return false;
    n_ = num_joints;
    knots_ = 1;
    t_[0] = 0.0;
    q_[0] = q0;
    return true;
  }
  /// Appends a knot; times strictly increasing. False (unchanged) when full or bad.
  bool Append(double t, const JointVector& q) {
    if (knots_ >= kMaxTrajectoryKnots || !std::isfinite(t) || !(t > t_[static_cast<std::size_t>(knots_ - 1)]) ||
        !q.head(n_).allFinite()) {
      return false;
    }
    t_[static_cast<std::size_t>(knots_)] = t;
    q_[static_cast<std::size_t>(knots_)] = q;
    ++knots_;
    return true;
  }
  int NumJoints() const { return n_; }

  JointReference Evaluate(double t) const {
    JointReference r;
    if (knots_ == 0) return r;
    int i = 0;  // bounded: at most kMaxTrajectoryKnots
    while (i + 1 < knots_ - 1 && t >= t_[static_cast<std::size_t>(i) + 1]) ++i;
    if (knots_ == 1 || !std::isfinite(t) || t <= t_[0]) {
      r.q.head(n_) = q_[0].head(n_);
      return r;
    }
    const std::size_t a = static_cast<std::size_t>(i), b = a + 1;
    const AxisState s = MinJerkPhase(t - t_[a], t_[b] - t_[a]);
    const JointVector dq = q_[b] - q_[a];
    r.q.head(n_) = q_[a].head(n_) + s.p * dq.head(n_);
    r.qd.head(n_) = s.v * dq.head(n_);
    r.qdd.head(n_) = s.a * dq.head(n_);
    return r;
  }

 private:
  int n_ = 0;
  int knots_ = 0;
  std::array<double, kMaxTrajectoryKnots> t_{};
  std::array<JointVector, kMaxTrajectoryKnots> q_{};
};

/// Hopkins (20), on the first n joints.
inline JointVector JointPdAcceleration(const JointReference& r, const JointVector& q, const JointVector& qd,
                                       double kq, double bq, int n) {
  JointVector out = JointVector::Zero();
  out.head(n) = r.qdd.head(n) + kq * (r.q.head(n) - q.head(n)) + bq * (r.qd.head(n) - qd.head(n));
  return out;
}

}  // namespace wbc::behaviour
