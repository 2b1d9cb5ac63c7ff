#include "firmware/protocol/joint_codec.hpp"

#include "firmware/protocol/crc8.hpp"

namespace wbc::protocol {

namespace {

constexpr uint8_t kCounterMask = 0x0Fu;

// Both native frames start with counter and mode and end with the CRC byte;
// the tables say where, these helpers only apply them.
template <unsigned N>
EncodeStatus EncodeValues(const FieldSpec (&fields)[N], const float (&values)[N], uint8_t* data) {
  EncodeStatus worst = EncodeStatus::kOk;
  uint32_t raw[N];
#pragma GCC unroll 16
  for (unsigned i = 0; i < N; ++i) {
    const EncodeStatus status = EncodeField(fields[i], nullptr, values[i], raw[i]);
    if (status == EncodeStatus::kNonFinite) return status;
    if (status == EncodeStatus::kClamped) worst = status;
  }
  PackFields(fields, N, raw, data);
  return worst;
}

template <unsigned N>
bool DecodeValues(const FieldSpec (&fields)[N], const uint8_t* data, float (&values)[N]) {
  bool in_range = true;
  uint32_t raws[N];
  UnpackFields(fields, N, data, raws);
#pragma GCC unroll 16
  for (unsigned i = 0; i < N; ++i) {
    const uint32_t raw = raws[i];
    if (fields[i].kind == FieldKind::kRaw) {
      values[i] = static_cast<float>(raw);
      in_range = in_range && values[i] <= fields[i].max;
    } else {
      in_range = DecodeField(fields[i], nullptr, raw, values[i]) && in_range;
    }
  }
  return in_range;
}

void PrepareNativeFrame(uint32_t can_id, hal::CanFrame& frame) {
  SetFdFrameHeader(can_id, kNativeFrameBytes, frame);
  // Only the payload is sent; PackFields writes every byte of it.
}

DecodeResult CheckNativeFrame(const hal::CanFrame& frame, uint32_t expected_id) {
  if (frame.id != expected_id) return DecodeResult::kWrongId;
  if (!frame.fd || frame.extended_id || frame.remote) return DecodeResult::kWrongFormat;
  if (frame.length != kNativeFrameBytes) return DecodeResult::kWrongLength;
  if (NativeFrameCrc(frame) != frame.data[kNativeFrameBytes - 1]) return DecodeResult::kBadChecksum;
  return DecodeResult::kOk;
}

}  // namespace

uint8_t IdentifiedFrameCrc(const hal::CanFrame& frame, uint8_t payload_bytes) {
  const uint32_t tagged_id = frame.id | (frame.extended_id ? 0x80000000u : 0u);
  const uint8_t id_bytes[4] = {static_cast<uint8_t>(tagged_id >> 24), static_cast<uint8_t>(tagged_id >> 16),
                               static_cast<uint8_t>(tagged_id >> 8), static_cast<uint8_t>(tagged_id)};
  uint8_t crc = Crc8Update(kCrc8Init, id_bytes, sizeof id_bytes);
  crc = Crc8Update(crc, frame.data, payload_bytes);
  return Crc8Finish(crc);
}

void SetFdFrameHeader(uint32_t can_id, uint8_t length, hal::CanFrame& frame) {
  frame.id = can_id;
  frame.extended_id = false;
  frame.fd = true;
  frame.bit_rate_switch = true;
  frame.error_state_indicator = false;
  frame.remote = false;
  frame.length = length;
}

uint8_t NativeFrameCrc(const hal::CanFrame& frame) { return IdentifiedFrameCrc(frame, kNativeFrameBytes - 1u); }

EncodeStatus EncodeJointCommand(const hal::JointCommand& command, uint8_t counter, uint32_t can_id,
                                hal::CanFrame& frame) {
  PrepareNativeFrame(can_id, frame);
  const float values[kCommandFieldCount] = {
      static_cast<float>(counter & kCounterMask), static_cast<float>(static_cast<uint8_t>(command.mode)),
      command.position_rad, command.velocity_rad_per_s, command.feedforward_torque_Nm,
      command.stiffness_Nm_per_rad, command.damping_Nms_per_rad, 0.0f};
  const EncodeStatus status = EncodeValues(kCommandFields, values, frame.data);
  frame.data[kNativeFrameBytes - 1] = NativeFrameCrc(frame);
  return status;
}

EncodeStatus EncodeJointState(const hal::JointState& state, uint8_t counter, uint32_t can_id,
                              hal::CanFrame& frame) {
  PrepareNativeFrame(can_id, frame);
  const float values[kStateFieldCount] = {
      static_cast<float>(counter & kCounterMask), static_cast<float>(static_cast<uint8_t>(state.mode)),
      state.position_rad, state.velocity_rad_per_s, state.torque_Nm, state.spring_deflection_rad,
      state.temperature_C, static_cast<float>(state.fault_bits), 0.0f};
  const EncodeStatus status = EncodeValues(kStateFields, values, frame.data);
  frame.data[kNativeFrameBytes - 1] = NativeFrameCrc(frame);
  return status;
}

DecodeResult DecodeJointCommand(const hal::CanFrame& frame, uint32_t expected_id,
                                hal::JointCommand& command, uint8_t& counter) {
  const DecodeResult check = CheckNativeFrame(frame, expected_id);
  if (check != DecodeResult::kOk) return check;
  float values[kCommandFieldCount];
  if (!DecodeValues(kCommandFields, frame.data, values)) return DecodeResult::kOutOfRange;
  counter = static_cast<uint8_t>(values[kCmdCounter]);
  command.mode = static_cast<hal::JointMode>(static_cast<uint8_t>(values[kCmdMode]));
  command.position_rad = values[kCmdPosition];
  command.velocity_rad_per_s = values[kCmdVelocity];
  command.feedforward_torque_Nm = values[kCmdFeedforwardTorque];
  command.stiffness_Nm_per_rad = values[kCmdStiffness];
  command.damping_Nms_per_rad = values[kCmdDamping];
  return DecodeResult::kOk;
}

DecodeResult DecodeJointState(const hal::CanFrame& frame, uint32_t expected_id, hal::JointState& state,
                              uint8_t& counter) {
  const DecodeResult check = CheckNativeFrame(frame, expected_id);
  if (check != DecodeResult::kOk) return check;
  float values[kStateFieldCount];
  if (!DecodeValues(kStateFields, frame.data, values)) return DecodeResult::kOutOfRange;
  counter = static_cast<uint8_t>(values[kStCounter]);
  state.mode = static_cast<hal::JointMode>(static_cast<uint8_t>(values[kStMode]));
  state.position_rad = values[kStPosition];
  state.velocity_rad_per_s = values[kStVelocity];
  state.torque_Nm = values[kStTorque];
  state.spring_deflection_rad = values[kStSpringDeflection];
  state.temperature_C = values[kStTemperature];
  state.fault_bits = static_cast<uint8_t>(values[kStFaultBits]);
  return DecodeResult::kOk;
}

DecodeResult SequenceChecker::Check(uint8_t counter) {
  counter &= kCounterMask;
  if (!started_) {
    started_ = true;
    last_ = counter;
    return DecodeResult::kOk;
  }
  const uint8_t delta = static_cast<uint8_t>((counter - last_) & kCounterMask);
  if (delta == 0) return DecodeResult::kRepeatedCounter;
  if (delta <= max_jump_ || (have_candidate_ && counter == ((candidate_ + 1u) & kCounterMask))) {
    // In step with the last accepted frame, or the second of two consecutive
    // frames after a jump: a restarted sender is followed again.
    last_ = counter;
    have_candidate_ = false;
    return DecodeResult::kOk;
  }
  candidate_ = counter;
  have_candidate_ = true;
  return DecodeResult::kCounterJump;
}

}  // namespace wbc::protocol
