#pragma once
// A parametric human motion for tests and demos, after the sequences of the
// teleoperation slides (Ivaldi 2019, Penco et al.): waving, squats, lifting
// both arms, four steps forward, and a forward reach whose CoM goes past
// the ankles towards the toes (the motion that needs the ZMP correction).
// Segments play one after the other, each starting and ending in the
// N-pose (lowered arms, feet under the hips), eased in and out with a
// smooth step so velocities are continuous. Frame(t) is a pure function of
// t: no state, no heap; the skeleton geometry is the HumanBody below.
#include <array>
#include <cstddef>

#include "control/teleop/human_skeleton.hpp"

namespace wbc::teleop {

enum class MotionSegmentKind { kStill, kWave, kSquat, kArmsUp, kSteps, kReachForward };
const char* ToString(MotionSegmentKind kind);
/// False when `name` is none of still, wave, squat, arms_up, steps, reach_forward.
bool ParseMotionSegmentKind(const char* name, MotionSegmentKind& kind);

struct MotionSegment {
  MotionSegmentKind kind = MotionSegmentKind::kStill;
  double duration_s = 1.0;
  int repetitions = 1;        ///< waves, squats, arm lifts; steps: the number of steps
  double amplitude = 0.0;     ///< squat depth (m), step length (m), reach CoM advance (m); 0: default
};

/// The operator's body in the N-pose (metres, W frame, feet symmetric about x).
struct HumanBody {
  double pelvis_height_m = 0.95;
  double ankle_height_m = 0.08;
  double half_feet_distance_m = 0.10;
  double com_above_pelvis_m = 0.02;
  double leg_length_m = 0.87;  ///< hip to ankle
};

inline constexpr int kMaxMotionSegments = 16;

class SyntheticMotion {
 public:
  SyntheticMotion() = default;
  /// False when there are more than kMaxMotionSegments or a duration is not positive.
  bool Add(const MotionSegment& segment);
  void SetBody(const HumanBody& body) { body_ = body; }
  const HumanBody& Body() const { return body_; }
  double Duration() const;
  int NumSegments() const { return count_; }
  const MotionSegment& Segment(int i) const { return segments_[static_cast<std::size_t>(i)]; }
  /// The sample at time t (clamped to [0, Duration()]).
  HumanMotionFrame Frame(double t) const;
  /// Steps completed by time t (the steps segments only), for tests.
  int StepsCompletedBy(double t) const;

 private:
  std::array<MotionSegment, kMaxMotionSegments> segments_{};
  int count_ = 0;
  HumanBody body_{};
};

}  // namespace wbc::teleop
