#pragma once
// Replay of a recorded joint-board run: the frames each tick received (as the
// virtual bus delivered them) and the sensor sample of each tick go in; the
// motor torque of each tick and the state frames come out. The host test
// (test/joint_replay_test.cpp) records a run and the Cortex-M4 image
// (test/joint_replay_selftest.cpp) replays it; both call RunReplay, so the
// comparison is between two builds of the same source.
#include <cstdint>
#include <cstring>

#include "firmware/joint/joint_board.hpp"

namespace wbc::firmware::replay {

struct FrameRecord {
  uint16_t tick;   ///< tick at which the frame was handed to the board (input) or sent (output)
  uint16_t id;
  uint8_t flags;   ///< bit 0 FD, bit 1 BRS
  uint8_t length;
  uint8_t data[12];
};

/// Float fields as IEEE-754 bit patterns, so the record is exact.
struct SensorRecord {
  uint32_t joint_position;
  uint32_t joint_velocity;
  uint32_t motor_position;
  uint32_t motor_velocity;
  uint32_t spring_deflection;
  uint32_t temperature;
};

inline uint32_t FloatBits(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}
inline float BitsFloat(uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

inline hal::CanFrame ToFrame(const FrameRecord& r) {
  hal::CanFrame f;
  f.id = r.id;
  f.fd = (r.flags & 1u) != 0;
  f.bit_rate_switch = (r.flags & 2u) != 0;
  f.length = r.length > 12 ? uint8_t{12} : r.length;
  for (uint8_t i = 0; i < f.length; ++i) f.data[i] = r.data[i];
  return f;
}
inline FrameRecord FromFrame(const hal::CanFrame& f, uint16_t tick) {
  FrameRecord r{};
  r.tick = tick;
  r.id = static_cast<uint16_t>(f.id);
  r.flags = static_cast<uint8_t>((f.fd ? 1u : 0u) | (f.bit_rate_switch ? 2u : 0u));
  r.length = f.length;
  for (uint8_t i = 0; i < f.length && i < 12; ++i) r.data[i] = f.data[i];
  return r;
}
inline hal::JointSensorSample ToSample(const SensorRecord& s) {
  hal::JointSensorSample out;
  out.joint_position_rad = BitsFloat(s.joint_position);
  out.joint_velocity_rad_per_s = BitsFloat(s.joint_velocity);
  out.motor_position_rad = BitsFloat(s.motor_position);
  out.motor_velocity_rad_per_s = BitsFloat(s.motor_velocity);
  out.spring_deflection_rad = BitsFloat(s.spring_deflection);
  out.temperature_C = BitsFloat(s.temperature);
  return out;
}

/// The configuration every replay uses (recorded runs must use it too).
inline JointBoardConfig ReplayConfig() {
  JointBoardConfig c;
  c.command_id = 0x101;
  c.state_id = 0x181;
  c.loop_rate_hz = 10000.0f;
  c.command_timeout_s = 0.005f;
  c.damping_timeout_s = 0.005f;
  return c;
}

/// Feeds the inputs through a fresh board. Writes torque bits per tick and the
/// state frames sent (up to state_capacity); returns the number of states.
/// `before_tick` / `after_tick` (may be null) bracket each Tick call, for the
/// image's instruction counting.
inline uint32_t RunReplay(const SensorRecord* sensors, uint32_t tick_count, const FrameRecord* frames,
                          uint32_t frame_count, uint32_t* torque_bits, FrameRecord* states, uint32_t state_capacity,
                          void (*before_tick)(), void (*after_tick)()) {
  static JointBoard board;  // static: the board is large-ish and the image's stack small
  board = JointBoard{};
  (void)board.Configure(ReplayConfig());
  uint32_t next_frame = 0;
  uint32_t state_count = 0;
  for (uint32_t tick = 0; tick < tick_count; ++tick) {
    const hal::JointSensorSample sample = ToSample(sensors[tick]);
    hal::CanFrame state;
    bool state_due = false;
    // What one loop period does: take the frames that arrived, then tick.
    if (before_tick != nullptr) before_tick();
    while (next_frame < frame_count && frames[next_frame].tick == tick) {
      board.OnCommandFrame(ToFrame(frames[next_frame]));
      ++next_frame;
    }
    const hal::ActuatorCommand out = board.Tick(sample, state, state_due);
    if (after_tick != nullptr) after_tick();
    torque_bits[tick] = FloatBits(out.enabled ? out.motor_torque_Nm : 0.0f);
    if (state_due && state_count < state_capacity) states[state_count++] = FromFrame(state, static_cast<uint16_t>(tick));
  }
  return state_count;
}

}  // namespace wbc::firmware::replay
