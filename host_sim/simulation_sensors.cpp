// The sensor boards' side of the co-simulation: the sample PublishSensors
// took goes out as CAN frames (host_sim/sensor_boards.hpp) on the bus the
// robot configuration names.
//
// Same-cycle delivery: the plant's state is that of the last physics step
// (at this instant: physics and central run in phase, rates.physics_hz a
// multiple of central_hz), so the boards are modelled as having sampled it
// and sent their frames just before the central cycle: a bus that carries
// only sensor boards is run ahead by exactly their frames' worst-case
// duration, and the cycle reads them at once. The frames still cross the
// bus (arbitration, timing, load, capture, faults); a sensor board on a bus
// with joints is not run ahead (that would move the joint frames): its
// frames arrive in the next cycle.
#include <algorithm>
#include <cmath>

#include "host_sim/simulation.hpp"

namespace wbc::sim {

void Simulation::PublishOnSensorBus(const hal::ImuSample& imu, const hal::WrenchSample (&ft)[2]) {
  if (sensor_boards_.empty()) return;
  const uint64_t cycle = cycle_ ? cycle_->Statistics().cycles : 0;
  const auto now_ns = static_cast<uint64_t>(std::llround(TimeS() * 1e9));  // as Simulation::Clock
  std::vector<uint64_t>& lead_ns = sensor_lead_ns_;
  lead_ns.assign(buses_.size(), 0);
  for (VirtualSensorBoard& board : sensor_boards_) {
    const bool is_imu = board.Entry().kind == protocol::SensorKind::kImu;
    const bool sent = is_imu ? board.PublishImu(imu, cycle) : board.PublishWrench(ft[board.Entry().sole], cycle);
    const uint8_t bytes = is_imu ? protocol::kImuFrameBytes : protocol::kWrenchFrameBytes;
    if (sent) lead_ns[board.Bus()] += hal::WorstCaseFrameDurationNs(true, true, false, bytes, buses_[board.Bus()]->Timing());
  }
  for (size_t b = 0; b < buses_.size(); ++b) {
    if (lead_ns[b] == 0 || !can_.buses[b].joints.empty()) continue;
    buses_[b]->AdvanceTo(std::max(now_ns, buses_[b]->NowNs()) + lead_ns[b]);
  }
}

}  // namespace wbc::sim
