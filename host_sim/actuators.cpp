#include "host_sim/actuators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wbc::sim {

namespace {

double Quantise(double x, double bits, double turns_per_unit = 1.0) {
  const double lsb = 2.0 * M_PI / std::pow(2.0, bits) / turns_per_unit;
  return std::round(x / lsb) * lsb;
}

SeriesElasticParameters<double> PlantParameters(const ActuatorParameters& a) {
  SeriesElasticParameters<double> p;
  p.motor_inertia_kgm2 = a.ReflectedInertia();
  p.motor_friction_Nms = a.motor_friction_Nms;
  p.spring_stiffness_Nm_per_rad = a.spring_stiffness_Nm_per_rad;
  p.spring_damping_Nms_per_rad = a.spring_damping_Nms_per_rad;
  p.motor_torque_limit_Nm = a.torque_limit_Nm;
  // The joint side is ODE's.
  p.output = a.joint_moves_on ? SeriesElasticOutput::kDriven : SeriesElasticOutput::kLocked;
  return p;
}

}  // namespace

double SeaForceLoopKd(const ActuatorParameters& p, double kp, double damping_ratio) {
  const double k = p.spring_stiffness_Nm_per_rad;
  const double wn = std::sqrt(k * (1.0 + kp) / p.ReflectedInertia());
  return std::max(0.0, 2.0 * damping_ratio * (1.0 + kp) / wn - p.motor_friction_Nms / k);
}

double SeaForceLoopRampLag(const ActuatorParameters& p, double kp, double kd) {
  return (p.motor_friction_Nms / p.spring_stiffness_Nm_per_rad + kd) / (1.0 + kp);
}

JointActuator::JointActuator(const ActuatorParameters& parameters, double q0)
    : p_(parameters), plant_(PlantParameters(parameters)), q_(q0) {
  SeriesElasticState<double> x;
  x.motor_angle_rad = q0;
  x.joint_angle_rad = q0;
  plant_.SetState(x);
}

void JointActuator::SetJointState(double q, double qd) {
  q_ = q;
  qd_ = qd;
  // Held, the plant takes the joint state at its next Step, as the model
  // before session 12 did (its spring was read against the last step's
  // angle until then): the figures measured on it stay reproducible.
  if (p_.joint_moves_on) PlantToJoint();
}

void JointActuator::PlantToJoint() {
  SeriesElasticState<double> x = plant_.State();
  x.joint_angle_rad = q_;
  x.joint_velocity_rad_per_s = qd_;
  plant_.SetState(x);
}

void JointActuator::Step(double dt_s, double motor_torque_Nm, bool enabled) {
  const double limit = p_.torque_limit_Nm;
  double tau = enabled ? motor_torque_Nm : 0.0;
  tau = tau > limit ? limit : (tau < -limit ? -limit : tau);
  if (!p_.series_elastic) {
    joint_torque_Nm_ = tau;
    if (p_.joint_moves_on) q_ += qd_ * dt_s;
    return;
  }
  if (!p_.joint_moves_on) PlantToJoint();
  plant_.Step(dt_s, tau, 0.0, 1);  // a driven output moves q on at qd, a locked one holds it
  q_ = plant_.State().joint_angle_rad;
  joint_torque_Nm_ = plant_.TransmittedTorqueNm();
}

hal::JointSensorSample JointActuator::Sample(GaussianNoise& noise) {
  const double q = q_, qd = qd_;
  hal::JointSensorSample s;
  // Noise first, then the encoder's quantisation: the noise (about one LSB
  // of the 19-bit encoder) dithers the reading, so a healthy encoder never
  // repeats one value for long; a frozen value is what the central's stuck-
  // encoder check looks for (firmware/central/fault_monitor.hpp).
  s.joint_position_rad = static_cast<float>(Quantise(q + noise.Normal(p_.position_noise_rad), p_.joint_encoder_bits));
  s.joint_velocity_rad_per_s = static_cast<float>(qd + noise.Normal(p_.velocity_noise_rad_per_s));
  if (p_.series_elastic) {
    const SeriesElasticState<double>& x = plant_.State();
    s.motor_position_rad = static_cast<float>(Quantise(x.motor_angle_rad, p_.motor_encoder_bits, p_.gear_ratio));
    s.motor_velocity_rad_per_s = static_cast<float>(x.motor_velocity_rad_per_s);
    s.spring_deflection_rad =
        static_cast<float>(plant_.SpringDeflectionRad() + noise.Normal(p_.deflection_noise_rad));
  } else {
    s.motor_position_rad = static_cast<float>(Quantise(q, p_.motor_encoder_bits, p_.gear_ratio));
    s.motor_velocity_rad_per_s = static_cast<float>(qd);
    s.spring_deflection_rad = static_cast<float>(joint_torque_Nm_ / kRigidSensorStiffness);
  }
  s.temperature_C = 40.0f;
  switch (fault_) {
    case SensorFault::kNone: stuck_captured_ = false; break;
    case SensorFault::kStuckEncoder:
      // The joint encoder freezes (position and the velocity derived from it).
      if (!stuck_captured_) {
        stuck_ = s;
        stuck_captured_ = true;
      }
      s.joint_position_rad = stuck_.joint_position_rad;
      s.joint_velocity_rad_per_s = 0.0f;
      break;
    case SensorFault::kNaN: s.joint_position_rad = std::numeric_limits<float>::quiet_NaN(); break;
  }
  return s;
}

}  // namespace wbc::sim
