#pragma once
// Series-elastic actuator force control (Hopkins et al. 2015, V-C): PID on
// the spring-force error, unity feed-forward of the desired force (the
// nominal actuator has unit DC gain from command to spring force), and the
// disturbance observer of disturbance_observer.hpp. The derivative acts on
// the measured force through a first-order filter (no derivative kick), the
// integrator is clamped (anti-windup), and the output saturates at the
// actuator's limit; the observer sees the saturated command, so it never
// winds up either.
#include "control/joint/disturbance_observer.hpp"

namespace wbc::control {

template <typename Scalar>
struct SeaForceGains {
  Scalar kp;                   ///< 1/1 (force per force error)
  Scalar ki;                   ///< 1/s
  Scalar kd;                   ///< s
  Scalar derivative_filter_rad_per_s;
  Scalar integrator_limit;     ///< |ki * integral| bound, in force units
  Scalar output_limit;         ///< actuator command bound, in force units
  Scalar dob_bandwidth_rad_per_s;  ///< 0 disables the observer
  Scalar dob_damping_ratio;
};

template <typename Scalar>
class SeaForceController {
 public:
  bool Configure(const SeaForceGains<Scalar>& gains, const NominalSeaModel<Scalar>& model, Scalar sample_time_s) {
    gains_ = gains;
    dt_ = sample_time_s;
    use_dob_ = gains.dob_bandwidth_rad_per_s > Scalar(0);
    if (!(sample_time_s > Scalar(0)) || !(gains.output_limit > Scalar(0))) return false;
    if (use_dob_ && !observer_.Configure(model, gains.dob_bandwidth_rad_per_s, gains.dob_damping_ratio, sample_time_s)) {
      return false;
    }
    // Backward-Euler first-order derivative filter: alpha = T / (T + 1/w).
    const Scalar tau = Scalar(1) / gains.derivative_filter_rad_per_s;
    derivative_alpha_ = sample_time_s / (sample_time_s + tau);
    Reset(Scalar(0));
    return true;
  }

  Scalar Step(Scalar desired_force, Scalar measured_force) {
    const Scalar error = desired_force - measured_force;
    integral_ += gains_.ki * error * dt_;
    integral_ = Clamp(integral_, gains_.integrator_limit);
    const Scalar raw_rate = (measured_force - previous_force_) / dt_;
    filtered_rate_ += derivative_alpha_ * (raw_rate - filtered_rate_);
    previous_force_ = measured_force;
    const Scalar disturbance = use_dob_ ? observer_.Step(measured_force, previous_command_) : Scalar(0);
    const Scalar command =
        desired_force + gains_.kp * error + integral_ - gains_.kd * filtered_rate_ - disturbance;
    previous_command_ = Clamp(command, gains_.output_limit);
    saturated_ = previous_command_ != command;
    return previous_command_;
  }

  /// Forgets the history (on mode changes and after a fault).
  void Reset(Scalar measured_force) {
    integral_ = Scalar(0);
    filtered_rate_ = Scalar(0);
    previous_force_ = measured_force;
    previous_command_ = measured_force;
    observer_.Reset(measured_force);
    saturated_ = false;
  }
  bool Saturated() const { return saturated_; }
  Scalar DisturbanceEstimate() const { return use_dob_ ? observer_.Estimate() : Scalar(0); }

 private:
  static Scalar Clamp(Scalar value, Scalar limit) { return value > limit ? limit : (value < -limit ? -limit : value); }

  SeaForceGains<Scalar> gains_{};
  SpringForceDisturbanceObserver<Scalar> observer_;
  Scalar dt_ = Scalar(0);
  Scalar derivative_alpha_ = Scalar(0);
  Scalar integral_ = Scalar(0);
  Scalar filtered_rate_ = Scalar(0);
  Scalar previous_force_ = Scalar(0);
  Scalar previous_command_ = Scalar(0);
  bool use_dob_ = false;
  bool saturated_ = false;
};

}  // namespace wbc::control
