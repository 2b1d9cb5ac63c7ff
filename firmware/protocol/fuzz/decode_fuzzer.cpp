// libFuzzer target for every decoder of the joint protocol: arbitrary bytes
// become a CAN frame (flags, identifier, length, payload) and go through the
// native command and state decoders, the sequence checker and the MIT-mode
// decoders. Properties checked on every input (a violation traps, which
// libFuzzer reports as a crash):
//   - a frame that decodes gives finite values inside the table's ranges;
//   - re-encoding a decoded frame and decoding again gives the same values
//     (decode is a left inverse of encode on everything decode accepts);
//   - the MIT decoders never produce values outside the joint's ranges;
//   - a sensor frame (IMU, F/T) that decodes is finite and within the
//     limits, re-encodes to the same bytes, and the receiver accepts nothing
//     the decoder refuses.
// Built with clang++ -fsanitize=fuzzer,address,undefined (CMakeLists.txt);
// the test suite runs it for a bounded number of inputs, docs/readme-hal.md
// says how to run it for longer.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "firmware/protocol/joint_codec.hpp"
#include "firmware/protocol/mit_codec.hpp"
#include "firmware/protocol/sensor_codec.hpp"
#include "firmware/protocol/sensor_receiver.hpp"

namespace {

using namespace wbc;

void Require(bool condition) {
  if (!condition) __builtin_trap();
}

bool InRange(float v, protocol::FieldSpec f) {
  const float slack = f.kind == protocol::FieldKind::kLinear ? 0.5f * f.scale : 0.0f;
  return protocol::IsFinite(v) && v >= f.min - slack && v <= f.max + slack;
}

void CheckCommand(const hal::CanFrame& frame) {
  hal::JointCommand c;
  uint8_t counter = 0;
  if (protocol::DecodeJointCommand(frame, frame.id, c, counter) != protocol::DecodeResult::kOk) return;
  using namespace protocol;
  Require(static_cast<uint8_t>(c.mode) < hal::kJointModeCount && counter < 16);
  Require(InRange(c.position_rad, kCommandFields[kCmdPosition]));
  Require(InRange(c.velocity_rad_per_s, kCommandFields[kCmdVelocity]));
  Require(InRange(c.feedforward_torque_Nm, kCommandFields[kCmdFeedforwardTorque]));
  Require(InRange(c.stiffness_Nm_per_rad, kCommandFields[kCmdStiffness]));
  Require(InRange(c.damping_Nms_per_rad, kCommandFields[kCmdDamping]));
  hal::CanFrame again;
  Require(EncodeJointCommand(c, counter, frame.id, again) != EncodeStatus::kNonFinite);
  hal::JointCommand c2;
  uint8_t counter2 = 0;
  Require(DecodeJointCommand(again, frame.id, c2, counter2) == DecodeResult::kOk);
  Require(counter2 == counter && c2.mode == c.mode && c2.position_rad == c.position_rad &&
          c2.velocity_rad_per_s == c.velocity_rad_per_s && c2.feedforward_torque_Nm == c.feedforward_torque_Nm &&
          c2.stiffness_Nm_per_rad == c.stiffness_Nm_per_rad && c2.damping_Nms_per_rad == c.damping_Nms_per_rad);
}

void CheckState(const hal::CanFrame& frame) {
  hal::JointState s;
  uint8_t counter = 0;
  if (protocol::DecodeJointState(frame, frame.id, s, counter) != protocol::DecodeResult::kOk) return;
  using namespace protocol;
  Require(InRange(s.position_rad, kStateFields[kStPosition]));
  Require(InRange(s.torque_Nm, kStateFields[kStTorque]));
  Require(InRange(s.temperature_C, kStateFields[kStTemperature]));
  hal::CanFrame again;
  Require(EncodeJointState(s, counter, frame.id, again) != EncodeStatus::kNonFinite);
  hal::JointState s2;
  uint8_t counter2 = 0;
  Require(DecodeJointState(again, frame.id, s2, counter2) == DecodeResult::kOk);
  Require(s2.position_rad == s.position_rad && s2.velocity_rad_per_s == s.velocity_rad_per_s &&
          s2.torque_Nm == s.torque_Nm && s2.spring_deflection_rad == s.spring_deflection_rad &&
          s2.temperature_C == s.temperature_C && s2.fault_bits == s.fault_bits && counter2 == counter);
}

void CheckMit(const hal::CanFrame& frame) {
  const protocol::MitRanges ranges;
  protocol::MitCommand c;
  if (protocol::DecodeMitCommand(frame, ranges, c)) {
    Require(c.position_rad >= ranges.slot[protocol::kSlotPosition].min &&
            c.position_rad <= ranges.slot[protocol::kSlotPosition].max);
    Require(c.kd_Nms_per_rad >= ranges.slot[protocol::kSlotKd].min && c.kd_Nms_per_rad <= ranges.slot[protocol::kSlotKd].max);
  }
  protocol::MitReply r;
  if (protocol::DecodeMitReply(frame, ranges, r)) {
    Require(r.torque_Nm >= ranges.slot[protocol::kSlotTorque].min && r.torque_Nm <= ranges.slot[protocol::kSlotTorque].max);
  }
}

void CheckSensors(const hal::CanFrame& frame) {
  const protocol::ImuLimits il;
  hal::ImuSample imu;
  uint8_t counter = 0;
  const protocol::SensorDecodeResult ri = protocol::DecodeImuFrame(frame, frame.id, il, imu, counter);
  protocol::BusImu receiver;
  receiver.Configure(frame.id, il, 1000000);
  const protocol::SensorDecodeResult offered = receiver.Offer(frame, ri == protocol::SensorDecodeResult::kOk ? imu.timestamp_ns : 0);
  Require(ri == protocol::SensorDecodeResult::kOk || offered != protocol::SensorDecodeResult::kOk);
  if (ri == protocol::SensorDecodeResult::kOk) {
    for (int i = 0; i < 3; ++i) {
      Require(__builtin_isfinite(imu.angular_velocity_I_rad_per_s[i]) &&
              __builtin_fabsf(imu.angular_velocity_I_rad_per_s[i]) <= il.gyro_range_rad_per_s);
      Require(__builtin_isfinite(imu.specific_force_I_m_per_s2[i]) &&
              __builtin_fabsf(imu.specific_force_I_m_per_s2[i]) <= il.accel_range_m_per_s2);
    }
    hal::CanFrame again;
    protocol::EncodeImuFrame(imu, counter, frame.id, again);
    Require(std::memcmp(again.data, frame.data, frame.length) == 0);
  }
  const protocol::WrenchLimits wl;
  hal::WrenchSample w;
  if (protocol::DecodeWrenchFrame(frame, frame.id, wl, w, counter) == protocol::SensorDecodeResult::kOk) {
    for (int i = 0; i < 3; ++i) {
      Require(__builtin_isfinite(w.force_S_N[i]) && __builtin_fabsf(w.force_S_N[i]) <= wl.force_range_N);
      Require(__builtin_isfinite(w.torque_S_Nm[i]) && __builtin_fabsf(w.torque_S_Nm[i]) <= wl.torque_range_Nm);
    }
    hal::CanFrame again;
    protocol::EncodeWrenchFrame(w, counter, frame.id, again);
    Require(std::memcmp(again.data, frame.data, frame.length) == 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  hal::CanFrame frame;
  frame.fd = (data[0] & 1u) != 0;
  frame.bit_rate_switch = (data[0] & 2u) != 0;
  frame.extended_id = (data[0] & 4u) != 0;
  frame.remote = (data[0] & 8u) != 0;
  frame.id = (static_cast<uint32_t>(data[1]) << 8 | data[2]) & 0x7FFu;
  frame.length = static_cast<uint8_t>(data[3] % (hal::kCanFdMaxPayload + 1));
  const size_t payload = size - 4 < hal::kCanFdMaxPayload ? size - 4 : hal::kCanFdMaxPayload;
  std::memcpy(frame.data, data + 4, payload);
  // Half the inputs get a valid CRC, so the fuzzer reaches the field checks.
  if ((data[0] & 0x10u) != 0 && frame.length == wbc::protocol::kNativeFrameBytes) {
    frame.data[wbc::protocol::kNativeFrameBytes - 1] = wbc::protocol::NativeFrameCrc(frame);
  }
  CheckCommand(frame);
  CheckState(frame);
  CheckMit(frame);
  // Sensor frames: a valid CRC for half of the FD inputs of their lengths.
  if ((data[0] & 0x20u) != 0 && frame.length > 0) frame.data[frame.length - 1] = wbc::protocol::SensorFrameCrc(frame);
  CheckSensors(frame);
  wbc::protocol::SequenceChecker checker(3);
  for (size_t i = 4; i < size; ++i) (void)checker.Check(data[i]);
  return 0;
}
