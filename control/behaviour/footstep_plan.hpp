#pragma once
// The footstep-plan input of the step behaviour (Hopkins et al. 2015, IV-B:
// "desired foothold poses and step durations from a high-level footstep
// planner"): plain data with a fixed capacity, so a plan can be received,
// stored and replaced in the control loop without the heap.
//
// Step k: the transfer (double support, the CoP moving onto the stance
// foot) lasts transfer_duration_s, then the swing foot lifts off and lands
// on p_WSole/q_WSole after swing_duration_s (single support), rising
// swing_apex_m above the higher of its start and end heights. After the
// last step, final_transfer_duration_s of double support brings the CoP to
// the middle of the feet.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

namespace wbc::behaviour {

enum class Foot : std::uint8_t { kLeft = 0, kRight = 1 };
inline constexpr Foot Other(Foot f) { return f == Foot::kLeft ? Foot::kRight : Foot::kLeft; }
inline constexpr int Index(Foot f) { return static_cast<int>(f); }

/// A sole pose in the world: the sole frame's origin and orientation.
struct SolePose {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_W = Eigen::Quaterniond::Identity();
};

struct Footstep {
  Foot swing_foot = Foot::kLeft;
  SolePose target;                    // the foothold
  double transfer_duration_s = 0.5;   // double support before the swing
  double swing_duration_s = 1.0;      // single support
  double swing_apex_m = 0.05;
};

inline constexpr int kMaxFootsteps = 64;

struct FootstepPlan {
  std::array<Footstep, kMaxFootsteps> steps{};
  int num_steps = 0;
  double final_transfer_duration_s = 1.0;

  /// False (plan unchanged) when full.
  bool Push(const Footstep& step) {
    if (num_steps >= kMaxFootsteps) return false;
    steps[static_cast<std::size_t>(num_steps++)] = step;
    return true;
  }
  const Footstep& operator[](int i) const { return steps[static_cast<std::size_t>(i)]; }
};

/// The feet at the start of a plan.
struct StanceFeet {
  std::array<SolePose, 2> sole;  // indexed by Index(Foot)
};

/// Parameters of the generated plans.
struct GaitTiming {
  double transfer_duration_s = 0.7;
  double swing_duration_s = 2.8;
  double swing_apex_m = 0.09;
  double final_transfer_duration_s = 1.5;
  double stance_width_m = 0.2;  // lateral distance between the sole origins
};

enum class PlanCheck : std::uint8_t {
  kOk,
  kEmpty,
  kTooManySteps,
  kNonFinite,
  kBadDuration,      // a duration not positive
  kBadApex,          // negative apex
  kBadOrientation,   // quaternion not unit within 1e-6
  kSameFootTwice,    // the same foot swings twice in a row (the other never lands)
};
const char* ToString(PlanCheck check);

/// Validates a plan (every step finite, positive durations, unit quaternions,
/// alternating feet); index of the first bad step in *bad_step.
PlanCheck CheckPlan(const FootstepPlan& plan, int* bad_step = nullptr);

/// Walk `num_steps` steps of `stride_m` straight ahead (negative: backwards)
/// along the stance's heading; each step puts the swing foot stride_m ahead
/// of the other foot, the last one lands beside it. First swing foot: left.
/// False when num_steps is outside [1, kMaxFootsteps].
bool WalkStraight(const StanceFeet& start, int num_steps, double stride_m, const GaitTiming& timing,
                  FootstepPlan& plan);

/// Side-step `num_pairs` times by `step_m` (positive: to the left): the foot
/// on the side of motion steps out, the other closes to stance_width_m.
bool WalkSideways(const StanceFeet& start, int num_pairs, double step_m, const GaitTiming& timing,
                  FootstepPlan& plan);

/// Turn in place by `angle_rad` (positive: left, about the vertical through
/// the middle of the feet) in pairs of steps of at most `max_step_rad`.
bool TurnInPlace(const StanceFeet& start, double angle_rad, double max_step_rad, const GaitTiming& timing,
                 FootstepPlan& plan);

/// Yaw of a sole about the world vertical.
double Yaw(const Eigen::Quaterniond& q);
/// The frame between the feet: position the mean, yaw the mean heading.
SolePose MidFeet(const SolePose& a, const SolePose& b);

}  // namespace wbc::behaviour
