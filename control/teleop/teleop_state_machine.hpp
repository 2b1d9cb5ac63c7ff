#pragma once
// The teleoperation state machine (Penco et al., in Ivaldi 2019's slides,
// "Finite state machine"), five states:
//   idle                    the controller is initialised; the robot holds
//                           its posture until the stream starts;
//   double support          balancing on both feet, the CoM projection from
//                           the retargeting (corrected), feet in place, until
//                           walking is detected and the robot's walk starts;
//   walking double support  walking: the CoM moves between the feet;
//   foot lift-off           the CoM over the stance foot, the swing foot
//                           lifting and moving forward (first half of the swing);
//   foot touch-down         the swing foot going down to its foothold
//                           (second half); then stance and swing switch.
// Retargeted joint positions stream in every state but idle. The walking
// states follow the walker's phases (it owns the feet and the CoM while it
// walks); the machine names them and selects the task set of each (the
// stack differs in double support, for mobility, and walking, for
// stability). A stale stream never moves the robot out of idle, and in
// double support makes the robot hold (the caller ramps to the safe posture).
#include <array>
#include <cstdint>

namespace wbc::teleop {

enum class TeleopState : std::uint8_t { kIdle, kDoubleSupport, kWalkingDoubleSupport, kFootLiftoff, kFootTouchdown };
inline constexpr int kNumTeleopStates = 5;
const char* ToString(TeleopState state);

/// What the walker reports each tick.
enum class WalkerPhase : std::uint8_t { kStanding, kDoubleSupport, kSingleSupport };

struct TeleopStateInputs {
  bool stream_fresh = false;
  WalkerPhase walker = WalkerPhase::kStanding;
  double swing_progress = 0.0;  ///< [0, 1] through the single support
};

struct TeleopStateStatistics {
  std::array<uint64_t, kNumTeleopStates> ticks_in{};
  uint64_t transitions = 0;
  uint64_t steps_completed = 0;   ///< touch-down -> walking double support
  uint64_t hold_ticks = 0;        ///< double support with a stale stream
};

class TeleopStateMachine {
 public:
  /// Returns the state after this tick.
  TeleopState Tick(const TeleopStateInputs& in);
  TeleopState State() const { return state_; }
  bool Holding() const { return holding_; }
  bool Changed() const { return changed_; }
  const TeleopStateStatistics& Statistics() const { return stats_; }

 private:
  void Go(TeleopState next);
  TeleopState state_ = TeleopState::kIdle;
  bool holding_ = false;
  bool changed_ = false;
  TeleopStateStatistics stats_{};
};

// Task sets: for each state, how the whole-body controller's tasks are set
// (enabled, weight, priority level). Plain data, read from the teleop
// configuration (boards/default_robot/teleop_controller.yaml).
inline constexpr int kMaxTaskSettings = 12;
inline constexpr int kTaskNameChars = 32;

struct TaskSetting {
  std::array<char, kTaskNameChars> task{};  ///< the controller task's name
  bool enabled = true;
  double weight = 1.0;
  int level = 0;
};

struct TaskSet {
  std::array<TaskSetting, kMaxTaskSettings> settings{};
  int count = 0;
};

struct TeleopTaskSets {
  std::array<TaskSet, kNumTeleopStates> by_state{};
  const TaskSet& For(TeleopState s) const { return by_state[static_cast<std::size_t>(s)]; }
};

/// Applies a task set through `apply(name, enabled, weight, level)` (the
/// controller's setter); the number of settings the controller refused.
template <class Apply>
int ApplyTaskSet(const TaskSet& set, Apply&& apply) {
  int refused = 0;
  for (int i = 0; i < set.count; ++i) {
    const TaskSetting& s = set.settings[static_cast<std::size_t>(i)];
    if (!apply(s.task.data(), s.enabled, s.weight, s.level)) ++refused;
  }
  return refused;
}

}  // namespace wbc::teleop
