#include "firmware/joint/joint_board.hpp"

#include "control/joint/hopkins_impedance.hpp"
#include "control/joint/impedance.hpp"

namespace wbc::firmware {

namespace {

bool Finite(float value) { return protocol::IsFinite(value); }

float Clamp(float value, float limit) { return value > limit ? limit : (value < -limit ? -limit : value); }

bool SampleIsFinite(const hal::JointSensorSample& s) {
  return Finite(s.joint_position_rad) && Finite(s.joint_velocity_rad_per_s) && Finite(s.motor_position_rad) &&
         Finite(s.motor_velocity_rad_per_s) && Finite(s.spring_deflection_rad) && Finite(s.temperature_C);
}

}  // namespace

const char* ConfigErrorText(ConfigError error) {
  switch (error) {
    case ConfigError::kNone: return "ok";
    case ConfigError::kLoopRate: return "loop rate must be within 2000..10000 Hz";
    case ConfigError::kTimeouts: return "command and damping timeouts must be positive and longer than one tick";
    case ConfigError::kLimits: return "limits must be finite, positive, with position_min < position_max";
    case ConfigError::kGains: return "force-loop gains or nominal model refused (non-positive output limit or stiffness)";
    case ConfigError::kJacobian: return "mechanism Jacobian must be non-zero and finite; gamma in [0, 1]";
    case ConfigError::kIds: return "command and state identifiers must be distinct 11-bit identifiers";
  }
  return "unknown";
}

ConfigError JointBoard::Configure(const JointBoardConfig& config) {
  configured_ = false;
  if (!(config.loop_rate_hz >= 2000.0f && config.loop_rate_hz <= 10000.0f)) return ConfigError::kLoopRate;
  const float dt = 1.0f / config.loop_rate_hz;
  if (!(config.command_timeout_s > dt) || !(config.damping_timeout_s > dt)) return ConfigError::kTimeouts;
  if (!(config.position_min_rad < config.position_max_rad) || !Finite(config.position_min_rad) ||
      !Finite(config.position_max_rad) || !(config.velocity_limit_rad_per_s > 0.0f) ||
      !(config.torque_limit_Nm > 0.0f) || !(config.temperature_limit_C > 0.0f) ||
      !Finite(config.velocity_limit_rad_per_s) || !Finite(config.torque_limit_Nm) ||
      !(config.safe_damping_Nms_per_rad >= 0.0f)) {
    return ConfigError::kLimits;
  }
  if (!Finite(config.mechanism_jacobian) || config.mechanism_jacobian == 0.0f || !(config.hopkins_gamma >= 0.0f) ||
      !(config.hopkins_gamma <= 1.0f)) {
    return ConfigError::kJacobian;
  }
  if (config.command_id == config.state_id || config.command_id > hal::kCanStandardIdMask ||
      config.state_id > hal::kCanStandardIdMask) {
    return ConfigError::kIds;
  }
  if (!force_loop_.Configure(config.sea_gains, config.nominal, dt)) return ConfigError::kGains;
  config_ = config;
  dt_s_ = dt;
  timeout_ticks_ = static_cast<uint32_t>(config.command_timeout_s * config.loop_rate_hz + 0.5f);
  disable_ticks_ = timeout_ticks_ + static_cast<uint32_t>(config.damping_timeout_s * config.loop_rate_hz + 0.5f);
  // Start as if the last command were long ago: disabled until one arrives.
  ticks_since_command_ = disable_ticks_;
  mode_ = hal::JointMode::kDisabled;
  sequence_.Reset();
  configured_ = true;
  return ConfigError::kNone;
}

void JointBoard::OnCommandFrame(const hal::CanFrame& frame) {
  hal::JointCommand decoded;
  uint8_t counter = 0;
  protocol::DecodeResult result = protocol::DecodeJointCommand(frame, config_.command_id, decoded, counter);
  if (result == protocol::DecodeResult::kOk &&
      (decoded.position_rad < config_.position_min_rad || decoded.position_rad > config_.position_max_rad ||
       decoded.velocity_rad_per_s > config_.velocity_limit_rad_per_s ||
       decoded.velocity_rad_per_s < -config_.velocity_limit_rad_per_s)) {
    // Inside the protocol's range but outside this joint's: refused as well.
    result = protocol::DecodeResult::kOutOfRange;
    ++counters_.out_of_limit_commands;
  }
  // The sequence is checked last, so a corrupt frame cannot move it.
  if (result == protocol::DecodeResult::kOk) result = sequence_.Check(counter);
  counters_.rejected.Count(result);
  if (result != protocol::DecodeResult::kOk) {
    fault_bits_ |= hal::kFaultBadFrame;
    return;
  }
  ++counters_.accepted_commands;
  command_ = decoded;
  new_command_ = true;
  reply_due_ = true;
}

void JointBoard::EnterMode(hal::JointMode mode, float spring_torque_Nm) {
  if (mode != mode_) force_loop_.Reset(spring_torque_Nm);
  mode_ = mode;
}

float JointBoard::ComputeDesiredTorque(const hal::JointSensorSample& sample) const {
  const float q = sample.joint_position_rad;
  const float qd = sample.joint_velocity_rad_per_s;
  switch (mode_) {
    case hal::JointMode::kDisabled:
      return 0.0f;
    case hal::JointMode::kDamping:
      return -config_.safe_damping_Nms_per_rad * qd;
    case hal::JointMode::kTorque:
      return command_.feedforward_torque_Nm;
    case hal::JointMode::kImpedance:
      break;
  }
  const control::ImpedanceSetpoint<float> setpoint{command_.position_rad, command_.velocity_rad_per_s,
                                                   command_.feedforward_torque_Nm, command_.stiffness_Nm_per_rad,
                                                   command_.damping_Nms_per_rad};
  switch (config_.variant) {
    case ImpedanceVariant::kFengPd:
      return control::ImpedanceTorque(setpoint, q, qd);
    case ImpedanceVariant::kHopkinsOuterDamping: {
      // tau_a: feed-forward plus stiffness about the setpoint (kp = 0 is Hopkins' own case).
      const float tau_a = command_.feedforward_torque_Nm + command_.stiffness_Nm_per_rad * (command_.position_rad - q);
      // The force loop works on the joint torque J_l f_a, so scale back.
      return config_.mechanism_jacobian *
             control::HopkinsOuterLoopDampingForce(tau_a, command_.damping_Nms_per_rad, config_.hopkins_gamma,
                                                   command_.velocity_rad_per_s, qd, config_.mechanism_jacobian);
    }
    case ImpedanceVariant::kHopkinsInnerDamping: {
      const float tau_a = command_.feedforward_torque_Nm + command_.stiffness_Nm_per_rad * (command_.position_rad - q);
      const float actuator_velocity = config_.mechanism_jacobian * sample.motor_velocity_rad_per_s;
      return config_.mechanism_jacobian *
             control::HopkinsInnerLoopDampingForce(tau_a, command_.damping_Nms_per_rad, config_.hopkins_gamma,
                                                   command_.velocity_rad_per_s, actuator_velocity,
                                                   config_.mechanism_jacobian);
    }
  }
  return 0.0f;
}

hal::ActuatorCommand JointBoard::Tick(const hal::JointSensorSample& sample, hal::CanFrame& state_frame,
                                      bool& state_due) {
  state_due = false;
  hal::ActuatorCommand output{0.0f, false};
  if (!configured_) return output;
  ++counters_.ticks;
  const bool sensors_ok = sample.valid && SampleIsFinite(sample);
  const float spring_torque = sensors_ok ? config_.nominal.spring_stiffness * sample.spring_deflection_rad : 0.0f;

  // Supervisor: which mode this tick runs in.
  if (new_command_) {
    new_command_ = false;
    ticks_since_command_ = 0;
    fault_bits_ &= static_cast<uint8_t>(~hal::kFaultCommandTimeout);
  } else if (ticks_since_command_ < disable_ticks_) {
    ++ticks_since_command_;
    if (ticks_since_command_ == timeout_ticks_) ++counters_.timeouts;
  }
  hal::JointMode target = command_.mode;
  if (ticks_since_command_ >= disable_ticks_) {
    target = hal::JointMode::kDisabled;
    fault_bits_ |= hal::kFaultCommandTimeout;
  } else if (ticks_since_command_ >= timeout_ticks_) {
    target = hal::JointMode::kDamping;
    fault_bits_ |= hal::kFaultCommandTimeout;
  }
  if (!sensors_ok) {
    target = hal::JointMode::kDisabled;
    fault_bits_ |= hal::kFaultSensor;
    ++counters_.non_finite_events;
  } else {
    const float q = sample.joint_position_rad;
    const float qd = sample.joint_velocity_rad_per_s;
    const bool position_bad = q < config_.position_min_rad || q > config_.position_max_rad;
    const bool velocity_bad = qd > config_.velocity_limit_rad_per_s || qd < -config_.velocity_limit_rad_per_s;
    if (position_bad) fault_bits_ |= hal::kFaultPositionLimit;
    if (velocity_bad) fault_bits_ |= hal::kFaultVelocityLimit;
    if ((position_bad || velocity_bad) && target != hal::JointMode::kDisabled) target = hal::JointMode::kDamping;
    if (sample.temperature_C > config_.temperature_limit_C) {
      fault_bits_ |= hal::kFaultOverTemperature;
      target = hal::JointMode::kDisabled;
    }
  }
  EnterMode(target, spring_torque);

  if (mode_ != hal::JointMode::kDisabled) {
    float desired = ComputeDesiredTorque(sample);
    if (desired > config_.torque_limit_Nm || desired < -config_.torque_limit_Nm) {
      fault_bits_ |= hal::kFaultTorqueLimit;
      desired = Clamp(desired, config_.torque_limit_Nm);
    }
    const float motor_torque = force_loop_.Step(desired, spring_torque);
    if (Finite(desired) && Finite(motor_torque)) {
      desired_torque_Nm_ = desired;
      output = hal::ActuatorCommand{motor_torque, true};
    } else {
      // The last line before the output stage: nothing non-finite passes.
      fault_bits_ |= hal::kFaultNonFinite;
      ++counters_.non_finite_events;
      desired_torque_Nm_ = 0.0f;
      force_loop_.Reset(0.0f);
    }
  } else {
    desired_torque_Nm_ = 0.0f;
  }

  if (reply_due_) {
    reply_due_ = false;
    hal::JointState state;
    state.mode = mode_;
    state.position_rad = sensors_ok ? sample.joint_position_rad : 0.0f;
    state.velocity_rad_per_s = sensors_ok ? sample.joint_velocity_rad_per_s : 0.0f;
    state.torque_Nm = spring_torque;
    state.spring_deflection_rad = sensors_ok ? sample.spring_deflection_rad : 0.0f;
    state.temperature_C = sensors_ok ? sample.temperature_C : 0.0f;
    state.fault_bits = fault_bits_;
    // Values beyond the frame's range are clamped by the encoder, and the
    // finite checks above leave nothing it would refuse.
    (void)protocol::EncodeJointState(state, state_counter_, config_.state_id, state_frame);
    state_counter_ = static_cast<uint8_t>((state_counter_ + 1u) & 0x0Fu);
    state_due = true;
    // Latched faults are reported once, then cleared; conditions that persist
    // set them again on the next tick.
    fault_bits_ = hal::kFaultNone;
  }
  return output;
}

}  // namespace wbc::firmware
