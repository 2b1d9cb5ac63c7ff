#pragma once
// THE specification of the joint protocol: every frame's layout, scale and
// valid range, in one table. Encoders and decoders (joint_codec.cpp,
// mit_codec.cpp) only ever read these rows; the README's protocol table
// (docs/readme-hal.md) is this file in prose.
//
// Native frames are CAN FD, 12-byte payload, bit-rate switch on. Every native
// frame carries a 4-bit sequence counter and an 8-bit CRC (CRC-8/SAE-J1850
// over the 4-byte identifier and the payload before the CRC), the end-to-end
// protection of AUTOSAR E2E profile 1: the identifier in the CRC makes a frame
// that reached the wrong joint fail its check even if the filter let it in.
//
// "MIT mode" frames are the de-facto 8-byte impedance frame of off-the-shelf
// actuators (classic CAN, big-endian, fields mapped over per-joint ranges) and
// its 6-byte reply; they have neither counter nor CRC (the format has no room).
#include <cstdint>

#include "firmware/protocol/bit_field.hpp"

namespace wbc::protocol {

inline constexpr uint8_t kNativeFrameBytes = 12;
inline constexpr uint8_t kMitCommandBytes = 8;
inline constexpr uint8_t kMitReplyBytes = 6;

// Field order of each frame; the enums index the tables below.
enum CommandField : uint8_t {
  kCmdCounter, kCmdMode, kCmdPosition, kCmdVelocity, kCmdFeedforwardTorque, kCmdStiffness,
  kCmdDamping, kCmdChecksum, kCommandFieldCount
};
enum StateField : uint8_t {
  kStCounter, kStMode, kStPosition, kStVelocity, kStTorque, kStSpringDeflection,
  kStTemperature, kStFaultBits, kStChecksum, kStateFieldCount
};
enum MitCommandField : uint8_t {
  kMitPosition, kMitVelocity, kMitKp, kMitKd, kMitTorque, kMitCommandFieldCount
};
enum MitReplyField : uint8_t {
  kMitReplyId, kMitReplyPosition, kMitReplyVelocity, kMitReplyTorque, kMitReplyFieldCount
};
/// Range slots of the MIT fields (MitRanges in mit_codec.hpp holds one range per slot).
enum MitRangeSlot : uint8_t { kSlotPosition, kSlotVelocity, kSlotKp, kSlotKd, kSlotTorque, kMitSlotCount };

// clang-format off
//  name                 bit  width signed kind                   scale     offset  min       max      slot
inline constexpr FieldSpec kCommandFields[kCommandFieldCount] = {
  {"counter",             0,   4, false, FieldKind::kRaw,        1.0f,     0.0f,   0.0f,     15.0f,    0},
  {"mode",                4,   4, false, FieldKind::kRaw,        1.0f,     0.0f,   0.0f,     3.0f,     0},
  {"position_rad",        8,  16, true,  FieldKind::kLinear,     1e-4f,    0.0f,  -3.2f,     3.2f,     0},
  {"velocity_rad_per_s", 24,  16, true,  FieldKind::kLinear,     1e-3f,    0.0f,  -30.0f,    30.0f,    0},
  {"ff_torque_Nm",       40,  16, true,  FieldKind::kLinear,     1e-2f,    0.0f,  -300.0f,   300.0f,   0},
  {"stiffness_Nm_per_rad",56, 16, false, FieldKind::kLinear,     1e-1f,    0.0f,   0.0f,     5000.0f,  0},
  {"damping_Nms_per_rad",72,  16, false, FieldKind::kLinear,     1e-2f,    0.0f,   0.0f,     500.0f,   0},
  {"crc8",               88,   8, false, FieldKind::kRaw,        1.0f,     0.0f,   0.0f,     255.0f,   0},
};
inline constexpr FieldSpec kStateFields[kStateFieldCount] = {
  {"counter",             0,   4, false, FieldKind::kRaw,        1.0f,     0.0f,   0.0f,     15.0f,    0},
  {"mode",                4,   4, false, FieldKind::kRaw,        1.0f,     0.0f,   0.0f,     3.0f,     0},
  {"position_rad",        8,  16, true,  FieldKind::kLinear,     1e-4f,    0.0f,  -3.2f,     3.2f,     0},
  {"velocity_rad_per_s", 24,  16, true,  FieldKind::kLinear,     1e-3f,    0.0f,  -30.0f,    30.0f,    0},
  {"torque_Nm",          40,  16, true,  FieldKind::kLinear,     1e-2f,    0.0f,  -300.0f,   300.0f,   0},
  {"spring_deflection_rad",56,16, true,  FieldKind::kLinear,     1e-5f,    0.0f,  -0.3f,     0.3f,     0},
  {"temperature_C",      72,   8, false, FieldKind::kLinear,     1.0f,   -40.0f,  -40.0f,    200.0f,   0},
  {"fault_bits",         80,   8, false, FieldKind::kRaw,        1.0f,     0.0f,   0.0f,     255.0f,   0},
  {"crc8",               88,   8, false, FieldKind::kRaw,        1.0f,     0.0f,   0.0f,     255.0f,   0},
};
// MIT mode command: p[15:0] v[11:0] kp[11:0] kd[11:0] t[11:0], MSB first.
inline constexpr FieldSpec kMitCommandFields[kMitCommandFieldCount] = {
  {"position_rad",        0,  16, false, FieldKind::kRangeMapped, 0.0f,    0.0f,   0.0f,     0.0f,     kSlotPosition},
  {"velocity_rad_per_s", 16,  12, false, FieldKind::kRangeMapped, 0.0f,    0.0f,   0.0f,     0.0f,     kSlotVelocity},
  {"kp_Nm_per_rad",      28,  12, false, FieldKind::kRangeMapped, 0.0f,    0.0f,   0.0f,     0.0f,     kSlotKp},
  {"kd_Nms_per_rad",     40,  12, false, FieldKind::kRangeMapped, 0.0f,    0.0f,   0.0f,     0.0f,     kSlotKd},
  {"torque_Nm",          52,  12, false, FieldKind::kRangeMapped, 0.0f,    0.0f,   0.0f,     0.0f,     kSlotTorque},
};
// MIT mode reply: id[7:0] p[15:0] v[11:0] t[11:0], MSB first.
inline constexpr FieldSpec kMitReplyFields[kMitReplyFieldCount] = {
  {"motor_id",            0,   8, false, FieldKind::kRaw,        1.0f,     0.0f,   0.0f,     255.0f,   0},
  {"position_rad",        8,  16, false, FieldKind::kRangeMapped, 0.0f,    0.0f,   0.0f,     0.0f,     kSlotPosition},
  {"velocity_rad_per_s", 24,  12, false, FieldKind::kRangeMapped, 0.0f,    0.0f,   0.0f,     0.0f,     kSlotVelocity},
  {"torque_Nm",          36,  12, false, FieldKind::kRangeMapped, 0.0f,    0.0f,   0.0f,     0.0f,     kSlotTorque},
};
// clang-format on

static_assert(FieldsAreConsistent(kCommandFields, kCommandFieldCount, kNativeFrameBytes));
static_assert(FieldsAreConsistent(kStateFields, kStateFieldCount, kNativeFrameBytes));
static_assert(FieldsAreConsistent(kMitCommandFields, kMitCommandFieldCount, kMitCommandBytes));
static_assert(FieldsAreConsistent(kMitReplyFields, kMitReplyFieldCount, kMitReplyBytes));
// The checksum is the last byte, so it covers everything before it.
static_assert(kCommandFields[kCmdChecksum].bit_offset == (kNativeFrameBytes - 1) * 8);
static_assert(kStateFields[kStChecksum].bit_offset == (kNativeFrameBytes - 1) * 8);

}  // namespace wbc::protocol
