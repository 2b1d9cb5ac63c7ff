#include "firmware/protocol/can_config_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include "control/config/text_file.hpp"

namespace wbc::protocol {

namespace {

ValueRange ReadRange(const YAML::Node& node, const ValueRange& fallback, const std::string& key) {
  if (!node) return fallback;
  if (!node.IsSequence() || node.size() != 2) throw std::runtime_error(key + " must be [min, max]");
  return ValueRange{node[0].as<float>(), node[1].as<float>()};
}

// can.buses[].sensors: the sensor boards (sensor_codec.hpp); unknown keys
// are refused so a misspelt range cannot silently fall back to a default.
bool ReadSensors(const YAML::Node& sensors, const std::string& where, std::vector<SensorCanEntry>& out,
                 std::string& error) {
  if (!sensors.IsSequence()) {
    error = where + ".sensors must be a list";
    return false;
  }
  for (const YAML::Node& n : sensors) {
    SensorCanEntry sensor;
    sensor.name = n["name"].as<std::string>("");
    const std::string at = where + " sensor " + sensor.name;
    const std::string type = n["type"].as<std::string>("");
    if (type == "imu") {
      sensor.kind = SensorKind::kImu;
    } else if (type == "force_torque") {
      sensor.kind = SensorKind::kForceTorque;
      const std::string sole = n["sole"].as<std::string>("");
      if (sole != "left" && sole != "right") {
        error = at + ": sole must be left or right";
        return false;
      }
      sensor.sole = sole == "left" ? 0 : 1;
    } else {
      error = at + ": type must be imu or force_torque, not '" + type + "'";
      return false;
    }
    if (!n["id"]) {
      error = at + ": id is required";
      return false;
    }
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      static const char* const kImuKeys[] = {"gyro_range_rad_per_s", "accel_range_m_per_s2", "quaternion_norm_tolerance"};
      static const char* const kFtKeys[] = {"sole", "force_range_N", "torque_range_Nm"};
      bool known = key == "name" || key == "type" || key == "id" || key == "rate_hz" || key == "max_age_us";
      for (const char* k : kImuKeys) known = known || (sensor.kind == SensorKind::kImu && key == k);
      for (const char* k : kFtKeys) known = known || (sensor.kind == SensorKind::kForceTorque && key == k);
      if (!known) {
        error = at + ": unknown key '" + key + "' for a " + type + " sensor";
        return false;
      }
    }
    sensor.id = n["id"].as<uint32_t>();
    if (n["rate_hz"]) sensor.rate_hz = n["rate_hz"].as<double>();
    if (n["max_age_us"]) sensor.max_age_s = n["max_age_us"].as<double>() * 1e-6;
    ImuLimits& il = sensor.imu_limits;
    if (n["gyro_range_rad_per_s"]) il.gyro_range_rad_per_s = n["gyro_range_rad_per_s"].as<float>();
    if (n["accel_range_m_per_s2"]) il.accel_range_m_per_s2 = n["accel_range_m_per_s2"].as<float>();
    if (n["quaternion_norm_tolerance"]) il.quaternion_norm_tolerance = n["quaternion_norm_tolerance"].as<float>();
    WrenchLimits& wl = sensor.wrench_limits;
    if (n["force_range_N"]) wl.force_range_N = n["force_range_N"].as<float>();
    if (n["torque_range_Nm"]) wl.torque_range_Nm = n["torque_range_Nm"].as<float>();
    out.push_back(sensor);
  }
  return true;
}

bool ParseNode(const YAML::Node& root, CanConfig& config, std::string& error) {
  const YAML::Node can = root["can"];
  if (!can || !can.IsMap()) {
    error = "no top-level `can:` section";
    return false;
  }
  config = CanConfig{};
  try {
    if (can["format"]) {
      const std::string format = can["format"].as<std::string>();
      if (format == "native") {
        config.format = WireFormat::kNative;
      } else if (format == "mit") {
        config.format = WireFormat::kMit;
      } else {
        error = "can.format must be native or mit, not " + format;
        return false;
      }
    }
    if (can["utilization_limit"]) config.utilization_limit = can["utilization_limit"].as<double>();
    if (can["board_period_us"]) config.board_period_s = can["board_period_us"].as<double>() * 1e-6;
    const YAML::Node buses = can["buses"];
    if (!buses || !buses.IsSequence()) {
      error = "can.buses must be a list";
      return false;
    }
    for (const YAML::Node& b : buses) {
      CanBusConfig bus;
      bus.name = b["name"].as<std::string>("");
      const std::string where = "can.buses[" + bus.name + "]";
      if (b["nominal_bitrate"]) bus.timing.nominal_bit_rate_bps = b["nominal_bitrate"].as<uint32_t>();
      if (b["data_bitrate"]) bus.timing.data_bit_rate_bps = b["data_bitrate"].as<uint32_t>();
      if (b["rate_hz"]) bus.rate_hz = b["rate_hz"].as<double>();
      if (b["send_jitter_us"]) bus.send_jitter_s = b["send_jitter_us"].as<double>() * 1e-6;
      const YAML::Node joints = b["joints"];
      const YAML::Node sensors = b["sensors"];
      if ((joints && !joints.IsSequence()) || (!joints && !sensors)) {
        error = where + ".joints must be a list";
        return false;
      }
      if (sensors && !ReadSensors(sensors, where, bus.sensors, error)) return false;
      if (!joints) {
        config.buses.push_back(bus);
        continue;
      }
      for (const YAML::Node& j : joints) {
        JointCanEntry joint;
        joint.name = j["name"].as<std::string>("");
        if (!j["command_id"] || !j["state_id"]) {
          error = where + " joint " + joint.name + ": command_id and state_id are required";
          return false;
        }
        joint.command_id = j["command_id"].as<uint32_t>();
        joint.state_id = j["state_id"].as<uint32_t>();
        const YAML::Node mit = j["mit_ranges"];
        if (mit) {
          const std::string key = where + " joint " + joint.name + " mit_ranges.";
          MitRanges& r = joint.mit_ranges;
          r.slot[kSlotPosition] = ReadRange(mit["position"], r.slot[kSlotPosition], key + "position");
          r.slot[kSlotVelocity] = ReadRange(mit["velocity"], r.slot[kSlotVelocity], key + "velocity");
          r.slot[kSlotKp] = ReadRange(mit["kp"], r.slot[kSlotKp], key + "kp");
          r.slot[kSlotKd] = ReadRange(mit["kd"], r.slot[kSlotKd], key + "kd");
          r.slot[kSlotTorque] = ReadRange(mit["torque"], r.slot[kSlotTorque], key + "torque");
        }
        bus.joints.push_back(joint);
      }
      config.buses.push_back(bus);
    }
  } catch (const std::exception& e) {
    error = std::string("can section: ") + e.what();
    return false;
  }
  error = ValidateCanConfig(config);
  return error.empty();
}

}  // namespace

bool ParseCanConfig(const std::string& yaml_text, CanConfig& config, std::string& error) {
  try {
    return ParseNode(YAML::Load(yaml_text), config, error);
  } catch (const std::exception& e) {
    error = std::string("YAML: ") + e.what();
    return false;
  }
}

bool LoadCanConfig(const std::string& path, CanConfig& config, std::string& error) {
  return wbc::config::ParseTextFile(path, error, [&](const std::string& text, std::string& e) {
    return ParseCanConfig(text, config, e);
  });
}

}  // namespace wbc::protocol
