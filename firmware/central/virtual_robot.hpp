#pragma once
// The robot's joint boards as the host sees them without hardware: one
// virtual CAN bus per configured bus, and on it one joint board per joint
// (the real joint firmware, firmware/joint) closed on its series-elastic
// plant (host_sim/plant), ticking at the boards' rate on the buses' simulated
// clock, and one sensor board per configured sensor (can.buses[].sensors):
// an IMU at rest, upright (q = identity, specific force +g along z) and the
// sole F/Ts each carrying `sole_load_N` along z, sent as sensor frames
// (sensor_codec.hpp) at their rate, stamped with the bus time. The central
// firmware talks to it through ordinary CanBus nodes.
#include <memory>
#include <string>
#include <vector>

#include "firmware/joint/joint_board.hpp"
#include "firmware/protocol/can_config.hpp"
#include "hal/virtual_can/virtual_bus.hpp"
#include "host_sim/plant/series_elastic_plant.hpp"

namespace wbc::central {

class VirtualRobot {
 public:
  explicit VirtualRobot(const protocol::CanConfig& config, double board_rate_hz = 10000.0);
  /// The central's node on each bus, in configuration order.
  std::vector<hal::CanBus*> CentralBuses();
  /// Runs buses, boards and plants up to `time_ns` (simulated time).
  void AdvanceTo(uint64_t time_ns);
  uint64_t NowNs() const { return now_ns_; }
  hal::VirtualCanBus& Bus(size_t index) { return *buses_[index]; }
  hal::VirtualCanBus::Node& BoardNode(size_t flat_joint) { return *boards_[flat_joint].node; }
  firmware::JointBoard& Board(size_t flat_joint) { return boards_[flat_joint].board; }
  sim::SeriesElasticPlant<double>& Plant(size_t flat_joint) { return boards_[flat_joint].plant; }
  /// The node of the sensor board `name` (for fault injection), or null.
  hal::VirtualCanBus::Node* SensorNode(const std::string& name);
  size_t SensorBusIndex(const std::string& name) const;
  void SetSoleLoad(float load_N) { sole_load_N_ = load_N; }
  uint64_t SensorFramesSent() const { return sensor_frames_sent_; }

 private:
  struct VirtualBoard {
    size_t bus;
    hal::VirtualCanBus::Node* node;
    firmware::JointBoard board;
    sim::SeriesElasticPlant<double> plant;
  };
  std::vector<std::unique_ptr<hal::VirtualCanBus>> buses_;
  std::vector<hal::VirtualCanBus::Node*> central_nodes_;
  std::vector<VirtualBoard> boards_;
  struct SensorBoard {
    protocol::SensorCanEntry entry;
    size_t bus;
    hal::VirtualCanBus::Node* node;
    uint64_t period_ticks;
    uint8_t counter = 0;
  };
  void TickSensors(uint64_t tick_ns);
  std::vector<SensorBoard> sensors_;
  float sole_load_N_ = 300.0f;
  uint64_t tick_ = 0;
  uint64_t sensor_frames_sent_ = 0;
  uint64_t board_period_ns_;
  uint64_t now_ns_ = 0;
  uint64_t next_tick_ns_ = 0;
};

}  // namespace wbc::central
