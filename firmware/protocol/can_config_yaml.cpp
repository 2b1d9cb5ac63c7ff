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
      if (!joints || !joints.IsSequence()) {
        error = where + ".joints must be a list";
        return false;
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
