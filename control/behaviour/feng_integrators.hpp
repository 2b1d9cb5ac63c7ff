#pragma once
// The two integrators of Feng et al. 2014, V-A, that compensate for model
// errors in slow walking and standing.
//
// V-A.3, desired-CoM offset: the measured CoP approximates the true CoM
// (ground projection) when the robot moves slowly; the error between the
// desired CoM and the measured CoP is integrated and offsets the desired CoM
// so that the true CoM ends up where it is wanted ("set up similarly to
// Eq. 4"):
//   offset += K_i dt (p_Com_desired - p_Cop_measured),   p*_Com = p'_Com + offset
// horizontal only, and only while the caller says the robot is slow (Feng:
// second half of double support and single support).
//
// V-A.1, Eq. (4), swing-foot position:
//   err_swing += K_i (x'_swing_d - x_swing),   x*_swing_d = x'_swing_d + err_swing
// with the forward-kinematics swing-foot position x_swing; here with dt made
// explicit (K_i in 1/s) so the gain does not depend on the tick rate.
//
// Both clamp the integral (anti-windup) and ignore non-finite input (counted).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace wbc::behaviour {

class ComOffsetIntegrator {
 public:
  ComOffsetIntegrator(double gain_per_s = 0.5, double limit_m = 0.03) : gain_(gain_per_s), limit_(limit_m) {}
  void Reset() { offset_.setZero(); }
  /// p_WCom_desired: the nominal desired CoM (before the offset), p_WCop: measured.
  /// Returns the offset desired CoM (horizontal offset, z untouched).
  Eigen::Vector3d Update(const Eigen::Vector3d& p_WCom_desired, const Eigen::Vector3d& p_WCop_measured, double dt_s,
                         bool active) {
    if (!p_WCom_desired.allFinite() || !p_WCop_measured.allFinite() || !std::isfinite(dt_s) || dt_s < 0.0) {
      ++rejected_;
      return p_WCom_desired.allFinite() ? Eigen::Vector3d(p_WCom_desired + Offset3()) : Eigen::Vector3d(Offset3());
    }
    if (active) {
      offset_ += gain_ * dt_s * (p_WCom_desired.head<2>() - p_WCop_measured.head<2>());
      offset_ = offset_.cwiseMax(-limit_).cwiseMin(limit_);
    }
    return p_WCom_desired + Offset3();
  }
  Eigen::Vector2d Offset() const { return offset_; }
  std::uint32_t Rejected() const { return rejected_; }

 private:
  Eigen::Vector3d Offset3() const { return Eigen::Vector3d(offset_.x(), offset_.y(), 0.0); }
  double gain_, limit_;
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();
  std::uint32_t rejected_ = 0;
};

class SwingFootIntegrator {
 public:
  SwingFootIntegrator(double gain_per_s = 2.0, double limit_m = 0.03) : gain_(gain_per_s), limit_(limit_m) {}
  /// At lift-off: the integral restarts for each swing.
  void Reset() { err_.setZero(); }
  /// Feng (4): returns x*_swing_d = x'_swing_d + err.
  Eigen::Vector3d Update(const Eigen::Vector3d& p_WSwing_desired, const Eigen::Vector3d& p_WSwing_measured,
                         double dt_s) {
    if (!p_WSwing_desired.allFinite() || !p_WSwing_measured.allFinite() || !std::isfinite(dt_s) || dt_s < 0.0) {
      ++rejected_;
      return p_WSwing_desired.allFinite() ? Eigen::Vector3d(p_WSwing_desired + err_) : err_;
    }
    err_ += gain_ * dt_s * (p_WSwing_desired - p_WSwing_measured);
    err_ = err_.cwiseMax(-limit_).cwiseMin(limit_);
    return p_WSwing_desired + err_;
  }
  Eigen::Vector3d Error() const { return err_; }
  std::uint32_t Rejected() const { return rejected_; }

 private:
  double gain_, limit_;
  Eigen::Vector3d err_ = Eigen::Vector3d::Zero();
  std::uint32_t rejected_ = 0;
};

}  // namespace wbc::behaviour
