#include "control/behaviour/footstep_plan.hpp"

#include <cmath>
#include <numbers>

namespace wbc::behaviour {

const char* ToString(PlanCheck check) {
  switch (check) {
    case PlanCheck::kOk: return "ok";
    case PlanCheck::kEmpty: return "no steps";
    case PlanCheck::kTooManySteps: return "more steps than kMaxFootsteps";
    case PlanCheck::kNonFinite: return "a pose or duration is not finite";
    case PlanCheck::kBadDuration: return "a duration is not positive";
    case PlanCheck::kBadApex: return "negative swing apex";
    case PlanCheck::kBadOrientation: return "orientation quaternion is not unit";
    case PlanCheck::kSameFootTwice: return "the same foot swings twice in a row";
  }
  return "unknown";
}

PlanCheck CheckPlan(const FootstepPlan& plan, int* bad_step) {
  if (bad_step != nullptr) *bad_step = -1;
  if (plan.num_steps <= 0) return PlanCheck::kEmpty;
  if (plan.num_steps > kMaxFootsteps) return PlanCheck::kTooManySteps;
  if (!std::isfinite(plan.final_transfer_duration_s)) return PlanCheck::kNonFinite;
  if (!(plan.final_transfer_duration_s > 0.0)) return PlanCheck::kBadDuration;
  for (int i = 0; i < plan.num_steps; ++i) {
    const Footstep& s = plan[i];
    PlanCheck c = PlanCheck::kOk;
    if (!s.target.p_W.allFinite() || !s.target.q_W.coeffs().allFinite() || !std::isfinite(s.transfer_duration_s) ||
        !std::isfinite(s.swing_duration_s) || !std::isfinite(s.swing_apex_m)) {
      c = PlanCheck::kNonFinite;
    } else if (!(s.transfer_duration_s > 0.0) || !(s.swing_duration_s > 0.0)) {
      c = PlanCheck::kBadDuration;
    } else if (s.swing_apex_m < 0.0) {
      c = PlanCheck::kBadApex;
    } else if (std::abs(s.target.q_W.norm() - 1.0) > 1e-6) {
      c = PlanCheck::kBadOrientation;
    } else if (i > 0 && plan[i - 1].swing_foot == s.swing_foot) {
      c = PlanCheck::kSameFootTwice;
    }
    if (c != PlanCheck::kOk) {
      if (bad_step != nullptr) *bad_step = i;
      return c;
    }
  }
  return PlanCheck::kOk;
}

double Yaw(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

namespace {

Eigen::Quaterniond YawQuaternion(double yaw) { return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())); }

// The sole of `foot` placed at half the stance width beside a mid-feet frame.
SolePose Beside(const SolePose& mid, Foot foot, double width) {
  const double side = foot == Foot::kLeft ? 0.5 : -0.5;
  SolePose s;
  s.q_W = mid.q_W;
  s.p_W = mid.p_W + mid.q_W * Eigen::Vector3d(0.0, side * width, 0.0);
  return s;
}

Footstep Step(Foot foot, const SolePose& target, const GaitTiming& timing) {
  Footstep s;
  s.swing_foot = foot;
  s.target = target;
  s.transfer_duration_s = timing.transfer_duration_s;
  s.swing_duration_s = timing.swing_duration_s;
  s.swing_apex_m = timing.swing_apex_m;
  return s;
}

}  // namespace

SolePose MidFeet(const SolePose& a, const SolePose& b) {
  SolePose m;
  m.p_W = 0.5 * (a.p_W + b.p_W);
  const double ya = Yaw(a.q_W), yb = Yaw(b.q_W);
  const double d = std::remainder(yb - ya, 2.0 * std::numbers::pi);
  m.q_W = YawQuaternion(ya + 0.5 * d);
  return m;
}

bool WalkStraight(const StanceFeet& start, int num_steps, double stride_m, const GaitTiming& timing,
                  FootstepPlan& plan) {
  if (num_steps < 1 || num_steps > kMaxFootsteps || !std::isfinite(stride_m)) return false;
  plan = FootstepPlan{};
  plan.final_transfer_duration_s = timing.final_transfer_duration_s;
  SolePose mid = MidFeet(start.sole[0], start.sole[1]);
  const Eigen::Vector3d forward = mid.q_W * Eigen::Vector3d::UnitX();
  Foot foot = Foot::kLeft;
  for (int i = 0; i < num_steps; ++i) {
    // Leapfrog: the mid-feet frame advances by stride_m per step, so the
    // landing foot is stride_m ahead of the stance foot; the last step closes.
    if (i + 1 < num_steps) mid.p_W += stride_m * forward;
    plan.Push(Step(foot, Beside(mid, foot, timing.stance_width_m), timing));
    foot = Other(foot);
  }
  return true;
}

bool WalkSideways(const StanceFeet& start, int num_pairs, double step_m, const GaitTiming& timing,
                  FootstepPlan& plan) {
  if (num_pairs < 1 || 2 * num_pairs > kMaxFootsteps || !std::isfinite(step_m)) return false;
  plan = FootstepPlan{};
  plan.final_transfer_duration_s = timing.final_transfer_duration_s;
  SolePose mid = MidFeet(start.sole[0], start.sole[1]);
  const Eigen::Vector3d left = mid.q_W * Eigen::Vector3d::UnitY();
  const Foot lead = step_m >= 0.0 ? Foot::kLeft : Foot::kRight;
  for (int i = 0; i < num_pairs; ++i) {
    mid.p_W += step_m * left;
    // The lead foot steps out (the stance is wider by |step_m| meanwhile),
    // then the trailing foot closes to the nominal width.
    plan.Push(Step(lead, Beside(mid, lead, timing.stance_width_m), timing));
    plan.Push(Step(Other(lead), Beside(mid, Other(lead), timing.stance_width_m), timing));
  }
  return true;
}

bool TurnInPlace(const StanceFeet& start, double angle_rad, double max_step_rad, const GaitTiming& timing,
                 FootstepPlan& plan) {
  if (!std::isfinite(angle_rad) || !std::isfinite(max_step_rad) || !(max_step_rad > 0.0)) return false;
  const int pairs = std::max(1, static_cast<int>(std::ceil(std::abs(angle_rad) / max_step_rad - 1e-9)));
  if (2 * pairs > kMaxFootsteps) return false;
  plan = FootstepPlan{};
  plan.final_transfer_duration_s = timing.final_transfer_duration_s;
  SolePose mid = MidFeet(start.sole[0], start.sole[1]);
  const double yaw0 = Yaw(mid.q_W);
  // The foot on the side of the turn opens first, the other closes.
  const Foot lead = angle_rad >= 0.0 ? Foot::kLeft : Foot::kRight;
  for (int i = 1; i <= pairs; ++i) {
    mid.q_W = YawQuaternion(yaw0 + angle_rad * static_cast<double>(i) / static_cast<double>(pairs));
    plan.Push(Step(lead, Beside(mid, lead, timing.stance_width_m), timing));
    plan.Push(Step(Other(lead), Beside(mid, Other(lead), timing.stance_width_m), timing));
  }
  return true;
}

}  // namespace wbc::behaviour
