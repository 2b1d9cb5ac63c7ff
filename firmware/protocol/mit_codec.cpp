#include "firmware/protocol/mit_codec.hpp"

namespace wbc::protocol {

namespace {

void PrepareClassicFrame(uint32_t can_id, uint8_t length, hal::CanFrame& frame) {
  frame = hal::CanFrame{};
  frame.id = can_id;
  frame.length = length;
}

template <unsigned N>
EncodeStatus EncodeMapped(const FieldSpec (&fields)[N], const MitRanges& ranges, const float (&values)[N],
                          uint8_t* data) {
  EncodeStatus worst = EncodeStatus::kOk;
  uint32_t raw[N];
#pragma GCC unroll 16
  for (unsigned i = 0; i < N; ++i) {
    const EncodeStatus status = EncodeField(fields[i], ranges.slot, values[i], raw[i]);
    if (status == EncodeStatus::kNonFinite) return status;
    if (status == EncodeStatus::kClamped) worst = status;
  }
  PackFields(fields, N, raw, data);
  return worst;
}

template <unsigned N>
void DecodeMapped(const FieldSpec (&fields)[N], const MitRanges& ranges, const uint8_t* data, float (&values)[N]) {
  uint32_t raw[N];
  UnpackFields(fields, N, data, raw);
  for (unsigned i = 0; i < N; ++i) (void)DecodeField(fields[i], ranges.slot, raw[i], values[i]);
}

bool IsClassic(const hal::CanFrame& frame, uint8_t length) {
  return !frame.fd && !frame.remote && !frame.extended_id && frame.length == length;
}

}  // namespace

EncodeStatus EncodeMitCommand(const MitCommand& command, const MitRanges& ranges, uint32_t can_id,
                              hal::CanFrame& frame) {
  PrepareClassicFrame(can_id, kMitCommandBytes, frame);
  const float values[kMitCommandFieldCount] = {command.position_rad, command.velocity_rad_per_s,
                                               command.kp_Nm_per_rad, command.kd_Nms_per_rad, command.torque_Nm};
  return EncodeMapped(kMitCommandFields, ranges, values, frame.data);
}

bool DecodeMitCommand(const hal::CanFrame& frame, const MitRanges& ranges, MitCommand& command) {
  if (!IsClassic(frame, kMitCommandBytes)) return false;
  float values[kMitCommandFieldCount];
  DecodeMapped(kMitCommandFields, ranges, frame.data, values);
  command = MitCommand{values[kMitPosition], values[kMitVelocity], values[kMitKp], values[kMitKd],
                       values[kMitTorque]};
  return true;
}

EncodeStatus EncodeMitReply(const MitReply& reply, const MitRanges& ranges, uint32_t can_id,
                            hal::CanFrame& frame) {
  PrepareClassicFrame(can_id, kMitReplyBytes, frame);
  const float values[kMitReplyFieldCount] = {static_cast<float>(reply.motor_id), reply.position_rad,
                                             reply.velocity_rad_per_s, reply.torque_Nm};
  return EncodeMapped(kMitReplyFields, ranges, values, frame.data);
}

bool DecodeMitReply(const hal::CanFrame& frame, const MitRanges& ranges, MitReply& reply) {
  if (!IsClassic(frame, kMitReplyBytes)) return false;
  float values[kMitReplyFieldCount];
  DecodeMapped(kMitReplyFields, ranges, frame.data, values);
  reply = MitReply{static_cast<uint8_t>(values[kMitReplyId]), values[kMitReplyPosition],
                   values[kMitReplyVelocity], values[kMitReplyTorque]};
  return true;
}

MitCommand MitFromJointCommand(const hal::JointCommand& command) {
  return MitCommand{command.position_rad, command.velocity_rad_per_s, command.stiffness_Nm_per_rad,
                    command.damping_Nms_per_rad, command.feedforward_torque_Nm};
}

}  // namespace wbc::protocol
