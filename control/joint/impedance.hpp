#pragma once
// Joint impedance with feed-forward torque, the joint servo law of Feng et
// al. 2014, eq. (1), with its torque-feedback term K_f (tau_d - tau) left to
// the series-elastic torque loop below it (sea_force_control.hpp):
//   tau_d = tau_ff + k_p (q_d - q) + k_d (qdot_d - qdot).
namespace wbc::control {

template <typename Scalar>
struct ImpedanceSetpoint {
  Scalar position_rad;
  Scalar velocity_rad_per_s;
  Scalar feedforward_torque_Nm;
  Scalar stiffness_Nm_per_rad;
  Scalar damping_Nms_per_rad;
};

template <typename Scalar>
Scalar ImpedanceTorque(const ImpedanceSetpoint<Scalar>& setpoint, Scalar position_rad, Scalar velocity_rad_per_s) {
  return setpoint.feedforward_torque_Nm + setpoint.stiffness_Nm_per_rad * (setpoint.position_rad - position_rad) +
         setpoint.damping_Nms_per_rad * (setpoint.velocity_rad_per_s - velocity_rad_per_s);
}

}  // namespace wbc::control
