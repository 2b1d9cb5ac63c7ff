#pragma once
// The two "simple" joint impedance controllers of Hopkins et al. 2015 (THOR),
// section V-C, for one joint driven by a series-elastic actuator through a
// mechanism with Jacobian J_l = d(actuator length)/d(joint angle) (a scalar
// here: one actuator per joint; J_l = 1 for a rotary actuator in line with
// the joint). Both give the desired actuator force f_a for the force loop.
//
// (23) outer-loop damping on the joint velocity qdot (post-transmission encoder):
//   f_a = J_l^-T (tau_a + b_q (gamma qdot*_a - qdot))
// (24) inner-loop damping on the actuator velocity ldot (pre-transmission
//   motor encoder), the joint-velocity setpoint mapped through the mechanism:
//   f_a = J_l^-T tau_a + b_l (gamma ldot*_a - ldot),  ldot*_a = J_l qdot*_a
// gamma in [0, 1] biases the velocity setpoint towards zero; b = 0 reduces
// both to a plain torque controller.
namespace wbc::control {

template <typename Scalar>
Scalar HopkinsOuterLoopDampingForce(Scalar joint_torque_Nm, Scalar joint_damping, Scalar gamma,
                                    Scalar joint_velocity_setpoint, Scalar joint_velocity, Scalar mechanism_jacobian) {
  return (joint_torque_Nm + joint_damping * (gamma * joint_velocity_setpoint - joint_velocity)) / mechanism_jacobian;
}

template <typename Scalar>
Scalar HopkinsInnerLoopDampingForce(Scalar joint_torque_Nm, Scalar actuator_damping, Scalar gamma,
                                    Scalar joint_velocity_setpoint, Scalar actuator_velocity,
                                    Scalar mechanism_jacobian) {
  const Scalar actuator_velocity_setpoint = mechanism_jacobian * joint_velocity_setpoint;
  return joint_torque_Nm / mechanism_jacobian + actuator_damping * (gamma * actuator_velocity_setpoint - actuator_velocity);
}

}  // namespace wbc::control
