#include "control/teleop/synthetic_motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace wbc::teleop {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// 0 -> 1 with zero slope at both ends.
double SmoothStep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}
/// 0 -> 1 -> 0 over s in [0, 1], flat at both ends.
double Bump(double s) { return 0.5 - 0.5 * std::cos(2.0 * kPi * std::clamp(s, 0.0, 1.0)); }
/// Ramps in over the first `edge` of [0, 1], holds 1, ramps out over the last `edge`.
double Envelope(double s, double edge) {
  return SmoothStep(s / edge) * SmoothStep((1.0 - s) / edge);
}

void SetJoint(HumanMotionFrame& f, HumanJoint j, double pitch, double roll, double yaw) {
  f.q_parent_child[static_cast<std::size_t>(Index(j))] = QuaternionFromEulerYxz(pitch, roll, yaw);
}

/// The N-pose, arms slightly away from the body.
HumanMotionFrame NPose(const HumanBody& b) {
  HumanMotionFrame f;
  f.p_W_pelvis = {0.0, 0.0, b.pelvis_height_m};
  f.p_W_left_foot = {0.0, b.half_feet_distance_m, b.ankle_height_m};
  f.p_W_right_foot = {0.0, -b.half_feet_distance_m, b.ankle_height_m};
  f.p_W_com = {0.0, 0.0, b.pelvis_height_m + b.com_above_pelvis_m};
  SetJoint(f, HumanJoint::kLeftShoulder, 0.0, 0.1, 0.0);
  SetJoint(f, HumanJoint::kRightShoulder, 0.0, -0.1, 0.0);
  SetJoint(f, HumanJoint::kLeftElbow, -0.1, 0.0, 0.0);
  SetJoint(f, HumanJoint::kRightElbow, -0.1, 0.0, 0.0);
  return f;
}

/// Legs bent so the hips are `depth` lower; the pelvis moves back and the
/// trunk leans forward, which keeps the CoM over the feet as a person does.
void ApplySquat(const HumanBody& b, double depth, HumanMotionFrame& f) {
  const double cos_half = std::clamp((b.leg_length_m - depth) / b.leg_length_m, 0.3, 1.0);
  const double theta = std::acos(cos_half);  // thigh and shank each tilt by theta
  for (const auto side : {0, 1}) {
    SetJoint(f, side == 0 ? HumanJoint::kLeftHip : HumanJoint::kRightHip, -theta - 0.3 * theta, 0.0, 0.0);
    SetJoint(f, side == 0 ? HumanJoint::kLeftKnee : HumanJoint::kRightKnee, 2.0 * theta, 0.0, 0.0);
    SetJoint(f, side == 0 ? HumanJoint::kLeftAnkle : HumanJoint::kRightAnkle, -theta + 0.3 * theta, 0.0, 0.0);
  }
  SetJoint(f, HumanJoint::kL5S1, 0.15 * theta, 0.0, 0.0);
  SetJoint(f, HumanJoint::kL4L3, 0.15 * theta, 0.0, 0.0);
  f.p_W_pelvis.z() -= depth;
  f.p_W_pelvis.x() -= 0.3 * depth;
  f.p_W_com.z() -= depth;
}

}  // namespace

const char* ToString(MotionSegmentKind kind) {
  switch (kind) {
    case MotionSegmentKind::kStill: return "still";
    case MotionSegmentKind::kWave: return "wave";
    case MotionSegmentKind::kSquat: return "squat";
    case MotionSegmentKind::kArmsUp: return "arms_up";
    case MotionSegmentKind::kSteps: return "steps";
    case MotionSegmentKind::kReachForward: return "reach_forward";
  }
  return "unknown";
}

bool ParseMotionSegmentKind(const char* name, MotionSegmentKind& kind) {
  for (const auto k : {MotionSegmentKind::kStill, MotionSegmentKind::kWave, MotionSegmentKind::kSquat,
                       MotionSegmentKind::kArmsUp, MotionSegmentKind::kSteps, MotionSegmentKind::kReachForward}) {
    if (std::strcmp(name, ToString(k)) == 0) {
      kind = k;
      return true;
    }
  }
  return false;
}

bool SyntheticMotion::Add(const MotionSegment& segment) {
  if (count_ >= kMaxMotionSegments || !(segment.duration_s > 0.0) || segment.repetitions < 1) return false;
  segments_[static_cast<std::size_t>(count_++)] = segment;
  return true;
}

double SyntheticMotion::Duration() const {
  double d = 0.0;
  for (int i = 0; i < count_; ++i) d += segments_[static_cast<std::size_t>(i)].duration_s;
  return d;
}

int SyntheticMotion::StepsCompletedBy(double t) const {
  int steps = 0;
  double start = 0.0;
  for (int i = 0; i < count_; ++i) {
    const MotionSegment& s = segments_[static_cast<std::size_t>(i)];
    if (s.kind == MotionSegmentKind::kSteps) {
      const double per_step = s.duration_s / s.repetitions;
      const double done = std::floor((t - start) / per_step + 1e-9);
      steps += static_cast<int>(std::clamp(done, 0.0, static_cast<double>(s.repetitions)));
    }
    start += s.duration_s;
  }
  return steps;
}

HumanMotionFrame SyntheticMotion::Frame(double t) const {
  const HumanBody& b = body_;
  HumanMotionFrame f = NPose(b);
  t = std::clamp(t, 0.0, Duration());
  f.time_s = t;
  double start = 0.0;
  double advance_x = 0.0;  // where earlier step segments left the feet
  for (int i = 0; i < count_; ++i) {
    const MotionSegment& seg = segments_[static_cast<std::size_t>(i)];
    const double s = (t - start) / seg.duration_s;  // progress in this segment
    if (seg.kind == MotionSegmentKind::kSteps) {
      // Steps alternate left, right, ...: the first and last move a foot by
      // one step length (from and to feet side by side), the others by two.
      const double length = seg.amplitude > 0.0 ? seg.amplitude : 0.25;
      const int n = seg.repetitions;
      const double per_step = seg.duration_s / n;
      double foot_x[2] = {advance_x, advance_x};  // left, right
      double lift[2] = {0.0, 0.0};
      double com_y = 0.0;
      for (int k = 0; k < n; ++k) {
        const double local = std::clamp((t - start - k * per_step) / per_step, 0.0, 1.0);
        const int swing = k % 2;  // 0: left swings
        const double move = (k == 0 || k == n - 1) ? (n == 1 ? 0.0 : length) : 2.0 * length;
        // 25 % shift onto the stance foot, 50 % swing, 25 % back to the middle.
        const double swing_s = std::clamp((local - 0.25) / 0.5, 0.0, 1.0);
        foot_x[swing] += move * SmoothStep(swing_s);
        if (swing_s > 0.0 && swing_s < 1.0) lift[swing] = 0.06 * std::sin(kPi * swing_s);
        if (local > 0.0 && local < 1.0) {
          const double stance_y = swing == 0 ? -b.half_feet_distance_m : b.half_feet_distance_m;
          com_y = 0.7 * stance_y * Bump(local);
        }
      }
      if (t > start) {
        f.p_W_left_foot.x() = foot_x[0];
        f.p_W_right_foot.x() = foot_x[1];
        f.p_W_left_foot.z() += lift[0];
        f.p_W_right_foot.z() += lift[1];
        const double mid_x = 0.5 * (foot_x[0] + foot_x[1]);
        f.p_W_pelvis.x() = mid_x;
        f.p_W_com.x() = mid_x;
        f.p_W_pelvis.y() = 0.8 * com_y;
        f.p_W_com.y() = com_y;
        // Arms swing against the legs.
        const double swing_arm = 0.25 * (foot_x[0] - foot_x[1]) / length;
        SetJoint(f, HumanJoint::kLeftShoulder, swing_arm, 0.1, 0.0);
        SetJoint(f, HumanJoint::kRightShoulder, -swing_arm, -0.1, 0.0);
      }
      advance_x += (n == 1 ? 0.0 : length * (n - 1));
      if (t > start + seg.duration_s) {
        f.p_W_left_foot.x() = f.p_W_right_foot.x() = f.p_W_pelvis.x() = f.p_W_com.x() = advance_x;
      }
      start += seg.duration_s;
      continue;
    }
    if (s <= 0.0 || s >= 1.0) {
      start += seg.duration_s;
      continue;
    }
    const double env = Envelope(s, 0.2);
    switch (seg.kind) {
      case MotionSegmentKind::kStill: break;
      case MotionSegmentKind::kWave: {
        // Right arm up to the side, forearm up, waving about the upper arm.
        const double wave = std::sin(2.0 * kPi * seg.repetitions * s);
        SetJoint(f, HumanJoint::kRightShoulder, -0.2 * env, -(0.1 + 1.3 * env), 0.5 * env * wave);
        SetJoint(f, HumanJoint::kRightElbow, -0.1 - 1.2 * env, 0.0, 0.0);
        SetJoint(f, HumanJoint::kC1Head, 0.0, 0.0, -0.3 * env);
        break;
      }
      case MotionSegmentKind::kSquat: {
        const double depth = seg.amplitude > 0.0 ? seg.amplitude : 0.25;
        const double local = std::fmod(s * seg.repetitions, 1.0);
        ApplySquat(b, depth * Bump(local), f);
        SetJoint(f, HumanJoint::kLeftShoulder, -0.8 * Bump(local), 0.1, 0.0);  // arms forward for balance
        SetJoint(f, HumanJoint::kRightShoulder, -0.8 * Bump(local), -0.1, 0.0);
        break;
      }
      case MotionSegmentKind::kArmsUp: {
        const double local = std::fmod(s * seg.repetitions, 1.0);
        const double up = Bump(local);
        SetJoint(f, HumanJoint::kLeftShoulder, -2.6 * up, 0.1, 0.0);
        SetJoint(f, HumanJoint::kRightShoulder, -2.6 * up, -0.1, 0.0);
        SetJoint(f, HumanJoint::kLeftElbow, -0.1 - 0.2 * up, 0.0, 0.0);
        SetJoint(f, HumanJoint::kRightElbow, -0.1 - 0.2 * up, 0.0, 0.0);
        f.p_W_com.z() += 0.03 * up;
        break;
      }
      case MotionSegmentKind::kReachForward: {
        // Arms forward, trunk bending over, hips back less than the trunk
        // goes forward: the CoM ends up over the toes, ahead of the ankles.
        const double advance = seg.amplitude > 0.0 ? seg.amplitude : 0.15;
        const double bend = 0.6 * env;
        SetJoint(f, HumanJoint::kL5S1, 0.5 * bend, 0.0, 0.0);
        SetJoint(f, HumanJoint::kL4L3, 0.3 * bend, 0.0, 0.0);
        SetJoint(f, HumanJoint::kL1T12, 0.2 * bend, 0.0, 0.0);
        SetJoint(f, HumanJoint::kLeftShoulder, -1.5 * env, 0.1, 0.0);
        SetJoint(f, HumanJoint::kRightShoulder, -1.5 * env, -0.1, 0.0);
        SetJoint(f, HumanJoint::kLeftAnkle, 0.15 * env, 0.0, 0.0);
        SetJoint(f, HumanJoint::kRightAnkle, 0.15 * env, 0.0, 0.0);
        f.p_W_com.x() += advance * env;
        f.p_W_pelvis.x() += 0.3 * advance * env;
        f.p_W_com.z() -= 0.05 * env;
        break;
      }
      case MotionSegmentKind::kSteps: break;
    }
    start += seg.duration_s;
  }
  // Segments after a steps segment act relative to where it left the feet
  // (it set the positions to its end point above).
  return f;
}

}  // namespace wbc::teleop
