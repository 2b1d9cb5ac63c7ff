// Fault injection of the co-simulation (scenario faults: silent boards,
// dropped/corrupted frames, sensor NaN, stuck encoders, bus-off) and the names
// of the central's detections in the summary.
#include <stdexcept>
#include <string>

#include "host_sim/simulation.hpp"

namespace wbc::sim {

void Simulation::ApplyFaults(double t) {
  for (ActiveFault& af : faults_) {
    const FaultSpec& f = af.spec;
    const bool should_start = !af.started && t >= f.time_s;
    const bool should_end = af.started && !af.ended && f.duration_s > 0.0 && t >= f.time_s + f.duration_s;
    if (!should_start && !should_end) continue;
    std::string subject = f.joint;
    switch (f.type) {
      case FaultType::kBoardSilent: boards_[FlatIndex(f.joint)].silent = should_start; break;
      case FaultType::kDropFrames:
      case FaultType::kCorruptFrames:
      case FaultType::kDelayFrames: {
        // The frames of a joint's board, or of a sensor board (sensor:).
        hal::VirtualCanFaults vf;
        if (should_start) {
          if (f.type == FaultType::kDropFrames) vf.drop_probability = f.probability;
          if (f.type == FaultType::kCorruptFrames) vf.corrupt_probability = f.probability;
          if (f.type == FaultType::kDelayFrames) vf.delay_ns = static_cast<uint64_t>(f.delay_s * 1e9 + 0.5);
        }
        if (!f.sensor.empty()) {
          subject = f.sensor;
          VirtualSensorBoard* board = nullptr;
          for (VirtualSensorBoard& s : sensor_boards_) {
            if (s.Entry().name == f.sensor) board = &s;
          }
          if (board == nullptr) throw std::runtime_error(std::string(FaultTypeName(f.type)) + ": no sensor board '" + f.sensor + "' on the buses");
          buses_[board->Bus()]->SetFaults(board->Node(), vf);
        } else {
          VirtualBoard& b = boards_[FlatIndex(f.joint)];
          buses_[b.bus]->SetFaults(*b.node, vf);
        }
        break;
      }
      case FaultType::kSensorNaN:
        subject = f.sensor == "joint" ? f.joint : f.sensor;
        if (f.sensor == "joint") {
          actuators_[static_cast<size_t>(boards_[FlatIndex(f.joint)].model_joint)].InjectFault(
              should_start ? SensorFault::kNaN : SensorFault::kNone);
        }
        break;
      case FaultType::kStuckEncoder:
        actuators_[static_cast<size_t>(boards_[FlatIndex(f.joint)].model_joint)].InjectFault(
            should_start ? SensorFault::kStuckEncoder : SensorFault::kNone);
        break;
      case FaultType::kBusOff: {
        subject = f.bus;
        size_t b = 0;
        while (b < can_.buses.size() && can_.buses[b].name != f.bus) ++b;
        if (b == can_.buses.size()) throw std::runtime_error("bus_off: no bus '" + f.bus + "'");
        if (should_start) buses_[b]->ForceBusOff(*central_nodes_[b], /*auto_recover=*/true);
        break;
      }
    }
    if (should_start) {
      af.started = true;
      summary_.injected.push_back({FaultTypeName(f.type), subject, t});
    } else {
      af.ended = true;
      summary_.injected.push_back({std::string(FaultTypeName(f.type)) + "_end", subject, t});
    }
  }
}

std::string Simulation::SubjectOf(const central::FaultEvent& e) const {
  switch (e.kind) {
    case central::FaultKind::kBusOff: return can_.buses[static_cast<size_t>(e.subject)].name;
    case central::FaultKind::kImuInvalid: return "imu";
    case central::FaultKind::kSoleFtInvalid: return e.subject == 0 ? "left_ft" : "right_ft";
    case central::FaultKind::kFramesRejected: return "any";
    default: break;
  }
  size_t flat = 0;
  for (const auto& bus : can_.buses) {
    for (const auto& joint : bus.joints) {
      if (static_cast<int>(flat) == e.subject) return joint.name;
      ++flat;
    }
  }
  return "?";
}

}  // namespace wbc::sim
