#pragma once
// The central firmware's fault monitor: runs once per cycle after ReadStates
// and turns what the cycle saw into per-joint health bits (the controller's
// input) and into detection events with the cycle they were first seen.
//
// What is detected, how, and the documented safe reaction (docs/simulator.md):
//  kBoardSilent    a joint that had answered is stale (no valid state for
//                  stale_periods bus periods). Reaction: the controller
//                  commands that joint damping (it is not used for control);
//                  the board itself drops to damping after its command
//                  timeout if it is alive but unheard.
//  kFramesLost     a joint whose reply is missing in a command period
//                  (dropped frames; the 4-bit counter tolerates short gaps,
//                  so they are not rejections). Reaction: the last valid
//                  state is used until the joint goes stale.
//  kFramesRejected state frames rejected (CRC, length, range, counter):
//                  corrupted frames. Reaction: never applied, counted.
//  kJointSensor    a state frame carries kFaultSensor / kFaultNonFinite: the
//                  board caught a NaN or a sensor error and disabled its
//                  output. Reaction: joint marked, commanded damping.
//  kStuckEncoder   a joint's position is bit-identical and its velocity
//                  exactly zero for kStuckStates consecutive new states: the
//                  simulated (and any real) encoder noise makes a live
//                  reading move by a count well within that. Reaction: the
//                  joint is commanded damping (a PD on a frozen reading pushes
//                  without bound).
//  kImuInvalid / kSoleFtInvalid   a sample that is missing, flagged invalid
//                  or non-finite. Reaction: passed on with valid = false;
//                  controllers must not use it.
//  kBusOff         a bus controller of the central is bus-off. Reaction:
//                  sends on it fail (counted, never waited for); the node
//                  recovers after 128 x 11 recessive bits; meanwhile its
//                  joints' boards time out to damping.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "firmware/central/robot_controller.hpp"
#include "hal/can_bus.hpp"

namespace wbc::central {

enum class FaultKind : uint8_t {
  kBoardSilent, kFramesLost, kFramesRejected, kJointSensor, kStuckEncoder, kImuInvalid, kSoleFtInvalid, kBusOff,
};
inline constexpr int kFaultKindCount = 8;
const char* FaultKindName(FaultKind kind);

struct FaultEvent {
  FaultKind kind;
  int subject;        ///< joint index, bus index, sole index; -1 for the IMU
  uint64_t cycle;     ///< first cycle it was detected
};

class FaultMonitor {
 public:
  static constexpr uint32_t kStuckStates = 50;
  static constexpr size_t kMaxEvents = 256;  ///< later events are counted, not stored

  void Configure(size_t joints, size_t buses);
  /// joint_bus[i], bus_divider[b] (cycles per command period) from the cycle.
  void Update(uint64_t cycle, const std::vector<JointSnapshot>& joints, const std::vector<size_t>& joint_bus,
              const std::vector<uint32_t>& bus_divider, const std::vector<hal::CanBus*>& buses,
              uint32_t rejected_total, RobotInput& input);
  const std::vector<uint8_t>& Health() const { return health_; }
  const std::vector<FaultEvent>& Events() const { return events_; }
  uint64_t EventsNotStored() const { return events_not_stored_; }
  uint64_t MissedReplies() const { return missed_replies_; }

 private:
  /// Records a (kind, subject) once per episode: again only after it cleared.
  void Raise(FaultKind kind, int subject, uint64_t cycle, bool active, std::vector<uint8_t>& latch, size_t slot);

  std::vector<uint8_t> health_;
  std::vector<uint64_t> last_seen_cycle_;
  std::vector<float> last_position_;
  std::vector<uint32_t> same_count_;
  std::vector<uint8_t> was_fresh_;
  std::vector<uint8_t> latch_silent_, latch_lost_, latch_sensor_, latch_stuck_, latch_bus_;
  std::vector<uint8_t> latch_misc_;  // [0] rejected, [1] imu, [2..3] soles
  std::vector<FaultEvent> events_;
  uint64_t events_not_stored_ = 0;
  uint64_t missed_replies_ = 0;
  uint32_t last_rejected_ = 0;
  bool imu_seen_ = false;  ///< a valid IMU sample arrived once (its later absence is a fault)
  bool sole_seen_[kSoleCount] = {false, false};
};

}  // namespace wbc::central
