#pragma once
// Sensor-board frames: the pelvis IMU and the 6-axis sole force/torque
// sensors on the CAN bus (docs/readme-hal.md, "Sensor frames"). CAN FD, bit
// rate switch, standard identifiers; every value is the sensor's float32
// copied bit for bit (little-endian IEEE 754), so the codec is lossless.
//
//   byte   IMU frame (64 bytes)            F/T frame (48 bytes)
//   0      counter (bits 0-3), type 1 (4-7)  counter, type 2
//   1      0 (reserved)                       0 (reserved)
//   2-9    timestamp_ns, uint64 LE            timestamp_ns, uint64 LE
//   10-21  gyro x y z, rad/s                  torque x y z, N m (sensor frame)
//   22-33  specific force x y z, m/s^2        force x y z, N (sensor frame)
//   34-49  orientation x y z w                -
//   ..     0 (padding to the FD length)       0
//   last   CRC-8/SAE-J1850 over the 4-byte identifier and every byte before
//          it (as the joint frames: joint_codec.hpp)
//
// The timestamp is the sample's time on the central's clock (the boards are
// synchronised to it); the receiver refuses a sample older than its
// max_age, or as far in the future. Encoding never refuses a value: a
// board's NaN goes on the wire as it is and the receiver rejects it, so a
// sensor fault is seen and counted at the central, not hidden in the board.
#include <cstdint>

#include "hal/can_frame.hpp"
#include "hal/force_torque.hpp"
#include "hal/imu.hpp"

namespace wbc::protocol {

inline constexpr uint8_t kImuFrameBytes = 64;
inline constexpr uint8_t kWrenchFrameBytes = 48;
inline constexpr uint8_t kImuFrameType = 1;
inline constexpr uint8_t kWrenchFrameType = 2;

/// Why a sensor frame was refused (or kOk); each has its own counter.
enum class SensorDecodeResult : uint8_t {
  kOk,
  kWrongId,          ///< not the identifier this receiver expects
  kWrongFormat,      ///< not FD, extended id, remote, wrong frame type, reserved byte or padding not 0
  kWrongLength,
  kBadChecksum,
  kNonFinite,        ///< a NaN or infinite value
  kOutOfRange,       ///< beyond the sensor's range, or |q| too far from 1
  kRepeatedCounter,  ///< same counter as the last accepted frame
  kCounterJump,      ///< counter skipped more frames than allowed
  kStale,            ///< timestamp older than max_age (or as far ahead of now)
};
inline constexpr uint8_t kSensorDecodeResultCount = 10;
const char* SensorDecodeResultName(SensorDecodeResult result);

/// Physical ranges a sample must lie within (from the robot configuration).
struct ImuLimits {
  float gyro_range_rad_per_s = 35.0f;     ///< |w_i| <= this, each axis
  float accel_range_m_per_s2 = 160.0f;    ///< |f_i| <= this, each axis
  float quaternion_norm_tolerance = 0.01f;  ///< | |q| - 1 | <= this
};
struct WrenchLimits {
  float force_range_N = 4000.0f;   ///< |F_i| <= this, each axis
  float torque_range_Nm = 300.0f;  ///< |tau_i| <= this, each axis
};

/// The CRC a sensor frame carries in its last byte: over the identifier
/// (4 bytes, big-endian, bit 31 for extended ids) and bytes 0..length-2.
uint8_t SensorFrameCrc(const hal::CanFrame& frame);

/// Fills `frame` (id, FD + BRS, 64 bytes). The sample's valid flag is not sent.
void EncodeImuFrame(const hal::ImuSample& sample, uint8_t counter, uint32_t can_id, hal::CanFrame& frame);
/// Fills `frame` (id, FD + BRS, 48 bytes).
void EncodeWrenchFrame(const hal::WrenchSample& sample, uint8_t counter, uint32_t can_id, hal::CanFrame& frame);

/// Structure, CRC, finiteness and range; not the sequence or the age (the
/// receivers', sensor_receiver.hpp). On kOk `sample` (valid = true) and
/// `counter` are set; otherwise they are untouched.
SensorDecodeResult DecodeImuFrame(const hal::CanFrame& frame, uint32_t expected_id, const ImuLimits& limits,
                                  hal::ImuSample& sample, uint8_t& counter);
SensorDecodeResult DecodeWrenchFrame(const hal::CanFrame& frame, uint32_t expected_id, const WrenchLimits& limits,
                                     hal::WrenchSample& sample, uint8_t& counter);

/// Rejection counters, indexed by SensorDecodeResult.
struct SensorRejectCounters {
  uint32_t by_reason[kSensorDecodeResultCount] = {};
  void Count(SensorDecodeResult result) { ++by_reason[static_cast<uint8_t>(result)]; }
  uint32_t Rejected() const {
    uint32_t total = 0;
    for (uint8_t i = 1; i < kSensorDecodeResultCount; ++i) total += by_reason[i];
    return total;
  }
  uint32_t operator[](SensorDecodeResult result) const { return by_reason[static_cast<uint8_t>(result)]; }
  void Add(const SensorRejectCounters& other) {
    for (uint8_t i = 0; i < kSensorDecodeResultCount; ++i) by_reason[i] += other.by_reason[i];
  }
};

}  // namespace wbc::protocol
