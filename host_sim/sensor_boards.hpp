#pragma once
// The simulator's sensor boards: the pelvis IMU board and the two sole F/T
// boards, each a node on the virtual CAN bus the robot configuration puts it
// on (can.buses[].sensors). The simulator samples the plant (simulation.cpp,
// PublishSensors) and the board encodes the sample (sensor_codec.hpp) with
// its own 4-bit counter and sends it at its rate, so the central cycle gets
// IMU and F/T through the very bus receive path it uses on the robot.
#include <cstdint>

#include "firmware/protocol/can_config.hpp"
#include "firmware/protocol/sensor_codec.hpp"
#include "hal/virtual_can/virtual_bus.hpp"

namespace wbc::sim {

class VirtualSensorBoard {
 public:
  /// `divider`: central cycles per sample (central_hz / the sensor's rate_hz).
  VirtualSensorBoard(const protocol::SensorCanEntry& entry, size_t bus, hal::VirtualCanBus::Node& node,
                     uint32_t divider)
      : entry_(entry), bus_(bus), node_(&node), divider_(divider < 1 ? 1 : divider) {}

  /// Sends the sample when `cycle` is one of this board's periods; returns
  /// whether a frame was queued. Frames other nodes send are drained (the
  /// board listens to nothing).
  bool PublishImu(const hal::ImuSample& sample, uint64_t cycle) {
    if (!Due(cycle)) return false;
    hal::CanFrame frame;
    protocol::EncodeImuFrame(sample, counter_, entry_.id, frame);
    return Send(frame);
  }
  bool PublishWrench(const hal::WrenchSample& sample, uint64_t cycle) {
    if (!Due(cycle)) return false;
    hal::CanFrame frame;
    protocol::EncodeWrenchFrame(sample, counter_, entry_.id, frame);
    return Send(frame);
  }

  const protocol::SensorCanEntry& Entry() const { return entry_; }
  size_t Bus() const { return bus_; }
  hal::VirtualCanBus::Node& Node() { return *node_; }
  uint64_t FramesQueued() const { return queued_; }
  uint64_t SendFailures() const { return send_failures_; }

 private:
  bool Due(uint64_t cycle) {
    hal::CanFrame ignored;
    while (node_->Receive(ignored)) {
    }
    return cycle % divider_ == 0;
  }
  bool Send(const hal::CanFrame& frame) {
    counter_ = static_cast<uint8_t>((counter_ + 1u) & 0x0Fu);
    if (node_->Send(frame) == hal::CanSendResult::kQueued) {
      ++queued_;
      return true;
    }
    ++send_failures_;
    return false;
  }

  protocol::SensorCanEntry entry_;
  size_t bus_;
  hal::VirtualCanBus::Node* node_;
  uint32_t divider_;
  uint8_t counter_ = 0;
  uint64_t queued_ = 0;
  uint64_t send_failures_ = 0;
};

}  // namespace wbc::sim
