#pragma once
// One cycle of the central controller. THE ORDER (documented here and only
// here; docs/readme-hal.md quotes it):
//   1. ReadStates    drain every bus; each state frame is validated
//                    (identifier → joint, format, length, CRC, ranges,
//                    sequence counter; for MIT-mode replies length, format
//                    and motor id) and either updates that joint's state or
//                    is counted as rejected; joints whose last valid state is
//                    older than `stale_periods` bus periods are flagged stale.
//                    Frames of the configured sensor boards (can.buses[].
//                    sensors: IMU, sole F/T) go to their receivers
//                    (sensor_receiver.hpp: format, CRC, finiteness, range,
//                    counter, age); a sensor the bus carries is read from
//                    there, not from CentralSensors.
//   2. Monitor       the fault monitor (fault_monitor.hpp) turns what was
//                    read (and the IMU / sole F/T samples, the buses' error
//                    states) into per-joint health bits and detection events.
//   3. Compute       the controller maps the joint states to joint commands:
//                    a JointController (joint states only; the
//                    PlaceholderHoldController below), or a RobotController
//                    (robot_controller.hpp: joints, IMU, sole F/T, time,
//                    health, base state) such as PostureHoldController.
//   4. SendCommands  every command of a bus whose period has come (a bus at
//                    rate_hz below the cycle rate is served every
//                    cycle_rate / rate_hz cycles) is encoded with its joint's
//                    counter and queued without blocking; a full queue or a
//                    bus-off controller is counted, never waited for.
// The real-time loop (central_main.cpp) calls RunCycle once per period,
// right after the periodic timer wakes it.
#include <cstdint>
#include <string>
#include <vector>

#include "firmware/central/fault_monitor.hpp"
#include "firmware/central/robot_controller.hpp"
#include "firmware/protocol/can_config.hpp"
#include "firmware/protocol/joint_codec.hpp"
#include "firmware/protocol/mit_codec.hpp"
#include "firmware/protocol/sensor_receiver.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/joint_types.hpp"

namespace wbc::central {

struct JointSnapshot {
  hal::JointState state;
  bool fresh = false;            ///< a valid state within stale_cycles
  uint64_t last_valid_cycle = 0;
  bool ever_received = false;
};

class JointController {
 public:
  virtual ~JointController() = default;
  /// commands.size() == joints.size(), fixed at start-up.
  virtual void Compute(const std::vector<JointSnapshot>& joints, std::vector<hal::JointCommand>& commands) = 0;

 protected:
  JointController() = default;
  JointController(const JointController&) = default;
  JointController& operator=(const JointController&) = default;
};

/// PLACEHOLDER CONTROLLER, not a robot controller: it stands in until the
/// whole-body controller exists. Each joint holds the first position it
/// reported, with fixed impedance gains; a joint not heard from gets a
/// damping command.
class PlaceholderHoldController final : public JointController {
 public:
  PlaceholderHoldController(float stiffness_Nm_per_rad, float damping_Nms_per_rad)
      : stiffness_(stiffness_Nm_per_rad), damping_(damping_Nms_per_rad) {}
  void Compute(const std::vector<JointSnapshot>& joints, std::vector<hal::JointCommand>& commands) override;

 private:
  float stiffness_;
  float damping_;
  std::vector<float> hold_position_;
  std::vector<bool> captured_;
};

struct CentralStatistics {
  uint64_t cycles = 0;
  uint64_t states_accepted = 0;
  protocol::RejectCounters states_rejected;
  uint64_t unknown_identifiers = 0;  ///< frames no joint on that bus owns (also in states_rejected as kWrongId)
  uint64_t commands_sent = 0;
  uint64_t send_failures = 0;
  uint64_t stale_joint_cycles = 0;   ///< sum over cycles of joints flagged stale
  uint64_t sensor_frames_accepted = 0;  ///< IMU and F/T frames, all sensor boards
  protocol::SensorRejectCounters sensor_frames_rejected;  ///< by reason, all sensor boards
};

class CentralCycle {
 public:
  /// One CanBus per configured bus, same order as config.buses.
  /// A joint is stale when its bus has sent `stale_periods` commands since its
  /// last valid state.
  CentralCycle(const protocol::CanConfig& config, std::vector<hal::CanBus*> buses, JointController& controller,
               double cycle_rate_hz = 1000.0, uint32_t stale_periods = 3);
  /// The same cycle driving a RobotController with the central's other
  /// sensors; `clock` (may be null: time = cycles x period) stamps the input.
  CentralCycle(const protocol::CanConfig& config, std::vector<hal::CanBus*> buses, RobotController& controller,
               const CentralSensors& sensors, const hal::MonotonicClock* clock, double cycle_rate_hz = 1000.0,
               uint32_t stale_periods = 3);
  void RunCycle();
  const FaultMonitor& Monitor() const { return monitor_; }
  /// What the RobotController was given in the last cycle.
  const RobotInput& LastInput() const { return input_; }
  const std::vector<uint32_t>& BusDividers() const { return bus_divider_; }
  const std::vector<JointSnapshot>& Joints() const { return joints_; }
  const std::vector<hal::JointCommand>& Commands() const { return commands_; }
  const CentralStatistics& Statistics() const { return stats_; }
  /// The bus-fed IMU / sole F/T receivers, null when no bus carries that sensor.
  const protocol::BusImu* BusImuReceiver() const { return imu_bus_ >= 0 ? &bus_imu_ : nullptr; }
  protocol::BusForceTorque* BusSoleForceTorque(int sole) {
    return sole >= 0 && sole < kSoleCount && ft_bus_[sole] >= 0 ? &bus_ft_[sole] : nullptr;
  }
  /// Flat index of a joint (bus order, then position on the bus), or -1.
  int JointIndex(const std::string& name) const;

 private:
  void ReadStates();
  void SendCommands();

  struct JointSlot {
    size_t bus;
    uint32_t command_id;
    uint32_t state_id;
    uint8_t command_counter = 0;
    protocol::SequenceChecker state_sequence{3};
    protocol::MitRanges mit_ranges;
  };
  void Initialise(double cycle_rate_hz);
  void GatherSensors();
  /// A frame no joint owns: true when a sensor board on bus `b` owns it (and it was offered).
  bool OfferToSensor(size_t b, const hal::CanFrame& frame);

  protocol::CanConfig config_;
  std::vector<hal::CanBus*> buses_;
  JointController* joint_controller_ = nullptr;
  RobotController* robot_controller_ = nullptr;
  CentralSensors sensors_;
  const hal::MonotonicClock* clock_ = nullptr;
  uint64_t period_ns_ = 1000000;
  FaultMonitor monitor_;
  RobotInput input_;
  std::vector<size_t> joint_bus_;
  uint32_t stale_periods_;
  std::vector<uint32_t> bus_divider_;  ///< cycles per command period, per bus
  std::vector<JointSlot> slots_;
  std::vector<JointSnapshot> joints_;
  std::vector<hal::JointCommand> commands_;
  CentralStatistics stats_;
  uint64_t now_ns_ = 0;  ///< this cycle's time (clock, or cycles x period)
  protocol::BusImu bus_imu_;
  int imu_bus_ = -1;
  protocol::BusForceTorque bus_ft_[kSoleCount];
  int ft_bus_[kSoleCount] = {-1, -1};
};

}  // namespace wbc::central
