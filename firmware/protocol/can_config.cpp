#include "firmware/protocol/can_config.hpp"

#include <set>

namespace wbc::protocol {

std::string ValidateCanConfig(const CanConfig& config) {
  if (!(config.utilization_limit > 0.0 && config.utilization_limit <= 1.0)) {
    return "can.utilization_limit must be in (0, 1]";
  }
  if (!(config.board_period_s > 0.0)) return "can.board_period_s must be positive";
  if (config.buses.empty()) return "can.buses is empty";
  std::set<std::string> bus_names, joint_names, sensor_names;
  int imus = 0, soles[2] = {0, 0};
  for (const CanBusConfig& bus : config.buses) {
    if (bus.name.empty()) return "a bus has no name";
    if (!bus_names.insert(bus.name).second) return "bus " + bus.name + " is listed twice";
    if (bus.timing.nominal_bit_rate_bps == 0 || bus.timing.data_bit_rate_bps == 0) {
      return "bus " + bus.name + ": bit rates must be positive";
    }
    if (!(bus.rate_hz > 0.0)) return "bus " + bus.name + ": rate_hz must be positive";
    if (!(bus.send_jitter_s >= 0.0)) return "bus " + bus.name + ": send_jitter_us must not be negative";
    std::set<uint32_t> ids;
    for (const JointCanEntry& joint : bus.joints) {
      const std::string where = "bus " + bus.name + ", joint " + joint.name;
      if (joint.name.empty()) return "bus " + bus.name + ": a joint has no name";
      if (!joint_names.insert(joint.name).second) return "joint " + joint.name + " appears on more than one bus entry";
      for (uint32_t id : {joint.command_id, joint.state_id}) {
        if (id > hal::kCanStandardIdMask) return where + ": identifier " + std::to_string(id) + " exceeds 11 bits";
        if (!ids.insert(id).second) return where + ": identifier " + std::to_string(id) + " is used twice on the bus";
      }
      for (const ValueRange& range : joint.mit_ranges.slot) {
        if (!(range.min < range.max)) return where + ": an MIT range has min >= max";
      }
    }
    for (const SensorCanEntry& sensor : bus.sensors) {
      const std::string where = "bus " + bus.name + ", sensor " + sensor.name;
      if (sensor.name.empty()) return "bus " + bus.name + ": a sensor has no name";
      if (!sensor_names.insert(sensor.name).second) return "sensor " + sensor.name + " is listed twice";
      if (sensor.id > hal::kCanStandardIdMask) return where + ": identifier " + std::to_string(sensor.id) + " exceeds 11 bits";
      if (!ids.insert(sensor.id).second) return where + ": identifier " + std::to_string(sensor.id) + " is used twice on the bus";
      if (!(sensor.rate_hz > 0.0)) return where + ": rate_hz must be positive";
      if (!(sensor.max_age_s > 0.0)) return where + ": max_age_us must be positive";
      if (sensor.kind == SensorKind::kImu) {
        if (++imus > 1) return where + ": a second IMU (the central reads one)";
        const ImuLimits& l = sensor.imu_limits;
        if (!(l.gyro_range_rad_per_s > 0.0f) || !(l.accel_range_m_per_s2 > 0.0f) ||
            !(l.quaternion_norm_tolerance > 0.0f && l.quaternion_norm_tolerance < 1.0f)) {
          return where + ": ranges must be positive (quaternion_norm_tolerance in (0, 1))";
        }
      } else {
        if (sensor.sole != 0 && sensor.sole != 1) return where + ": sole must be left or right";
        if (soles[sensor.sole]++ > 0) return where + ": a second F/T sensor on the same sole";
        if (!(sensor.wrench_limits.force_range_N > 0.0f) || !(sensor.wrench_limits.torque_range_Nm > 0.0f)) {
          return where + ": ranges must be positive";
        }
      }
    }
  }
  return "";
}

bool FindSensor(const CanConfig& config, const std::string& name, size_t& bus, size_t& index) {
  for (size_t b = 0; b < config.buses.size(); ++b) {
    for (size_t s = 0; s < config.buses[b].sensors.size(); ++s) {
      if (config.buses[b].sensors[s].name == name) {
        bus = b;
        index = s;
        return true;
      }
    }
  }
  return false;
}

bool FindJoint(const CanConfig& config, const std::string& name, size_t& bus, size_t& index) {
  for (size_t b = 0; b < config.buses.size(); ++b) {
    for (size_t j = 0; j < config.buses[b].joints.size(); ++j) {
      if (config.buses[b].joints[j].name == name) {
        bus = b;
        index = j;
        return true;
      }
    }
  }
  return false;
}

}  // namespace wbc::protocol
