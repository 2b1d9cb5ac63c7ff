#pragma once
// One CAN or CAN FD frame as every layer above the drivers sees it: plain data,
// fixed size (64-byte payload), no heap. The layout follows Linux's struct
// canfd_frame closely enough that the SocketCAN driver converts field by field.
#include <cstdint>

namespace wbc::hal {

/// Largest payload of a CAN FD frame (ISO 11898-1:2015).
inline constexpr uint8_t kCanFdMaxPayload = 64;
/// Largest payload of a classic CAN frame.
inline constexpr uint8_t kCanClassicMaxPayload = 8;
/// Identifier masks: 11-bit base format, 29-bit extended format.
inline constexpr uint32_t kCanStandardIdMask = 0x7FFu;
inline constexpr uint32_t kCanExtendedIdMask = 0x1FFFFFFFu;

struct CanFrame {
  uint32_t id = 0;            ///< 11- or 29-bit identifier (no flag bits)
  bool extended_id = false;   ///< 29-bit identifier
  bool fd = false;            ///< CAN FD frame (FDF bit)
  bool bit_rate_switch = false;  ///< FD only: data phase at the data bit rate (BRS)
  bool error_state_indicator = false;  ///< FD only: sender is error passive (ESI)
  bool remote = false;        ///< classic only: remote transmission request
  uint8_t length = 0;         ///< payload bytes: 0..8 classic; 0..8,12,16,20,24,32,48,64 FD
  uint8_t data[kCanFdMaxPayload] = {};
  uint64_t timestamp_ns = 0;  ///< receive (or transmit-complete) time, monotonic clock
};

/// The data length code for a payload length (the smallest DLC that holds it);
/// FD lengths between the steps (e.g. 9..12) round up to the next valid size.
constexpr uint8_t DlcFromLength(uint8_t length) {
  if (length <= 8) return length;
  if (length <= 12) return 9;
  if (length <= 16) return 10;
  if (length <= 20) return 11;
  if (length <= 24) return 12;
  if (length <= 32) return 13;
  if (length <= 48) return 14;
  return 15;
}

/// Payload bytes a DLC stands for in an FD frame (classic frames cap at 8).
constexpr uint8_t LengthFromDlc(uint8_t dlc, bool fd) {
  constexpr uint8_t kFd[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  const uint8_t code = static_cast<uint8_t>(dlc & 0xFu);
  if (!fd) return code > 8 ? uint8_t{8} : code;
  return kFd[code];
}

/// True when `length` is a payload size the frame type can carry exactly.
constexpr bool IsValidLength(uint8_t length, bool fd) {
  if (!fd) return length <= kCanClassicMaxPayload;
  return length <= kCanFdMaxPayload && LengthFromDlc(DlcFromLength(length), true) == length;
}

/// Structural validity: identifier fits its format, length fits the type,
/// FD-only flags only on FD frames, no remote FD frames.
constexpr bool IsWellFormed(const CanFrame& frame) {
  const uint32_t mask = frame.extended_id ? kCanExtendedIdMask : kCanStandardIdMask;
  if ((frame.id & ~mask) != 0) return false;
  if (!IsValidLength(frame.length, frame.fd)) return false;
  if (!frame.fd && (frame.bit_rate_switch || frame.error_state_indicator)) return false;
  if (frame.fd && frame.remote) return false;
  return true;
}

}  // namespace wbc::hal
