#pragma once
// The robot's CAN layout as the central firmware and the schedule check see
// it: buses with bit rates and a command/reply rate, and on each bus the
// joints with their command and state identifiers and MIT-mode ranges. It
// comes from the `can:` section of the robot configuration (can_config_yaml)
// or is built in code. Linux side only (std::string, std::vector: built once
// at start-up, never resized in the loop).
#include <cstdint>
#include <string>
#include <vector>

#include "firmware/protocol/mit_codec.hpp"
#include "firmware/protocol/sensor_codec.hpp"
#include "hal/virtual_can/frame_timing.hpp"

namespace wbc::protocol {

enum class WireFormat : uint8_t { kNative, kMit };

struct JointCanEntry {
  std::string name;
  uint32_t command_id = 0;
  uint32_t state_id = 0;
  MitRanges mit_ranges;
};

enum class SensorKind : uint8_t { kImu, kForceTorque };

/// A sensor board on a bus (sensor_codec.hpp): the pelvis IMU or a sole F/T.
struct SensorCanEntry {
  std::string name;              ///< e.g. imu, left_ft, right_ft (the fault scenarios name them)
  SensorKind kind = SensorKind::kImu;
  int sole = -1;                 ///< force_torque: 0 left, 1 right
  uint32_t id = 0;               ///< the board's frame identifier (11 bits)
  double rate_hz = 1000.0;       ///< samples per second the board sends
  double max_age_s = 3e-3;       ///< older samples are refused (and the held one expires)
  ImuLimits imu_limits;
  WrenchLimits wrench_limits;
};

struct CanBusConfig {
  std::string name;
  hal::CanBitTiming timing;
  double rate_hz = 1000.0;          ///< one command and one reply per joint per period
  double send_jitter_s = 20e-6;     ///< release jitter of the central's command frames
  std::vector<JointCanEntry> joints;
  std::vector<SensorCanEntry> sensors;  ///< sensor boards on this bus (may be the only nodes)
};

struct CanConfig {
  WireFormat format = WireFormat::kNative;
  double utilization_limit = 0.75;  ///< refuse a bus loaded above this fraction
  double board_period_s = 1e-4;     ///< joint boards answer within one of their periods
  std::vector<CanBusConfig> buses;
};

/// Structural checks: names, 11-bit identifiers unique on each bus (joints
/// and sensors), positive rates and bit rates, MIT ranges with min < max,
/// sensors with positive rates, ages and ranges, one IMU, one F/T per sole. Empty string when valid,
/// otherwise the first problem in words.
std::string ValidateCanConfig(const CanConfig& config);

/// Where a joint lives: bus index and position on that bus, or false.
bool FindJoint(const CanConfig& config, const std::string& name, size_t& bus, size_t& index);
/// Where a sensor lives (bus index and position in its `sensors`), or false.
bool FindSensor(const CanConfig& config, const std::string& name, size_t& bus, size_t& index);

}  // namespace wbc::protocol
