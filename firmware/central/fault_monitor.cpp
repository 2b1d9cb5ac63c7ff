#include "firmware/central/fault_monitor.hpp"

#include <cmath>

#include "firmware/central/central_cycle.hpp"

namespace wbc::central {

const char* FaultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kBoardSilent: return "board_silent";
    case FaultKind::kFramesLost: return "frames_lost";
    case FaultKind::kFramesRejected: return "frames_rejected";
    case FaultKind::kJointSensor: return "joint_sensor";
    case FaultKind::kStuckEncoder: return "stuck_encoder";
    case FaultKind::kImuInvalid: return "imu_invalid";
    case FaultKind::kSoleFtInvalid: return "sole_ft_invalid";
    case FaultKind::kBusOff: return "bus_off";
  }
  return "unknown";
}

void FaultMonitor::Configure(size_t joints, size_t buses) {
  health_.assign(joints, kJointHealthy);
  last_seen_cycle_.assign(joints, 0);
  last_position_.assign(joints, 0.0f);
  same_count_.assign(joints, 0);
  was_fresh_.assign(joints, 0);
  latch_silent_.assign(joints, 0);
  latch_lost_.assign(joints, 0);
  latch_sensor_.assign(joints, 0);
  latch_stuck_.assign(joints, 0);
  latch_bus_.assign(buses, 0);
  latch_misc_.assign(4, 0);
  events_.clear();
  events_.reserve(kMaxEvents);
}

void FaultMonitor::Raise(FaultKind kind, int subject, uint64_t cycle, bool active, std::vector<uint8_t>& latch,
                         size_t slot) {
  if (!active) {
    latch[slot] = 0;
    return;
  }
  if (latch[slot] != 0) return;
  latch[slot] = 1;
  if (events_.size() < kMaxEvents) {
    events_.push_back({kind, subject, cycle});
  } else {
    ++events_not_stored_;
  }
}

namespace {
bool Finite3(const float* x) { return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]); }
}  // namespace

void FaultMonitor::Update(uint64_t cycle, const std::vector<JointSnapshot>& joints, const std::vector<size_t>& joint_bus,
                          const std::vector<uint32_t>& bus_divider, const std::vector<hal::CanBus*>& buses,
                          uint32_t rejected_total, RobotInput& input) {
  for (size_t i = 0; i < joints.size(); ++i) {
    const JointSnapshot& j = joints[i];
    uint8_t h = kJointHealthy;
    if (j.ever_received && !j.fresh) h |= kJointStale;
    const bool new_state = j.ever_received && j.last_valid_cycle != last_seen_cycle_[i];
    // One reply per command period: at each command cycle of its bus, a joint
    // that has answered before must have answered since the previous one.
    const uint32_t divider = bus_divider[joint_bus[i]];
    bool lost = false;
    if (j.ever_received && cycle >= divider && cycle % divider == 0 && j.last_valid_cycle + divider < cycle) {
      ++missed_replies_;
      lost = true;
    }
    if (new_state) {
      if (j.state.position_rad == last_position_[i] && j.state.velocity_rad_per_s == 0.0f) {
        if (same_count_[i] < kStuckStates) ++same_count_[i];
      } else {
        same_count_[i] = 0;
      }
      last_position_[i] = j.state.position_rad;
      last_seen_cycle_[i] = j.last_valid_cycle;
    }
    if (same_count_[i] >= kStuckStates) h |= kJointStuckEncoder;
    if (j.fresh && (j.state.fault_bits & (hal::kFaultSensor | hal::kFaultNonFinite)) != 0) h |= kJointSensorFault;
    health_[i] = h;
    const int subject = static_cast<int>(i);
    Raise(FaultKind::kBoardSilent, subject, cycle, was_fresh_[i] != 0 && (h & kJointStale) != 0, latch_silent_, i);
    if (lost) Raise(FaultKind::kFramesLost, subject, cycle, true, latch_lost_, i);
    Raise(FaultKind::kJointSensor, subject, cycle, (h & kJointSensorFault) != 0, latch_sensor_, i);
    Raise(FaultKind::kStuckEncoder, subject, cycle, (h & kJointStuckEncoder) != 0, latch_stuck_, i);
    if (j.fresh) was_fresh_[i] = 1;
  }
  Raise(FaultKind::kFramesRejected, -1, cycle, rejected_total != last_rejected_, latch_misc_, 0);
  last_rejected_ = rejected_total;
  for (size_t b = 0; b < buses.size(); ++b) {
    Raise(FaultKind::kBusOff, static_cast<int>(b), cycle, buses[b]->ErrorState() == hal::CanErrorState::kBusOff,
          latch_bus_, b);
  }
  // A sensor that delivered once and now has no valid sample (its frames
  // rejected or stale: sensor_receiver.hpp) is as invalid as a NaN one.
  if (input.imu.valid) {
    const hal::ImuSample& s = input.imu;
    const bool finite = Finite3(s.angular_velocity_I_rad_per_s) && Finite3(s.specific_force_I_m_per_s2) &&
                        std::isfinite(s.orientation_WI_xyzw[0]) && std::isfinite(s.orientation_WI_xyzw[1]) &&
                        std::isfinite(s.orientation_WI_xyzw[2]) && std::isfinite(s.orientation_WI_xyzw[3]);
    if (!finite) input.imu.valid = false;
    Raise(FaultKind::kImuInvalid, -1, cycle, !finite, latch_misc_, 1);
    if (finite) imu_seen_ = true;
  } else if (imu_seen_) {
    Raise(FaultKind::kImuInvalid, -1, cycle, true, latch_misc_, 1);
  }
  for (int k = 0; k < kSoleCount; ++k) {
    hal::WrenchSample& w = input.sole_wrench[k];
    if (!w.valid) {
      if (sole_seen_[k]) Raise(FaultKind::kSoleFtInvalid, k, cycle, true, latch_misc_, static_cast<size_t>(2 + k));
      continue;
    }
    const bool finite = Finite3(w.force_S_N) && Finite3(w.torque_S_Nm);
    if (!finite) w.valid = false;
    Raise(FaultKind::kSoleFtInvalid, k, cycle, !finite, latch_misc_, static_cast<size_t>(2 + k));
    if (finite) sole_seen_[k] = true;
  }
  input.joint_health = &health_;
}

}  // namespace wbc::central
