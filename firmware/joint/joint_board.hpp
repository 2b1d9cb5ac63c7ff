#pragma once
// The joint-board application: one tick of the joint loop, the same source on
// the Cortex-M4 image and as a virtual board on the host. Per tick (in this
// order): take the latest valid command frame (validated and counted in
// OnCommandFrame), check the sensors, run the safety supervisor, compute the
// desired joint torque (impedance law or one of Hopkins' variants), run the
// series-elastic force loop, and hand the motor torque to the output stage;
// answer each accepted command with one state frame.
//
// Safety: no valid command for command_timeout_s → damping mode; damping for
// damping_timeout_s more → disabled. Position, velocity or temperature beyond
// its limit → damping (temperature: disabled). Desired torque clamped to the
// torque limit. Any non-finite sensor value or result → output off, counted;
// a NaN never reaches the output stage.
#include <cstdint>

#include "control/joint/sea_force_control.hpp"
#include "firmware/protocol/joint_codec.hpp"
#include "hal/can_frame.hpp"
#include "hal/joint_io.hpp"
#include "hal/joint_types.hpp"

namespace wbc::firmware {

enum class ImpedanceVariant : uint8_t {
  kFengPd = 0,               ///< tau_d = tau_ff + kp (q_d - q) + kd (qd_d - qd)
  kHopkinsOuterDamping = 1,  ///< Hopkins (23): damping b_q = kd on the joint velocity
  kHopkinsInnerDamping = 2,  ///< Hopkins (24): damping b_l = kd on the actuator velocity
};

struct JointBoardConfig {
  uint32_t command_id = 0x101;
  uint32_t state_id = 0x181;
  float loop_rate_hz = 10000.0f;           ///< 2000..10000
  float command_timeout_s = 0.02f;
  float damping_timeout_s = 0.5f;
  float safe_damping_Nms_per_rad = 5.0f;   ///< damping-mode gain
  float position_min_rad = -2.5f;
  float position_max_rad = 2.5f;
  float velocity_limit_rad_per_s = 20.0f;
  float torque_limit_Nm = 150.0f;          ///< desired joint torque bound
  float temperature_limit_C = 90.0f;
  ImpedanceVariant variant = ImpedanceVariant::kFengPd;
  float hopkins_gamma = 1.0f;
  float mechanism_jacobian = 1.0f;         ///< J_l: 1 for an in-line rotary actuator
  // kd injects the damping the lightly damped spring-motor mode lacks (zeta 0.05
  // open loop); the integrator stays small so it cannot excite that mode.
  control::SeaForceGains<float> sea_gains{3.0f, 30.0f, 0.03f, 3000.0f, 60.0f, 200.0f, 300.0f, 0.8f};
  control::NominalSeaModel<float> nominal{0.3f, 2.0f, 3000.0f};
};

/// Why a configuration was refused.
enum class ConfigError : uint8_t {
  kNone, kLoopRate, kTimeouts, kLimits, kGains, kJacobian, kIds
};
const char* ConfigErrorText(ConfigError error);

struct JointBoardCounters {
  protocol::RejectCounters rejected;
  uint32_t accepted_commands = 0;
  uint32_t out_of_limit_commands = 0;  ///< also counted as rejected kOutOfRange
  uint32_t non_finite_events = 0;
  uint32_t timeouts = 0;
  uint32_t ticks = 0;
};

class JointBoard {
 public:
  ConfigError Configure(const JointBoardConfig& config);
  /// Validates one received frame; applies it only when every check passes.
  void OnCommandFrame(const hal::CanFrame& frame);
  /// One loop tick. Returns the output-stage command; when a state frame is
  /// due it is written to `state_frame` and `state_due` set.
  hal::ActuatorCommand Tick(const hal::JointSensorSample& sample, hal::CanFrame& state_frame, bool& state_due);

  hal::JointMode Mode() const { return mode_; }
  uint8_t FaultBits() const { return fault_bits_; }
  const JointBoardCounters& Counters() const { return counters_; }
  float DesiredTorqueNm() const { return desired_torque_Nm_; }

 private:
  float ComputeDesiredTorque(const hal::JointSensorSample& sample) const;
  void EnterMode(hal::JointMode mode, float spring_torque_Nm);

  JointBoardConfig config_{};
  bool configured_ = false;
  float dt_s_ = 1e-4f;
  uint32_t timeout_ticks_ = 0;
  uint32_t disable_ticks_ = 0;
  control::SeaForceController<float> force_loop_;
  protocol::SequenceChecker sequence_{3};
  hal::JointCommand command_{};
  bool new_command_ = false;
  bool reply_due_ = false;
  uint32_t ticks_since_command_ = 0;
  hal::JointMode mode_ = hal::JointMode::kDisabled;
  uint8_t fault_bits_ = hal::kFaultNone;
  uint8_t state_counter_ = 0;
  float desired_torque_Nm_ = 0.0f;
  JointBoardCounters counters_;
};

}  // namespace wbc::firmware
