#include "firmware/central/virtual_robot.hpp"

namespace wbc::central {

VirtualRobot::VirtualRobot(const protocol::CanConfig& config, double board_rate_hz)
    : board_period_ns_(static_cast<uint64_t>(1e9 / board_rate_hz + 0.5)) {
  size_t flat = 0;
  for (size_t b = 0; b < config.buses.size(); ++b) {
    buses_.push_back(std::make_unique<hal::VirtualCanBus>(config.buses[b].timing, 1000u + b));
    central_nodes_.push_back(&buses_.back()->AddNode("central"));
    for (const protocol::JointCanEntry& joint : config.buses[b].joints) {
      VirtualBoard board{b, &buses_.back()->AddNode(joint.name), {}, sim::SeriesElasticPlant<double>{}};
      firmware::JointBoardConfig board_config;
      board_config.command_id = joint.command_id;
      board_config.state_id = joint.state_id;
      board_config.loop_rate_hz = static_cast<float>(board_rate_hz);
      (void)board.board.Configure(board_config);
      // Each board listens to its own command only, as its CAN filter would.
      (void)board.node->AddReceiveFilter(joint.command_id, hal::kCanStandardIdMask);
      boards_.push_back(std::move(board));
      ++flat;
    }
    for (const protocol::SensorCanEntry& sensor : config.buses[b].sensors) {
      const double ticks = board_rate_hz / sensor.rate_hz;
      sensors_.push_back({sensor, b, &buses_.back()->AddNode(sensor.name),
                          ticks < 1.5 ? 1u : static_cast<uint64_t>(ticks + 0.5), 0});
    }
  }
  (void)flat;
}

hal::VirtualCanBus::Node* VirtualRobot::SensorNode(const std::string& name) {
  for (SensorBoard& s : sensors_) {
    if (s.entry.name == name) return s.node;
  }
  return nullptr;
}

size_t VirtualRobot::SensorBusIndex(const std::string& name) const {
  for (const SensorBoard& s : sensors_) {
    if (s.entry.name == name) return s.bus;
  }
  return buses_.size();
}

void VirtualRobot::TickSensors(uint64_t tick_ns) {
  for (SensorBoard& s : sensors_) {
    hal::CanFrame frame;
    while (s.node->Receive(frame)) {
    }  // the board listens to nothing
    if (tick_ % s.period_ticks != 0) continue;
    if (s.entry.kind == protocol::SensorKind::kImu) {
      hal::ImuSample imu;
      imu.specific_force_I_m_per_s2[2] = 9.81f;
      imu.timestamp_ns = tick_ns;
      protocol::EncodeImuFrame(imu, s.counter, s.entry.id, frame);
    } else {
      hal::WrenchSample w;
      w.force_S_N[2] = sole_load_N_;
      w.timestamp_ns = tick_ns;
      protocol::EncodeWrenchFrame(w, s.counter, s.entry.id, frame);
    }
    s.counter = static_cast<uint8_t>((s.counter + 1u) & 0x0Fu);
    if (s.node->Send(frame) == hal::CanSendResult::kQueued) ++sensor_frames_sent_;
  }
}

std::vector<hal::CanBus*> VirtualRobot::CentralBuses() {
  std::vector<hal::CanBus*> out;
  for (auto* node : central_nodes_) out.push_back(node);
  return out;
}

void VirtualRobot::AdvanceTo(uint64_t time_ns) {
  while (next_tick_ns_ <= time_ns) {
    for (auto& bus : buses_) bus->AdvanceTo(next_tick_ns_);
    TickSensors(next_tick_ns_);
    for (VirtualBoard& b : boards_) {
      hal::CanFrame frame;
      while (b.node->Receive(frame)) b.board.OnCommandFrame(frame);
      const auto& x = b.plant.State();
      hal::JointSensorSample s;
      s.joint_position_rad = static_cast<float>(x.joint_angle_rad);
      s.joint_velocity_rad_per_s = static_cast<float>(x.joint_velocity_rad_per_s);
      s.motor_position_rad = static_cast<float>(x.motor_angle_rad);
      s.motor_velocity_rad_per_s = static_cast<float>(x.motor_velocity_rad_per_s);
      s.spring_deflection_rad = static_cast<float>(b.plant.SpringDeflectionRad());
      s.temperature_C = 40.0f;
      hal::CanFrame state;
      bool due = false;
      const hal::ActuatorCommand out = b.board.Tick(s, state, due);
      if (due) (void)b.node->Send(state);
      b.plant.Step(static_cast<double>(board_period_ns_) * 1e-9, out.enabled ? out.motor_torque_Nm : 0.0, 0.0, 2);
    }
    next_tick_ns_ += board_period_ns_;
    ++tick_;
  }
  for (auto& bus : buses_) bus->AdvanceTo(time_ns);
  now_ns_ = time_ns;
}

}  // namespace wbc::central
