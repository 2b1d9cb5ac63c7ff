#pragma once
// A board's joint sensing and actuation: encoders (joint side, after the
// spring; motor side, before it), motor current, spring deflection for
// series-elastic joints, winding temperature; and the output stage.
#include <cstdint>

namespace wbc::hal {

/// One synchronous sample of a joint board's sensors, joint frame, SI units.
struct JointSensorSample {
  float joint_position_rad = 0.0f;       ///< output (post-spring) absolute encoder
  float joint_velocity_rad_per_s = 0.0f;
  float motor_position_rad = 0.0f;       ///< motor encoder divided by the gear ratio
  float motor_velocity_rad_per_s = 0.0f; ///< idem, at the gearbox output
  float spring_deflection_rad = 0.0f;    ///< motor side minus joint side
  float motor_current_A = 0.0f;
  float temperature_C = 0.0f;
  bool valid = true;                     ///< false when the sensor chain reports an error
};

/// What the output stage receives: a motor torque at the gearbox output
/// (the current loop below it is the drive's business), or off.
struct ActuatorCommand {
  float motor_torque_Nm = 0.0f;
  bool enabled = false;
};

class JointSensors {
 public:
  virtual ~JointSensors() = default;
  virtual JointSensorSample Read() = 0;

 protected:
  JointSensors() = default;
  JointSensors(const JointSensors&) = default;
  JointSensors& operator=(const JointSensors&) = default;
};

class JointActuator {
 public:
  virtual ~JointActuator() = default;
  virtual void Write(const ActuatorCommand& command) = 0;

 protected:
  JointActuator() = default;
  JointActuator(const JointActuator&) = default;
  JointActuator& operator=(const JointActuator&) = default;
};

}  // namespace wbc::hal
