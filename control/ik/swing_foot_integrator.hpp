#pragma once
// Integrator on the desired swing-foot position (Feng et al. 2014, eq. (4)):
//   err_swing  <- err_swing + Ki (x'_swing_d - x_swing)
//   x*_swing_d  = x'_swing_d + err_swing
// x'_swing_d is the planner's swing-foot position, x_swing the position from
// forward kinematics of the measured state, x*_swing_d the target given to IK
// (and ID). Why: with the stance ankle in torque mode the ankle's tracking
// error propagates up the chain and the swing foot lands short; the integral
// moves the IK target until the measured foot is where the planner wants it.
//
// The integral is bounded per axis (anti-windup: a foot blocked by an
// obstacle must not accumulate an unbounded offset) and reset when a new swing
// begins. A non-finite input leaves the integral unchanged and is counted.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace wbc::ik {

class SwingFootIntegrator {
 public:
  using Vec3 = Eigen::Vector3d;

  /// ki: per tick (Feng's discrete Ki); max_offset_m: bound of |err| per axis.
  SwingFootIntegrator(double ki, double max_offset_m) : ki_(ki), max_offset_m_(max_offset_m) {}

  /// Start of a swing phase: forget the previous integral.
  void Reset() { err_.setZero(); }

  /// One tick of eq. (4); returns x*_swing_d.
  Vec3 Update(const Vec3& x_swing_d_planned, const Vec3& x_swing_measured) {
    if (!x_swing_d_planned.allFinite() || !x_swing_measured.allFinite()) {
      ++rejected_;
      return x_swing_d_planned.allFinite() ? Vec3(x_swing_d_planned + err_) : last_target_;
    }
    err_ += ki_ * (x_swing_d_planned - x_swing_measured);
    err_ = err_.cwiseMax(-max_offset_m_).cwiseMin(max_offset_m_);
    last_target_ = x_swing_d_planned + err_;
    return last_target_;
  }

  const Vec3& integral() const { return err_; }
  uint32_t rejected_inputs() const { return rejected_; }

 private:
  double ki_;
  double max_offset_m_;
  Vec3 err_ = Vec3::Zero();
  Vec3 last_target_ = Vec3::Zero();
  uint32_t rejected_ = 0;
};

}  // namespace wbc::ik
