#pragma once
// Wire format of one human motion sample (docs/teleoperation.md, "Message
// format"): a fixed 472-byte datagram, little-endian, float32 payload,
// authenticated by HMAC-SHA256 over everything before the tag.
//
//   off  size  field
//     0     4  magic "WBTM"
//     4     2  version (1)
//     6     2  flags (0; reserved)
//     8     8  sequence number (u64, +1 per message; replay protection)
//    16     8  sender sample time, microseconds (u64)
//    24   352  22 joint quaternions (w x y z), HumanJoint order
//   376    16  pelvis orientation in W (w x y z)
//   392    12  pelvis position in W (m)
//   404    12  left foot position in W (m)
//   416    12  right foot position in W (m)
//   428    12  CoM position in W (m)
//   440    32  HMAC-SHA256(key, bytes 0..439)
//
// Encode/Decode only translate; TeleopChannel (channel.hpp) authenticates,
// validates and rate-limits.
#include <array>
#include <cstddef>
#include <cstdint>

#include "control/teleop/human_skeleton.hpp"
#include "control/teleop/sha256.hpp"

namespace wbc::teleop {

inline constexpr std::size_t kMessageBodyBytes = 440;
inline constexpr std::size_t kMessageBytes = kMessageBodyBytes + 32;
inline constexpr uint16_t kMessageVersion = 1;
using MessageBuffer = std::array<uint8_t, kMessageBytes>;

struct MessageHeader {
  uint16_t version = 0;
  uint16_t flags = 0;
  uint64_t sequence = 0;
  uint64_t time_us = 0;
};

/// Writes the message and its tag. The frame's time_s goes out in whole microseconds.
void EncodeMessage(const HumanMotionFrame& frame, uint64_t sequence, const HmacSha256& mac, MessageBuffer& out);

/// True when the magic matches; fills the header (no other check).
bool DecodeHeader(const uint8_t* bytes, std::size_t size, MessageHeader& header);
/// The payload as sent (quaternions not normalised; NaN passes through).
void DecodePayload(const uint8_t* bytes, HumanMotionFrame& frame);
/// Recomputes the tag over the body and compares it in constant time.
bool TagValid(const uint8_t* bytes, std::size_t size, const HmacSha256& mac);

}  // namespace wbc::teleop
