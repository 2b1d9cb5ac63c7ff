#include "firmware/protocol/can_config.hpp"

#include <set>

namespace wbc::protocol {

std::string ValidateCanConfig(const CanConfig& config) {
  if (!(config.utilization_limit > 0.0 && config.utilization_limit <= 1.0)) {
    return "can.utilization_limit must be in (0, 1]";
  }
  if (!(config.board_period_s > 0.0)) return "can.board_period_s must be positive";
  if (config.buses.empty()) return "can.buses is empty";
  std::set<std::string> bus_names, joint_names;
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
  }
  return "";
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
