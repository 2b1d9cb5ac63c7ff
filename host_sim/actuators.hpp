#pragma once
// What sits between a joint board's output stage and an ODE joint, and
// between the joint and the board's sensors:
//  - series-elastic joints (legs: spring_stiffness > 0 in robot.yaml): the
//    motor and gearbox with the reflected rotor inertia J_r N^2 and the spring
//    of the SeriesElasticPlant (host_sim/plant, the plant the joint-firmware
//    tests use), its output driven by the joint state ODE reports, so the
//    plant integrates the motor side and the spring torque drives the ODE
//    hinge;
//  - rigid ("stiff") joints (arms, waist, neck): the board's motor torque at
//    the gearbox output is the joint torque (ODE carries the reflected rotor
//    inertia lumped into the child body, ode_world.hpp), and a joint torque
//    sensor reports it to the board as the deflection of a virtual spring of
//    kRigidSensorStiffness;
//  - torque saturation at the actuator's limit, encoder quantisation, seeded
//    Gaussian sensor noise, and the sensor faults a scenario injects.
// The boards run faster than ODE (10 kHz against the default robot's 1 kHz):
// between two physics steps the joint moves on at the velocity ODE last
// reported (joint_moves_on), so the boards see a joint in continuous motion,
// as a real one is. Held still instead, each spring winds up and jumps back
// once per physics step; the force loop's derivative turns that into a motor
// torque chattering between its +-limits on every moving leg joint, and the
// torque delivered falls short by about half the reflected inertia times the
// joint's acceleration (docs/simulator.md, "Joints between physics steps").
#include <cstdint>

#include "hal/joint_io.hpp"
#include "host_sim/plant/series_elastic_plant.hpp"
#include "host_sim/sensors.hpp"

namespace wbc::sim {

/// Stiffness the joint board's force loop is told for a rigid joint: its
/// measured "deflection" is tau / k, so state frames carry the joint torque.
inline constexpr double kRigidSensorStiffness = 10000.0;

struct ActuatorParameters {
  bool series_elastic = false;
  double gear_ratio = 100.0;
  double rotor_inertia_kgm2 = 1e-4;       ///< at the motor
  double motor_friction_Nms = 2.0;        ///< viscous, at the gearbox output
  double spring_stiffness_Nm_per_rad = 0; ///< 0 = rigid
  double spring_damping_Nms_per_rad = 0;
  double torque_limit_Nm = 100.0;
  double joint_encoder_bits = 19;         ///< absolute encoder counts per turn = 2^bits
  double motor_encoder_bits = 14;         ///< per motor turn (divided by the gear ratio)
  double position_noise_rad = 2e-5;       ///< standard deviations
  double velocity_noise_rad_per_s = 2e-3;
  double deflection_noise_rad = 2e-6;
  /// Between two physics steps the joint moves on at its last velocity
  /// (true), or is held where the step left it (false: the model before
  /// session 12; see above).
  bool joint_moves_on = true;
  double ReflectedInertia() const { return rotor_inertia_kgm2 * gear_ratio * gear_ratio; }
};

/// kd of a series-elastic actuator's force loop (the board's SeaForceController)
/// that places the damping ratio zeta at proportional gain kp, the output
/// held: J/k F'' + (b/k + kd) F' + (1 + kp) F = (1 + kp) F_d, so
/// kd = 2 zeta (1 + kp) / w_n - b/k with w_n = sqrt(k (1 + kp) / J), J the
/// reflected rotor inertia, b the motor friction. Clamped at 0: a friction
/// larger than the damping asked for leaves the loop overdamped.
double SeaForceLoopKd(const ActuatorParameters& p, double kp, double damping_ratio);
/// The lag of that loop behind a torque ramp, (b/k + kd) / (1 + kp): what the
/// central side's torque lead (central::ForceLoopLag) must assume; it is
/// 2 zeta / w_n unless SeaForceLoopKd's clamp binds.
double SeaForceLoopRampLag(const ActuatorParameters& p, double kp, double kd);

enum class SensorFault : uint8_t { kNone, kStuckEncoder, kNaN };

class JointActuator {
 public:
  JointActuator() = default;
  JointActuator(const ActuatorParameters& parameters, double q0);

  /// The joint's state from a physics step; until the next one the joint
  /// moves on at qd.
  void SetJointState(double q, double qd);
  /// One board period: the motor side under the board's (saturated) torque,
  /// the joint side moving at the last physics step's velocity.
  void Step(double dt_s, double motor_torque_Nm, bool enabled);
  /// Torque on the ODE joint now.
  double JointTorqueNm() const { return joint_torque_Nm_; }
  /// Where the joint is now (the last physics step's angle moved on at its velocity).
  double JointAngleRad() const { return q_; }
  /// What the board's sensors read (noise, quantisation, faults applied).
  hal::JointSensorSample Sample(GaussianNoise& noise);
  void InjectFault(SensorFault fault) { fault_ = fault; }
  SensorFault Fault() const { return fault_; }
  const ActuatorParameters& Parameters() const { return p_; }
  const SeriesElasticPlant<double>& Plant() const { return plant_; }

 private:
  void PlantToJoint();

  ActuatorParameters p_;
  SeriesElasticPlant<double> plant_;
  double joint_torque_Nm_ = 0.0;
  double q_ = 0.0, qd_ = 0.0;
  SensorFault fault_ = SensorFault::kNone;
  bool stuck_captured_ = false;
  hal::JointSensorSample stuck_{};
};

}  // namespace wbc::sim
