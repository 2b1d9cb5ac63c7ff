#pragma once
// The receiving end of the teleoperation stream: every datagram is checked
// in this order, and the first failed check drops it and counts it:
//
//   size (exactly kMessageBytes) -> header (magic, version) -> HMAC tag
//   (pre-shared key) -> replay (sequence seen before, or older than the
//   64-message window) -> out of order (sample time not after the last
//   accepted one: it would move the robot back in time) -> non-finite
//   (NaN/Inf anywhere) -> out of range (joint rotation beyond the human
//   joint's range, quaternion not unit, positions implausible) -> rate
//   (token bucket: a sender faster than max_rate_hz loses the excess).
//
// The tag is checked before the sequence so that a forged datagram cannot
// advance the replay window; the rate limit comes last so that only
// authentic, valid messages spend tokens.
//
// Stream stop: Update(now) marks the stream stale when no message was
// accepted for stale_timeout_s (counted once per outage); Fresh() is then
// false and the teleoperation pipeline holds its safe posture until a new
// message is accepted. No heap, no exceptions; Receive is O(message size).
#include <array>
#include <cstddef>
#include <cstdint>

#include "control/teleop/motion_message.hpp"

namespace wbc::teleop {

struct ChannelConfig {
  double max_rate_hz = 250.0;   ///< sustained accepted rate
  double burst = 5.0;           ///< token bucket depth (messages)
  double stale_timeout_s = 0.25;
  double max_quaternion_norm_error = 0.01;
  /// Largest rotation angle of each joint (rad), HumanJoint order: a little
  /// beyond the human range, so a glitching suit is refused, not followed.
  std::array<double, kNumHumanJoints> max_joint_rotation_rad = {
      0.8, 0.8, 0.8, 0.8, 1.6, 1.6,   // spine and neck
      0.6, 3.2, 2.8, 1.8,             // right clavicle, shoulder, elbow, wrist
      0.6, 3.2, 2.8, 1.8,             // left
      2.4, 2.8, 1.2, 1.2,             // right hip, knee, ankle, ball of foot
      2.4, 2.8, 1.2, 1.2};            // left
  double max_abs_position_m = 50.0;   ///< any W position, horizontally
  double min_pelvis_height_m = 0.2, max_pelvis_height_m = 2.5;
  double max_foot_from_pelvis_m = 1.6;
  double max_com_from_pelvis_m = 0.8;
};

enum class Verdict {
  kAccepted,
  kWrongSize,
  kBadHeader,
  kBadTag,
  kReplayed,
  kOutOfOrder,
  kNonFinite,
  kOutOfRange,
  kRateLimited,
};
const char* ToString(Verdict verdict);

struct ChannelCounters {
  uint64_t received = 0;
  uint64_t accepted = 0;
  uint64_t wrong_size = 0;
  uint64_t bad_header = 0;
  uint64_t bad_tag = 0;
  uint64_t replayed = 0;
  uint64_t out_of_order = 0;
  uint64_t non_finite = 0;
  uint64_t out_of_range = 0;
  uint64_t rate_limited = 0;
  uint64_t stream_timeouts = 0;  ///< outages: fresh -> stale transitions
  uint64_t Dropped() const {
    return wrong_size + bad_header + bad_tag + replayed + out_of_order + non_finite + out_of_range +
           rate_limited;
  }
};

/// The replay window: the highest sequence accepted and a bitmap of the 64 before it.
class ReplayWindow {
 public:
  /// True (and marks it) when `sequence` is new and inside the window.
  bool Accept(uint64_t sequence);

 private:
  bool any_ = false;
  uint64_t highest_ = 0;
  uint64_t seen_ = 0;  ///< bit k: highest_ - k was accepted
};

class TeleopChannel {
 public:
  TeleopChannel(const ChannelConfig& config, const uint8_t* key, std::size_t key_size);

  Verdict Receive(const uint8_t* bytes, std::size_t size, double now_s);
  /// Call every control tick: detects the stream stopping.
  void Update(double now_s);
  bool Fresh() const { return fresh_; }
  bool HasFrame() const { return has_frame_; }
  const HumanMotionFrame& Latest() const { return latest_; }
  uint64_t LatestSequence() const { return latest_sequence_; }
  const ChannelCounters& Counters() const { return counters_; }
  const ChannelConfig& Config() const { return config_; }

 private:
  Verdict Check(const uint8_t* bytes, std::size_t size, double now_s);
  bool Finite(const HumanMotionFrame& frame) const;
  bool InRange(const HumanMotionFrame& frame) const;

  ChannelConfig config_;
  HmacSha256 mac_;
  ReplayWindow window_;
  ChannelCounters counters_{};
  HumanMotionFrame candidate_{};
  HumanMotionFrame latest_{};
  uint64_t latest_sequence_ = 0;
  bool has_frame_ = false;
  bool fresh_ = false;
  double last_accept_s_ = 0.0;
  double tokens_ = 0.0;
  double tokens_time_s_ = 0.0;
  bool tokens_started_ = false;
};

}  // namespace wbc::teleop
