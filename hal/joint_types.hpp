#pragma once
// Plain-data command and state of one joint, the structs that cross the
// boundary between the central controller, the protocol and a joint board.
// SI units in the joint frame: rad, rad/s, N·m, N·m/rad, N·m·s/rad, °C.
#include <cstdint>

namespace wbc::hal {

/// What the joint board does with a command.
enum class JointMode : uint8_t {
  kDisabled = 0,   ///< output stage off (zero torque, bridge disabled)
  kDamping = 1,    ///< pure damping about zero velocity (safe stop)
  kImpedance = 2,  ///< tau = tau_ff + kp (q_d - q) + kd (qd_d - qd), then SEA torque loop
  kTorque = 3,     ///< tau = tau_ff through the SEA torque loop (kp = kd = 0)
};
inline constexpr uint8_t kJointModeCount = 4;

struct JointCommand {
  JointMode mode = JointMode::kDisabled;
  float position_rad = 0.0f;
  float velocity_rad_per_s = 0.0f;
  float feedforward_torque_Nm = 0.0f;
  float stiffness_Nm_per_rad = 0.0f;
  float damping_Nms_per_rad = 0.0f;
};

/// Fault bits a joint board reports (JointState::fault_bits).
enum JointFault : uint8_t {
  kFaultNone = 0,
  kFaultCommandTimeout = 1u << 0,  ///< no valid command within the timeout
  kFaultPositionLimit = 1u << 1,
  kFaultVelocityLimit = 1u << 2,
  kFaultTorqueLimit = 1u << 3,
  kFaultOverTemperature = 1u << 4,
  kFaultBadFrame = 1u << 5,        ///< a frame was rejected since the last state frame
  kFaultNonFinite = 1u << 6,       ///< a NaN/Inf was caught before the output stage
  kFaultSensor = 1u << 7,
};

struct JointState {
  JointMode mode = JointMode::kDisabled;
  float position_rad = 0.0f;
  float velocity_rad_per_s = 0.0f;
  float torque_Nm = 0.0f;               ///< joint torque measured through the spring
  float spring_deflection_rad = 0.0f;   ///< actuator-side minus joint-side angle
  float temperature_C = 0.0f;
  uint8_t fault_bits = kFaultNone;
};

}  // namespace wbc::hal
