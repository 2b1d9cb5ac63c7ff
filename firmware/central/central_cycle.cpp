#include "firmware/central/central_cycle.hpp"

#include "firmware/protocol/mit_codec.hpp"

namespace wbc::central {

void PlaceholderHoldController::Compute(const std::vector<JointSnapshot>& joints,
                                        std::vector<hal::JointCommand>& commands) {
  if (hold_position_.size() != joints.size()) {  // first call only: sized once
    hold_position_.assign(joints.size(), 0.0f);
    captured_.assign(joints.size(), false);
  }
  for (size_t i = 0; i < joints.size(); ++i) {
    hal::JointCommand& c = commands[i];
    c = hal::JointCommand{};
    if (!joints[i].fresh) {
      c.mode = hal::JointMode::kDamping;
      continue;
    }
    if (!captured_[i]) {
      hold_position_[i] = joints[i].state.position_rad;
      captured_[i] = true;
    }
    c.mode = hal::JointMode::kImpedance;
    c.position_rad = hold_position_[i];
    c.stiffness_Nm_per_rad = stiffness_;
    c.damping_Nms_per_rad = damping_;
  }
}

CentralCycle::CentralCycle(const protocol::CanConfig& config, std::vector<hal::CanBus*> buses,
                           JointController& controller, double cycle_rate_hz, uint32_t stale_periods)
    : config_(config), buses_(std::move(buses)), joint_controller_(&controller), stale_periods_(stale_periods) {
  Initialise(cycle_rate_hz);
}

CentralCycle::CentralCycle(const protocol::CanConfig& config, std::vector<hal::CanBus*> buses,
                           RobotController& controller, const CentralSensors& sensors,
                           const hal::MonotonicClock* clock, double cycle_rate_hz, uint32_t stale_periods)
    : config_(config),
      buses_(std::move(buses)),
      robot_controller_(&controller),
      sensors_(sensors),
      clock_(clock),
      stale_periods_(stale_periods) {
  Initialise(cycle_rate_hz);
}

void CentralCycle::Initialise(double cycle_rate_hz) {
  period_ns_ = static_cast<uint64_t>(1e9 / cycle_rate_hz + 0.5);
  for (size_t b = 0; b < config_.buses.size(); ++b) {
    const double ratio = cycle_rate_hz / config_.buses[b].rate_hz;
    bus_divider_.push_back(ratio < 1.5 ? 1u : static_cast<uint32_t>(ratio + 0.5));
    for (const protocol::JointCanEntry& joint : config_.buses[b].joints) {
      JointSlot slot;
      slot.bus = b;
      slot.command_id = joint.command_id;
      slot.state_id = joint.state_id;
      slot.mit_ranges = joint.mit_ranges;
      slots_.push_back(slot);
      joint_bus_.push_back(b);
    }
  }
  for (size_t b = 0; b < config_.buses.size(); ++b) {
    for (const protocol::SensorCanEntry& sensor : config_.buses[b].sensors) {
      const auto max_age_ns = static_cast<uint64_t>(sensor.max_age_s * 1e9 + 0.5);
      if (sensor.kind == protocol::SensorKind::kImu) {
        bus_imu_.Configure(sensor.id, sensor.imu_limits, max_age_ns);
        imu_bus_ = static_cast<int>(b);
      } else if (sensor.sole >= 0 && sensor.sole < kSoleCount) {
        bus_ft_[sensor.sole].Configure(sensor.id, sensor.wrench_limits, max_age_ns);
        ft_bus_[sensor.sole] = static_cast<int>(b);
      }
    }
  }
  joints_.assign(slots_.size(), JointSnapshot{});
  commands_.assign(slots_.size(), hal::JointCommand{});
  monitor_.Configure(slots_.size(), config_.buses.size());
  input_.joints = &joints_;
}

void CentralCycle::GatherSensors() {
  input_.cycle = stats_.cycles;
  input_.time_ns = now_ns_;
  if (imu_bus_ >= 0) {
    bus_imu_.SetTime(now_ns_);
    input_.imu = bus_imu_.Latest();
  } else {
    input_.imu = sensors_.imu != nullptr ? sensors_.imu->Latest() : hal::ImuSample{};
  }
  for (int k = 0; k < kSoleCount; ++k) {
    if (ft_bus_[k] >= 0) {
      bus_ft_[k].SetTime(now_ns_);
      input_.sole_wrench[k] = bus_ft_[k].Latest();
    } else {
      input_.sole_wrench[k] = sensors_.sole_ft[k] != nullptr ? sensors_.sole_ft[k]->Latest() : hal::WrenchSample{};
    }
  }
}

bool CentralCycle::OfferToSensor(size_t b, const hal::CanFrame& frame) {
  protocol::SensorDecodeResult result = protocol::SensorDecodeResult::kWrongId;
  if (imu_bus_ == static_cast<int>(b) && frame.id == bus_imu_.Id()) {
    result = bus_imu_.Offer(frame, now_ns_);
  } else {
    int sole = 0;
    while (sole < kSoleCount && !(ft_bus_[sole] == static_cast<int>(b) && frame.id == bus_ft_[sole].Id())) ++sole;
    if (sole == kSoleCount) return false;
    result = bus_ft_[sole].Offer(frame, now_ns_);
  }
  if (result == protocol::SensorDecodeResult::kOk) {
    ++stats_.sensor_frames_accepted;
  } else {
    stats_.sensor_frames_rejected.Count(result);
  }
  return true;
}

int CentralCycle::JointIndex(const std::string& name) const {
  int index = 0;
  for (const auto& bus : config_.buses) {
    for (const auto& joint : bus.joints) {
      if (joint.name == name) return index;
      ++index;
    }
  }
  return -1;
}

void CentralCycle::ReadStates() {
  // Bounded: at most this many frames per bus per cycle (a babbling node
  // cannot hold the cycle).
  constexpr int kMaxFramesPerBus = 256;
  for (size_t b = 0; b < buses_.size(); ++b) {
    hal::CanFrame frame;
    for (int n = 0; n < kMaxFramesPerBus && buses_[b]->Receive(frame); ++n) {
      JointSlot* slot = nullptr;
      size_t index = 0;
      for (size_t i = 0; i < slots_.size(); ++i) {
        if (slots_[i].bus == b && slots_[i].state_id == frame.id) {
          slot = &slots_[i];
          index = i;
          break;
        }
      }
      if (slot == nullptr && OfferToSensor(b, frame)) continue;
      if (slot == nullptr) {
        ++stats_.unknown_identifiers;
        stats_.states_rejected.Count(protocol::DecodeResult::kWrongId);
        continue;
      }
      hal::JointState state;
      protocol::DecodeResult result = protocol::DecodeResult::kOk;
      if (config_.format == protocol::WireFormat::kMit) {
        // MIT-mode replies carry no counter or CRC (the format has no room):
        // only the length, format and the motor-id byte can be checked.
        protocol::MitReply reply;
        if (!protocol::DecodeMitReply(frame, slot->mit_ranges, reply)) {
          result = frame.length != protocol::kMitReplyBytes ? protocol::DecodeResult::kWrongLength
                                                            : protocol::DecodeResult::kWrongFormat;
        } else if (reply.motor_id != (slot->command_id & 0xFFu)) {
          result = protocol::DecodeResult::kWrongId;
        } else {
          state.mode = hal::JointMode::kImpedance;
          state.position_rad = reply.position_rad;
          state.velocity_rad_per_s = reply.velocity_rad_per_s;
          state.torque_Nm = reply.torque_Nm;
        }
      } else {
        uint8_t counter = 0;
        result = protocol::DecodeJointState(frame, slot->state_id, state, counter);
        if (result == protocol::DecodeResult::kOk) result = slot->state_sequence.Check(counter);
      }
      if (result != protocol::DecodeResult::kOk) {
        stats_.states_rejected.Count(result);
        continue;
      }
      ++stats_.states_accepted;
      joints_[index].state = state;
      joints_[index].last_valid_cycle = stats_.cycles;
      joints_[index].ever_received = true;
    }
  }
  for (size_t i = 0; i < joints_.size(); ++i) {
    JointSnapshot& joint = joints_[i];
    const uint64_t limit = static_cast<uint64_t>(stale_periods_) * bus_divider_[slots_[i].bus];
    joint.fresh = joint.ever_received && stats_.cycles - joint.last_valid_cycle <= limit;
    if (!joint.fresh) ++stats_.stale_joint_cycles;
  }
}

void CentralCycle::SendCommands() {
  for (size_t i = 0; i < slots_.size(); ++i) {
    JointSlot& slot = slots_[i];
    if (stats_.cycles % bus_divider_[slot.bus] != 0) continue;
    hal::CanFrame frame;
    if (config_.format == protocol::WireFormat::kMit) {
      // MIT mode has no modes: disabled and damping become kp = 0 frames
      // (damping keeps its kd), so the actuator never holds a stale setpoint.
      hal::JointCommand c = commands_[i];
      if (c.mode == hal::JointMode::kDisabled || c.mode == hal::JointMode::kDamping) {
        const float kd = c.mode == hal::JointMode::kDamping ? c.damping_Nms_per_rad : 0.0f;
        c = hal::JointCommand{};
        c.damping_Nms_per_rad = kd;
      }
      if (protocol::EncodeMitCommand(protocol::MitFromJointCommand(c), slot.mit_ranges, slot.command_id, frame) ==
          protocol::EncodeStatus::kNonFinite) {
        (void)protocol::EncodeMitCommand(protocol::MitCommand{}, slot.mit_ranges, slot.command_id, frame);
      }
    } else if (protocol::EncodeJointCommand(commands_[i], slot.command_counter, slot.command_id, frame) ==
               protocol::EncodeStatus::kNonFinite) {
      // A controller that produced NaN gets its joint damped, not a bad frame.
      hal::JointCommand damping;
      damping.mode = hal::JointMode::kDamping;
      (void)protocol::EncodeJointCommand(damping, slot.command_counter, slot.command_id, frame);
    }
    slot.command_counter = static_cast<uint8_t>((slot.command_counter + 1u) & 0x0Fu);
    if (buses_[slot.bus]->Send(frame) == hal::CanSendResult::kQueued) {
      ++stats_.commands_sent;
    } else {
      ++stats_.send_failures;
    }
  }
}

void CentralCycle::RunCycle() {
  now_ns_ = clock_ != nullptr ? clock_->NowNs() : stats_.cycles * period_ns_;
  ReadStates();
  GatherSensors();
  monitor_.Update(stats_.cycles, joints_, joint_bus_, bus_divider_, buses_,
                  stats_.states_rejected.Rejected() + stats_.sensor_frames_rejected.Rejected(), input_);
  if (robot_controller_ != nullptr) {
    // The estimator sees the monitored input (invalid samples flagged) and
    // fills the base state the controller reads.
    input_.base = BaseState{};
    if (sensors_.base_source != nullptr) (void)sensors_.base_source->Update(input_, input_.base);
    robot_controller_->Compute(input_, commands_);
  } else {
    joint_controller_->Compute(joints_, commands_);
  }
  SendCommands();
  ++stats_.cycles;
}

}  // namespace wbc::central
