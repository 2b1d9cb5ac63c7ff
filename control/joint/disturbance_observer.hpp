#pragma once
// Disturbance observer on the spring force of a series-elastic actuator
// (Hopkins et al. 2015, V-C: "a model-based disturbance observer based on
// spring force measurements"). Nominal plant with the output held: motor-side
// inertia J, viscous friction b, spring k:
//   P_n(s) = f_s / u = k / (J s^2 + b s + k).
// The estimate d = Q(s) [P_n^-1(s) f_s - u] with the low-pass
// Q(s) = w^2 / (s^2 + 2 zeta w s + w^2) is proper; subtracting it from the
// command makes the actuator behave like P_n below w (friction, load motion
// and model error rejected).
#include "control/joint/biquad.hpp"

namespace wbc::control {

template <typename Scalar>
struct NominalSeaModel {
  Scalar inertia;        ///< J, reflected to the actuator output (kg m^2 or kg)
  Scalar friction;       ///< b (N m s/rad or N s/m)
  Scalar spring_stiffness;  ///< k (N m/rad or N/m)
};

template <typename Scalar>
class SpringForceDisturbanceObserver {
 public:
  bool Configure(const NominalSeaModel<Scalar>& model, Scalar bandwidth_rad_per_s, Scalar damping_ratio,
                 Scalar sample_time_s) {
    const Scalar w2 = bandwidth_rad_per_s * bandwidth_rad_per_s;
    const Scalar two_zeta_w = Scalar(2) * damping_ratio * bandwidth_rad_per_s;
    if (!(model.spring_stiffness > Scalar(0))) return false;
    const Scalar g = w2 / model.spring_stiffness;
    const bool inverse_ok = inverse_model_.Configure(
        ContinuousBiquad<Scalar>{g * model.inertia, g * model.friction, g * model.spring_stiffness, Scalar(1),
                                 two_zeta_w, w2},
        sample_time_s);
    const bool q_ok = q_filter_.Configure(
        ContinuousBiquad<Scalar>{Scalar(0), Scalar(0), w2, Scalar(1), two_zeta_w, w2}, sample_time_s);
    return inverse_ok && q_ok;
  }
  /// One sample: the spring force measured now and the command applied in the
  /// previous sample (the one that produced it). Returns the estimate.
  Scalar Step(Scalar spring_force, Scalar previous_command) {
    estimate_ = inverse_model_.Step(spring_force) - q_filter_.Step(previous_command);
    return estimate_;
  }
  Scalar Estimate() const { return estimate_; }
  void Reset(Scalar spring_force = Scalar(0)) {
    inverse_model_.Reset(spring_force);
    q_filter_.Reset(spring_force);
    estimate_ = Scalar(0);
  }

 private:
  TustinBiquad<Scalar> inverse_model_;  // Q P_n^-1
  TustinBiquad<Scalar> q_filter_;       // Q
  Scalar estimate_ = Scalar(0);
};

}  // namespace wbc::control
