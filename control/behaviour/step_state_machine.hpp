#pragma once
// The step controller state machine of Hopkins et al. 2015, Fig. 4 and
// IV-B.2:
//
//   double support --(preplanned transfer duration, swing foot unloaded)--> single support
//   single support --(heel strike: swing sole loaded, sole force sensing)--> double support
//   ... after the last step: a final double support, then done.
//
// Contact transitions use force ramps (ContactRamp): the trailing foot is
// unloaded over the last contact_ramp_s of double support and lifts off only
// when its ramp reached zero; a foot that lands is loaded over contact_ramp_s.
// A heel strike is accepted once the swing is at least
// heel_strike_earliest_fraction through (earlier loads are lift-off
// transients); it is reported as early, on time or late against the
// nominal swing duration (past that end the lower late_heel_strike_force_N
// applies: a foot that landed on its heel or toe edge carries little force at
// first), and a swing that is still unloaded
// late_wait_s after its nominal end reports kTouchdownMissed (the machine
// keeps waiting: the stance foot keeps balancing).
//
// Reactive toe-off (IV-B.2): if, in double support, the trailing leg's
// measured knee or ankle pitch leaves its soft limits, the heel contacts of
// that foot are shifted to the toe (kToeShifted, the CoP bound moves
// forward), then, toe_pivot_delay_s later, disabled (kToePivot: the foot
// pivots about its two toe contacts); when the toe pitch reaches its
// critical limit the output asks the swing-foot task to stop the rotation
// (hold_toe_pitch).
//
// Fixed-size state, no heap; the plan is copied at Start().
#include <array>
#include <cstdint>

#include "control/behaviour/contact_ramp.hpp"
#include "control/behaviour/footstep_plan.hpp"

namespace wbc::behaviour {

enum class StepPhase : std::uint8_t { kIdle, kDoubleSupport, kSingleSupport, kDone };
const char* ToString(StepPhase phase);

/// Which contact points of a foot the whole-body controller uses.
enum class ContactMode : std::uint8_t {
  kFull,        // the four sole corners
  kToeShifted,  // the two heel contacts moved to the toe (toe-off starting)
  kToePivot,    // heel contacts disabled: the foot pivots about the toe
  kSwing,       // no contact
};

/// In a toe-off: the heel unloading (kToeShifted) or lifted (kToePivot).
constexpr bool IsToeOff(ContactMode mode) { return mode == ContactMode::kToeShifted || mode == ContactMode::kToePivot; }

struct FootContact {
  ContactMode mode = ContactMode::kFull;
  double ramp = 1.0;  // scales the contact's admissible normal force, in [0, 1]
};

/// Bits of StepMachineOutput::events, set for the tick in which they happen.
enum StepEvent : std::uint32_t {
  kStepStart = 1u << 0,         // a double support (a step onset: replan the DCM) began
  kLiftOff = 1u << 1,
  kHeelStrikeEarly = 1u << 2,
  kHeelStrikeOnTime = 1u << 3,
  kHeelStrikeLate = 1u << 4,
  kTouchdownMissed = 1u << 5,
  kToeOffShift = 1u << 6,
  kToeOffPivot = 1u << 7,
  kFinished = 1u << 8,
  kRejectedInput = 1u << 9,
};

struct StepMachineConfig {
  double heel_strike_force_N = 150.0;
  // The threshold once the swing is past its nominal duration. Lower than
  // heel_strike_force_N because a late sole, still descending at 0.1-0.2 m/s
  // (the legs' actuators lag the swing reference by ~40 ms), lands on one
  // corner on stiff ground and comes off again: with converged ODE solvers the
  // first touch of walk_fast_1s peaked at 124 N and was lost at 150 N (the
  // robot fell 0.7 s later, docs/balance-walking.md, "A converged contact
  // solver"). Before the nominal end the higher threshold keeps mid-swing
  // scuffs out.
  double late_heel_strike_force_N = 60.0;
  double heel_strike_earliest_fraction = 0.5;
  double on_time_tolerance_s = 0.02;
  double contact_ramp_s = 0.15;
  double late_wait_s = 1.0;
  bool enable_toe_off = true;
  // Soft limits of the trailing leg (toe-off triggers outside [min, max]).
  double knee_soft_min_rad = 0.1;   // a nearly straight knee
  double knee_soft_max_rad = 2.4;
  double ankle_soft_min_rad = -0.6;
  double ankle_soft_max_rad = 0.6;
  double toe_pivot_delay_s = 0.05;
  double toe_pitch_critical_rad = 0.4;
};

struct StepMachineInput {
  double dt_s = 0.0;
  std::array<double, 2> sole_force_z_N{};  // measured vertical sole force, by Index(Foot)
  std::array<double, 2> knee_pitch_rad{};
  std::array<double, 2> ankle_pitch_rad{};
  std::array<double, 2> toe_pitch_rad{};   // foot pitch about the toe line (toe-off rotation)
};

struct StepMachineOutput {
  StepPhase phase = StepPhase::kIdle;
  int step = 0;              // the step whose transfer (DS) or swing (SS) runs; num_steps in the final DS
  Foot swing_foot = Foot::kLeft;  // in SS: the swinging foot; in DS: the foot that swings next
  double phase_time_s = 0.0;
  double phase_duration_s = 0.0;  // nominal
  std::array<FootContact, 2> contacts{};
  std::uint32_t events = 0;
  bool late = false;            // SS past its nominal duration
  bool hold_toe_pitch = false;  // toe pitch at its critical limit
};

class StepStateMachine {
 public:
  /// False (machine unchanged) when the plan fails CheckPlan.
  bool Start(const FootstepPlan& plan, const StepMachineConfig& config);
  /// One tick. Non-finite forces/joint angles count as "not loaded"/"inside
  /// the soft limits" (never trigger a transition) and raise kRejectedInput.
  void Tick(const StepMachineInput& input, StepMachineOutput& output);

  const FootstepPlan& Plan() const { return plan_; }
  /// Moves the foothold of a step whose swing has not started yet (the
  /// terrain seen at the last touchdown), or starts in this tick (kLiftOff);
  /// false (unchanged) for a step already swinging or done, or a non-finite
  /// or non-unit pose.
  bool SetFoothold(int step, const SolePose& target);
  /// Shortens (or sets) the swing of a step under the same rule as
  /// SetFoothold (a recovery step lands sooner: recovery_step.hpp); the
  /// heel-strike window and the late/missed logic follow the new duration.
  /// False (unchanged) for a step already swinging or done, or a duration
  /// not finite or <= 0.
  bool SetSwingDuration(int step, double swing_duration_s);
  /// The swing under way (single support) gets a new duration, counted from
  /// its lift-off and not before now, and a new foothold (a recovery step
  /// decided during the swing; the caller re-plans the swing trajectory).
  /// False (unchanged) outside single support or for bad values.
  bool RetargetSwing(double swing_duration_s, const SolePose& target);
  StepPhase Phase() const { return phase_; }
  std::uint32_t RejectedInputs() const { return rejected_; }

 private:
  void EnterDoubleSupport(std::uint32_t& events);
  double TransferDuration() const;
  void StartLandingRamp(std::size_t foot);

  FootstepPlan plan_{};
  StepMachineConfig config_{};
  StepPhase phase_ = StepPhase::kIdle;
  int step_ = 0;
  double time_ = 0.0;
  bool missed_reported_ = false;
  double toe_shift_time_ = -1.0;
  std::array<ContactMode, 2> mode_{ContactMode::kFull, ContactMode::kFull};
  std::array<ContactRamp, 2> ramp_{};
  std::uint32_t rejected_ = 0;
};

}  // namespace wbc::behaviour
