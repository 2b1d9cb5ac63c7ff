#include "control/behaviour/recovery_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wbc::behaviour {

namespace {

Eigen::Matrix2d Rotation2(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

// The point of [lo, hi] nearest to x; the middle when the interval is empty
// (a margin wider than the box).
double ClampToInterval(double x, double lo, double hi) {
  if (lo > hi) return 0.5 * (lo + hi);
  return std::clamp(x, lo, hi);
}

bool Finite(const RecoveryStepInput& in) {
  return in.stance_W.p_W.allFinite() && in.stance_W.q_W.coeffs().allFinite() && in.target_W.p_W.allFinite() &&
         in.target_W.q_W.coeffs().allFinite() && std::isfinite(in.swing_duration_s) && std::isfinite(in.omega) &&
         in.xi_measured_W.allFinite() && in.xi_ref_W.allFinite() && in.cop_ref_W.allFinite() &&
         in.xi_ref_touchdown_W.allFinite();
}

// The CoP that would stop the DCM error from growing (the plan's CoP moved by
// that error) and the stance CoP box's point nearest to it (the box less the
// margin), both in the stance sole's yaw frame.
struct HoldCop {
  Eigen::Vector2d hold_S, saturated_S;
};

HoldCop HoldCopOnStance(const RecoveryStepInput& in, const RecoveryStepConfig& config) {
  const CopBox& box = config.stance_cop_box_S[static_cast<std::size_t>(Index(Other(in.swing_foot)))];
  const Eigen::Matrix2d R_WS = Rotation2(Yaw(in.stance_W.q_W));
  const Eigen::Vector2d p_stance = in.stance_W.p_W.head<2>();
  HoldCop h;
  h.hold_S = R_WS.transpose() * (in.cop_ref_W + (in.xi_measured_W - in.xi_ref_W) - p_stance);
  const double m = std::max(config.stance_margin_m, 0.0);
  h.saturated_S = {ClampToInterval(h.hold_S.x(), box.x_min + m, box.x_max - m),
                   ClampToInterval(h.hold_S.y(), box.y_min + m, box.y_max - m)};
  return h;
}

// The stance sole's CoP box point nearest to the CoP that would hold the DCM, world.
Eigen::Vector2d SaturatedHoldCop(const RecoveryStepInput& in, const RecoveryStepConfig& config) {
  const Eigen::Matrix2d R_WS = Rotation2(Yaw(in.stance_W.q_W));
  return in.stance_W.p_W.head<2>() + R_WS * HoldCopOnStance(in, config).saturated_S;
}

}  // namespace

SolePose RecoveryFoothold(const RecoveryStepInput& in, const RecoveryStepConfig& config, double time_to_touchdown_s,
                          Eigen::Vector2d* shift_W) {
  const Eigen::Matrix2d R_WS = Rotation2(Yaw(in.stance_W.q_W));
  const Eigen::Vector2d p_stance = in.stance_W.p_W.head<2>();
  // The DCM at that touchdown with the stance CoP held at p_sat.
  const Eigen::Vector2d p_sat_W = SaturatedHoldCop(in, config);
  const double T = std::max(time_to_touchdown_s, 0.0);
  const Eigen::Vector2d xi_T = p_sat_W + std::exp(in.omega * T) * (in.xi_measured_W - p_sat_W);
  const Eigen::Vector2d wanted_W = in.target_W.p_W.head<2>() + config.foothold_gain * (xi_T - in.xi_ref_touchdown_W);
  // The reach box, y towards the swing side.
  const double side = in.swing_foot == Foot::kLeft ? 1.0 : -1.0;
  Eigen::Vector2d r_S = R_WS.transpose() * (wanted_W - p_stance);
  r_S.y() *= side;
  r_S.x() = ClampToInterval(r_S.x(), config.reach_x_min_m, config.reach_x_max_m);
  r_S.y() = ClampToInterval(r_S.y(), config.reach_y_min_m, config.reach_y_max_m);
  r_S.y() *= side;
  const Eigen::Vector2d target_xy = p_stance + R_WS * r_S;
  const Eigen::Vector2d d = target_xy - in.target_W.p_W.head<2>();
  if (shift_W != nullptr) *shift_W = d;
  // Along the planned sole's own plane (a foothold on a slope stays on it).
  SolePose target = in.target_W;
  const Eigen::Vector3d n = in.target_W.q_W * Eigen::Vector3d::UnitZ();
  target.p_W.head<2>() = target_xy;
  if (n.z() > 0.1) target.p_W.z() -= (n.x() * d.x() + n.y() * d.y()) / n.z();
  return target;
}

RecoveryStepDecision DecideRecoveryStep(const RecoveryStepInput& in, const RecoveryStepConfig& config) {
  RecoveryStepDecision out;
  out.swing_duration_s = in.swing_duration_s;
  out.target_W = in.target_W;
  const CopBox& box = config.stance_cop_box_S[static_cast<std::size_t>(Index(Other(in.swing_foot)))];
  if (!config.enabled || !Finite(in) || !(in.omega > 0.0) || !(box.x_max > box.x_min) || !(box.y_max > box.y_min) ||
      !(in.swing_duration_s > 0.0)) {
    out.excess_m = std::numeric_limits<double>::quiet_NaN();  // not tested
    return out;
  }
  const HoldCop hold = HoldCopOnStance(in, config);
  const Eigen::Vector2d& p_hold_S = hold.hold_S;
  const Eigen::Vector2d& p_sat_S = hold.saturated_S;
  const double m = std::max(config.stance_margin_m, 0.0);
  out.excess_m = (p_hold_S - p_sat_S).norm();
  if (!(out.excess_m > 0.0)) {
    // Inside (or on) the inset box: the stance can hold the DCM. Report how far inside.
    const double inside = std::min({p_hold_S.x() - box.x_min - m, box.x_max - m - p_hold_S.x(),
                                    p_hold_S.y() - box.y_min - m, box.y_max - m - p_hold_S.y()});
    out.excess_m = -inside;
    return out;
  }
  out.recover = true;
  const double T = config.min_swing_s > 0.0 ? std::min(config.min_swing_s, in.swing_duration_s) : in.swing_duration_s;
  out.swing_duration_s = T;
  out.target_W = RecoveryFoothold(in, config, T, &out.foothold_shift_W);
  return out;
}

}  // namespace wbc::behaviour
