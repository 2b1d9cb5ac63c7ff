#pragma once
// "MIT mode" compatibility: the 8-byte impedance command and 6-byte reply of
// off-the-shelf actuators (layout in joint_protocol_table.hpp). Each joint
// has its own ranges (from the robot configuration); values are clamped to
// them before encoding, as the actuators themselves would saturate.
#include <cstdint>

#include "firmware/protocol/joint_protocol_table.hpp"
#include "hal/can_frame.hpp"
#include "hal/joint_types.hpp"

namespace wbc::protocol {

struct MitRanges {
  ValueRange slot[kMitSlotCount] = {
      {-12.5f, 12.5f}, {-65.0f, 65.0f}, {0.0f, 500.0f}, {0.0f, 5.0f}, {-18.0f, 18.0f}};
};

struct MitCommand {
  float position_rad = 0.0f;
  float velocity_rad_per_s = 0.0f;
  float kp_Nm_per_rad = 0.0f;
  float kd_Nms_per_rad = 0.0f;
  float torque_Nm = 0.0f;
};

struct MitReply {
  uint8_t motor_id = 0;
  float position_rad = 0.0f;
  float velocity_rad_per_s = 0.0f;
  float torque_Nm = 0.0f;
};

/// The special 8-byte frames of the same firmware family.
inline constexpr uint8_t kMitEnterMotorMode[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFC};
inline constexpr uint8_t kMitExitMotorMode[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFD};
inline constexpr uint8_t kMitSetZero[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFE};

/// Classic 8-byte frame; kClamped when any value was saturated to its range,
/// kNonFinite (frame unusable) when any value is NaN or infinite.
EncodeStatus EncodeMitCommand(const MitCommand& command, const MitRanges& ranges, uint32_t can_id,
                              hal::CanFrame& frame);
bool DecodeMitCommand(const hal::CanFrame& frame, const MitRanges& ranges, MitCommand& command);
EncodeStatus EncodeMitReply(const MitReply& reply, const MitRanges& ranges, uint32_t can_id,
                            hal::CanFrame& frame);
/// False for a frame of the wrong length or format.
bool DecodeMitReply(const hal::CanFrame& frame, const MitRanges& ranges, MitReply& reply);

/// The MIT command for a native joint command (impedance about a setpoint).
MitCommand MitFromJointCommand(const hal::JointCommand& command);

}  // namespace wbc::protocol
