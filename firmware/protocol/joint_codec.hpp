#pragma once
// Native joint frames (layout in joint_protocol_table.hpp): encode a command
// or a state into a CAN FD frame with counter and CRC, decode and validate
// one, and the receiver-side sequence check (stale and replayed frames).
#include <cstdint>

#include "firmware/protocol/joint_protocol_table.hpp"
#include "hal/can_frame.hpp"
#include "hal/joint_types.hpp"

namespace wbc::protocol {

/// Why a frame was refused (or kOk). Each has its own counter on the receiver.
enum class DecodeResult : uint8_t {
  kOk,
  kWrongId,          ///< not the identifier this receiver expects (foreign frame)
  kWrongFormat,      ///< not FD, extended id, remote, or wrong BRS setting
  kWrongLength,
  kBadChecksum,
  kOutOfRange,       ///< a field outside its [min, max] or an unknown mode
  kRepeatedCounter,  ///< same counter as the last accepted frame (replay or duplicate)
  kCounterJump,      ///< counter skipped more than the allowed frames (stale or replayed)
};
inline constexpr uint8_t kDecodeResultCount = 8;

/// The CRC of a native frame: identifier (4 bytes, big-endian, bit 31 set for
/// extended ids) then the payload up to the CRC byte.
uint8_t NativeFrameCrc(const hal::CanFrame& frame);
/// CRC-8/SAE-J1850 over the 4-byte identifier (bit 31 set for an extended
/// one) and the first `payload_bytes` of the payload: the check byte of
/// every frame format on the buses (joint frames here, sensor_codec.hpp).
uint8_t IdentifiedFrameCrc(const hal::CanFrame& frame, uint8_t payload_bytes);
/// The header every frame on the buses has: standard id, CAN FD with bit rate
/// switch, `length` payload bytes (the payload itself is left as it is).
void SetFdFrameHeader(uint32_t can_id, uint8_t length, hal::CanFrame& frame);

/// Fills `frame` (id, FD + BRS, 12 bytes) from `command`. Values outside the
/// table's ranges are clamped (returns kClamped); a non-finite value refuses
/// the whole frame (kNonFinite) and leaves `frame` unusable.
EncodeStatus EncodeJointCommand(const hal::JointCommand& command, uint8_t counter, uint32_t can_id,
                                hal::CanFrame& frame);
EncodeStatus EncodeJointState(const hal::JointState& state, uint8_t counter, uint32_t can_id,
                              hal::CanFrame& frame);

/// Structural and content checks (identifier, format, length, CRC, ranges);
/// the sequence check is SequenceChecker's. On kOk, `command` and `counter`
/// are set; otherwise they are untouched.
DecodeResult DecodeJointCommand(const hal::CanFrame& frame, uint32_t expected_id,
                                hal::JointCommand& command, uint8_t& counter);
DecodeResult DecodeJointState(const hal::CanFrame& frame, uint32_t expected_id,
                              hal::JointState& state, uint8_t& counter);

/// Receiver side of the 4-bit counter: a frame is fresh when its counter is
/// 1..max_jump ahead of the last accepted one (a few lost frames are fine).
/// Equal → repeated; further ahead (or behind) → stale or replayed, refused,
/// and the last accepted counter is kept, so the genuine stream goes on being
/// accepted. Two consecutive out-of-step counters re-synchronise (a restarted
/// sender is followed after one lost frame), which one replayed frame cannot do.
class SequenceChecker {
 public:
  explicit SequenceChecker(uint8_t max_jump = 3) : max_jump_(max_jump) {}
  DecodeResult Check(uint8_t counter);
  void Reset() { started_ = false, have_candidate_ = false; }

 private:
  uint8_t max_jump_;
  uint8_t last_ = 0;
  uint8_t candidate_ = 0;
  bool started_ = false;
  bool have_candidate_ = false;
};

/// Rejection counters, indexed by DecodeResult.
struct RejectCounters {
  uint32_t by_reason[kDecodeResultCount] = {};
  void Count(DecodeResult result) { ++by_reason[static_cast<uint8_t>(result)]; }
  uint32_t Rejected() const {
    uint32_t total = 0;
    for (uint8_t i = 1; i < kDecodeResultCount; ++i) total += by_reason[i];
    return total;
  }
  uint32_t operator[](DecodeResult result) const { return by_reason[static_cast<uint8_t>(result)]; }
};

}  // namespace wbc::protocol
