#include "control/behaviour/walking_controller.hpp"

#include <algorithm>
#include <cmath>

namespace wbc::behaviour {

const char* ToString(WalkingStatus status) {
  switch (status) {
    case WalkingStatus::kOk: return "ok";
    case WalkingStatus::kBadPlan: return "footstep plan refused (CheckPlan)";
    case WalkingStatus::kBadMeasurement: return "measurement not finite";
    case WalkingStatus::kPlannerFailed: return "DCM planner refused the segments";
    case WalkingStatus::kNotStarted: return "not started";
  }
  return "unknown";
}

namespace {

Eigen::Matrix3d YawRotation(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// A point on the sole's x axis (the CoP path), `along` ahead of its origin.
Eigen::Vector3d SolePoint(const SolePose& s, double along) { return s.p_W + s.q_W * Eigen::Vector3d(along, 0.0, 0.0); }
// The sole's normal, its +z axis in world.
Eigen::Vector3d SoleNormal(const SolePose& s) { return s.q_W.normalized() * Eigen::Vector3d::UnitZ(); }

dcm::VrpSegment Segment(double T, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double z) {
  dcm::VrpSegment s;
  s.duration_s = T;
  s.p_WCopStart = a;
  s.p_WCopEnd = b;
  s.com_z_end_W = z;
  return s;
}

}  // namespace

bool WalkingController::MeasurementFinite(const WalkingMeasurement& m) const {
  bool ok = m.p_WCom.allFinite() && m.v_WCom.allFinite() && m.k_WCom.allFinite();
  for (const SolePose& s : m.sole) ok = ok && s.p_W.allFinite() && s.q_W.coeffs().allFinite();
  return ok;  // forces and joint angles are screened by the state machine itself
}

WalkingStatus WalkingController::Start(const FootstepPlan& plan, const WalkingMeasurement& measured,
                                       const WalkingConfig& config) {
  if (!MeasurementFinite(measured)) return status_ = WalkingStatus::kBadMeasurement;
  // From standing, the first transfer must set the DCM moving towards the
  // first stance foot; a short one would need a CoP excursion beyond the
  // feet (the initial condition below), so it is stretched to at least
  // min_first_transfer_s.
  FootstepPlan stretched = plan;
  if (plan.num_steps > 0 && std::isfinite(config.min_first_transfer_s)) {
    stretched.steps[0].transfer_duration_s = std::max(plan.steps[0].transfer_duration_s, config.min_first_transfer_s);
  }
  if (!machine_.Start(stretched, config.machine)) return status_ = WalkingStatus::kBadPlan;
  config_ = config;
  config_.horizon_steps = std::clamp(config_.horizon_steps, 1, (dcm::kMaxDcmSegments - 2) / 2);
  tracker_.SetGains(config_.tracker);
  tracker_.Reset();
  swing_integrator_ = SwingFootIntegrator(config_.swing_integrator_gain_per_s, config_.swing_integrator_limit_m);
  replans_ = 0;
  footholds_adapted_ = 0;
  recovery_steps_ = 0;
  last_recovery_ = RecoveryStepDecision{};
  recovery_test_excess_m_ = std::numeric_limits<double>::quiet_NaN();
  recovering_ = false;
  recovery_offset_W_.setZero();
  lift_off_replans_ = 0;
  mid_swing_failing_s_ = 0.0;
  for (std::size_t f = 0; f < 2; ++f) settled_n_W_[f] = SoleNormal(measured.sole[f]);  // the start's feet stand settled
  planned_ = machine_.Plan();
  started_ = false;
  blend_offset_.setZero();
  last_ = WalkingReferences{};
  last_.p_WCom = measured.p_WCom;
  const SolePose mid = MidFeet(measured.sole[0], measured.sole[1]);
  const Eigen::Matrix3d R = YawRotation(Yaw(mid.q_W));
  pelvis_.Configure(1.0, R, R);
  const WalkingStatus s = Replan(measured, 0);
  if (s != WalkingStatus::kOk) return status_ = s;
  started_ = true;
  swing_touched_ = false;
  return status_ = WalkingStatus::kOk;
}

WalkingStatus WalkingController::Replan(const WalkingMeasurement& measured, int k, bool single_support,
                                        double first_swing_s, bool from_measured) {
  const FootstepPlan& plan = machine_.Plan();
  const int n_steps = plan.num_steps;
  const double h = config_.com_height_m;
  const double shift = config_.cop_heel_to_toe_m;
  std::array<SolePose, 2> feet = measured.sole;  // both feet are down at a step onset (at a lift-off: the stance)
  plan_feet_ = measured.sole;
  dcm::DcmPlanRequest& req = request_;
  req.num_segments = 0;
  req.gravity_mps2 = config_.gravity_mps2;
  req.max_dt_s = config_.plan_dt_s;
  Eigen::Vector3d prev;
  if (k == 0) {
    prev = MidFeet(feet[0], feet[1]).p_W;
  } else {
    // Where the last single support's CoP ended: the previous stance foot,
    // which is the foot about to swing now.
    prev = SolePoint(feet[static_cast<std::size_t>(Index(Other(plan[k - 1].swing_foot)))], shift);
  }
  auto push = [&](dcm::VrpSegment s) {
    req.segments[static_cast<std::size_t>(req.num_segments++)] = s;
  };
  const int j_end = std::min(n_steps, k + config_.horizon_steps);
  for (int j = k; j < j_end; ++j) {
    const SolePose& stance = feet[static_cast<std::size_t>(Index(Other(plan[j].swing_foot)))];
    const Eigen::Vector3d a = SolePoint(stance, -shift), b = SolePoint(stance, shift);
    const double z = stance.p_W.z() + h;
    if (!(single_support && j == k)) {
      push(Segment(plan[j].transfer_duration_s, prev, a, z));  // double support: CoP onto the stance foot
    }
    const double T_swing = single_support && j == k && first_swing_s > 0.0 ? first_swing_s : plan[j].swing_duration_s;
    push(Segment(T_swing, a, b, z));  // single support: heel to toe
    prev = b;
    feet[static_cast<std::size_t>(Index(plan[j].swing_foot))] = plan[j].target;
  }
  // The end of the horizon: come to rest between the feet.
  const SolePose mid = MidFeet(feet[0], feet[1]);
  const double T_final = j_end == n_steps ? plan.final_transfer_duration_s : plan[j_end].transfer_duration_s;
  push(Segment(T_final, prev, mid.p_W, mid.p_W.z() + h));
  push(Segment(std::max(config_.final_hold_s, 0.1), mid.p_W, mid.p_W, mid.p_W.z() + h));
  req.p_WComStart = replans_ == 0 ? measured.p_WCom : last_.p_WCom;
  // The CoP point the initial-condition shift moves: the first segment's
  // start, or with a VRP bridge the end of the bridge (the bridge itself
  // starts at the running VRP, so the commanded CoP does not jump).
  const double bridge_s =
      replans_ == 0 && config_.start_vrp_bridge_s > 0.0 ? config_.start_vrp_bridge_s : config_.replan_vrp_bridge_s;
  bool bridged = bridge_s > 0.0 && req.num_segments < dcm::kMaxDcmSegments;
  if (bridged) {
    for (int i = req.num_segments; i > 0; --i) req.segments[static_cast<std::size_t>(i)] = req.segments[static_cast<std::size_t>(i - 1)];
    ++req.num_segments;
    dcm::VrpSegment& next = req.segments[1];
    const double tb = std::min(bridge_s, 0.5 * next.duration_s);
    Eigen::Vector3d start = next.p_WCopStart;
    // The VRP's horizontal part is the CoP's. Before the first plan the
    // robot stands still, its VRP under the CoM; without the bridge the
    // first plan's initial-condition shift stepped the commanded CoP by
    // 40-45 mm sideways in the walk's first tick.
    start.head<2>() = replans_ == 0 ? Eigen::Vector2d(measured.p_WCom.head<2>()) : Eigen::Vector2d(last_dcm_.p_WVrp.head<2>());
    // The height goes on along the first segment's way (a share of it).
    const double z0 = req.p_WComStart.z();
    req.segments[0] = Segment(tb, start, next.p_WCopStart, z0 + (next.com_z_end_W - z0) * tb / next.duration_s);
    next.duration_s -= tb;
  }
  auto unbridge = [&]() {
    req.segments[1].duration_s += req.segments[0].duration_s;
    for (int i = 0; i + 1 < req.num_segments; ++i) req.segments[static_cast<std::size_t>(i)] = req.segments[static_cast<std::size_t>(i + 1)];
    --req.num_segments;
    bridged = false;
  };
  auto move_cop_point = [&](const Eigen::Vector2d& d) {
    if (bridged) {
      req.segments[0].p_WCopEnd.head<2>() += d;
      req.segments[1].p_WCopStart.head<2>() += d;
    } else {
      req.segments[0].p_WCopStart.head<2>() += d;
    }
  };

  dcm::DcmPlanStatus status = planner_.Plan(req);
  if (status != dcm::DcmPlanStatus::kOk) return WalkingStatus::kPlannerFailed;
  // Initial boundary condition. A plan integrated backwards from its end
  // starts wherever its future VRPs put it, not at the present DCM (at the
  // first step the CoP must first move away from the stance foot to set the
  // DCM moving). The DCM at t = 0 is linear in the horizontal start point p0
  // of the first CoP segment, xi(0) = xi_A + alpha (p0 - p0_A) with alpha
  // from StartCopSensitivity(), so a second plan meets xi(0) = target: the
  // measured DCM at the first step, the running reference at the later ones
  // (a continuous reference). The shift is bounded by
  // max_initial_cop_shift_m; what it cannot absorb is blended. (Hopkins
  // IV-B.1 meets the initial condition with MPC over a preview window instead.)
  // The running reference, advanced to this tick.
  Eigen::Vector3d xi_target = last_dcm_.xi + last_dt_s_ * last_dcm_.xi_dot;
  dcm::DcmReference first;
  planner_.Evaluate(0.0, first);
  if (replans_ == 0 || from_measured) {
    // The measured DCM with the plan's own omega (Hopkins (1)); also after a
    // recovery step, whose landing the running reference knew nothing of.
    xi_target = measured.p_WCom + measured.v_WCom / first.omega;
  }
  initial_cop_shift_.setZero();
  double alpha = planner_.StartCopSensitivity();
  if (bridged && config_.max_initial_cop_shift_m > 0.0) {
    // d xi_h(0) / d (bridge end), from one more plan: the DCM is linear in
    // the horizontal CoP points, with the same factor for x and y.
    constexpr double kProbe_m = 0.01;
    move_cop_point(Eigen::Vector2d(kProbe_m, 0.0));
    if (planner_.Plan(req) != dcm::DcmPlanStatus::kOk) return WalkingStatus::kPlannerFailed;
    dcm::DcmReference probed;
    planner_.Evaluate(0.0, probed);
    alpha = (probed.xi.x() - first.xi.x()) / kProbe_m;
    move_cop_point(Eigen::Vector2d(-kProbe_m, 0.0));
    // A bridge that cannot meet the DCM within max_initial_cop_shift_m (a
    // late heel strike: the old plan ran on into the next transfer) would
    // leave the rest to the blend, whose own VRP step is 1 + 1/(omega T)
    // times that rest: then the plan starts without the bridge.
    if (!(alpha > 1e-6) || ((xi_target - first.xi).head<2>() / alpha).norm() > config_.max_initial_cop_shift_m) {
      unbridge();
      if (planner_.Plan(req) != dcm::DcmPlanStatus::kOk) return WalkingStatus::kPlannerFailed;
      planner_.Evaluate(0.0, first);
      alpha = planner_.StartCopSensitivity();
    }
  }
  if (config_.max_initial_cop_shift_m > 0.0 && alpha > 1e-6) {
    Eigen::Vector2d cop_shift = (xi_target - first.xi).head<2>() / alpha;
    const double norm = cop_shift.norm();
    if (norm > config_.max_initial_cop_shift_m) cop_shift *= config_.max_initial_cop_shift_m / norm;
    move_cop_point(cop_shift);
    initial_cop_shift_ = cop_shift;
    status = planner_.Plan(req);  // the same validity as the first plan: only the CoP moved horizontally
    if (status != dcm::DcmPlanStatus::kOk) return WalkingStatus::kPlannerFailed;
    planner_.Evaluate(0.0, first);
  }
  blend_offset_ = replans_ > 0 && config_.replan_blend_s > 0.0 ? Eigen::Vector3d(xi_target - first.xi)
                                                                : Eigen::Vector3d::Zero();
  plan_time_s_ = 0.0;
  ++replans_;
  return WalkingStatus::kOk;
}

void WalkingController::AdaptFootholds(const WalkingMeasurement& measured, int step) {
  // At lift-off the stance foot (the one that landed last, or a start foot)
  // carries the robot and has settled on the ground: its measured sole gives
  // the plane the footholds ahead are put on. (At the heel strike itself a
  // sole is often still on its heel or toe edge: its tilt is no ground.)
  const FootstepPlan& plan = machine_.Plan();
  const std::size_t stance = static_cast<std::size_t>(Index(Other(plan[step].swing_foot)));
  SolePose landed = measured.sole[stance];
  // A stance sole on an edge (across a step's edge, rolled onto its side)
  // is tilted by the edge, not by the ground: a foot landed across a 1 cm
  // step, rolled 0.19 rad, sent the next foothold 0.19 rad into roll, and
  // that foot landed on its side (session 13). The ground is then the level
  // through the point the sole rests on (its measured CoP).
  // A sole that turned under load since it settled rocks on an edge too
  // (across a step down's edge, the CoP passing over it tips the sole toe
  // down by 4 deg; taken as ground, that sent the next foot onto flat floor
  // toe first: session 18). A sole lifting off before its ramp was full
  // has its normal of this tick as the settled one and is not judged.
  const bool rocked = std::acos(std::clamp(SoleNormal(landed).dot(settled_n_W_[stance]), -1.0, 1.0)) >
                      config_.terrain.rock_tilt_rad;
  if (!measured.sole_on_ground[stance] || rocked) {
    const Eigen::Vector2d& cop_S = measured.sole_cop_S[stance];
    if (!cop_S.allFinite() || !landed.q_W.coeffs().allFinite() || landed.q_W.norm() < 1e-6) return;
    landed.q_W.normalize();
    landed.p_W += landed.q_W * Eigen::Vector3d(cop_S.x(), cop_S.y(), 0.0);
    landed.q_W = Eigen::Quaterniond(Eigen::AngleAxisd(Yaw(landed.q_W), Eigen::Vector3d::UnitZ()));
  }
  GroundPlane ground;
  if (!GroundUnderSole(landed, config_.terrain, ground)) return;
  for (int j = step; j < plan.num_steps; ++j) {
    const SolePose& flat = planned_[j].target;
    const SolePose moved = FootholdOnGround(flat, ground, config_.terrain);
    const SolePose& now = plan[j].target;
    if (!(moved.p_W - now.p_W).isZero(1e-9) || !moved.q_W.isApprox(now.q_W, 1e-9)) {
      if (machine_.SetFoothold(j, moved)) ++footholds_adapted_;
    }
  }
}

void WalkingController::NoteSettledSoles(const WalkingMeasurement& measured, const StepMachineOutput& mo) {
  // A foot that landed is loaded over its contact ramp; once the ramp is
  // full the sole carries its share and is taken to have rolled flat onto
  // what it hit, so the normal followed until then is the settled one. The
  // ramp is timed, not sensed: a sole still rolling after it
  // (contact_ramp_s) would be judged rocked at its lift-off and give only
  // the level through its CoP.
  for (std::size_t f = 0; f < 2; ++f) {
    if (mo.contacts[f].ramp < 1.0) settled_n_W_[f] = SoleNormal(measured.sole[f]);
  }
}

SwingParameters WalkingController::SwingParametersOf(const Footstep& step, double duration_s) const {
  SwingParameters p;
  p.duration_s = duration_s;
  p.apex_m = step.swing_apex_m;
  p.touchdown_speed_mps = config_.touchdown_speed_mps;
  p.max_extension_m = config_.max_extension_m;
  return p;
}

bool WalkingController::DecideRecovery(const WalkingMeasurement& measured, int step, double t_swing_s) {
  // The plan's reference (last tick's, advanced to this one, as the
  // replan's initial condition) against the measured DCM.
  const FootstepPlan& plan = machine_.Plan();
  const Footstep& s = plan[step];
  const double omega = last_dcm_.omega;
  const double t_left = s.swing_duration_s - t_swing_s;
  if (!(omega > 0.0) || !(t_left > 0.0)) return false;
  RecoveryStepInput in;
  in.stance_W = measured.sole[static_cast<std::size_t>(Index(Other(s.swing_foot)))];
  in.swing_foot = s.swing_foot;
  in.target_W = s.target;
  in.swing_duration_s = t_left;
  in.omega = omega;
  in.xi_measured_W = (measured.p_WCom + measured.v_WCom / omega).head<2>();
  in.xi_ref_W = (last_dcm_.xi + last_dt_s_ * last_dcm_.xi_dot).head<2>();
  in.cop_ref_W = last_dcm_.p_WVrp.head<2>();
  dcm::DcmReference at_touchdown;
  planner_.Evaluate(plan_time_s_ + t_left, at_touchdown);
  in.xi_ref_touchdown_W = at_touchdown.xi.head<2>();
  const RecoveryStepDecision d = DecideRecoveryStep(in, config_.recovery);
  recovery_test_excess_m_ = d.excess_m;
  if (t_swing_s > 0.0) {
    // During a swing: only a stance that keeps failing the test.
    mid_swing_failing_s_ = d.recover ? mid_swing_failing_s_ + last_dt_s_ : 0.0;
    if (mid_swing_failing_s_ < config_.recovery.mid_swing_persist_s) return false;
  } else {
    mid_swing_failing_s_ = 0.0;
  }
  if (t_swing_s <= 0.0 || d.recover) last_recovery_ = d;
  if (!d.recover) return false;
  bool changed = false;
  if (t_swing_s <= 0.0) {
    const bool timed = machine_.SetSwingDuration(step, d.swing_duration_s);
    const bool placed = machine_.SetFoothold(step, d.target_W);
    changed = timed || placed;
  } else {
    changed = machine_.RetargetSwing(t_swing_s + d.swing_duration_s, d.target_W);
  }
  if (!changed) return false;
  ++recovery_steps_;
  recovering_ = true;
  recovery_in_ = in;
  recovery_in_.swing_duration_s = d.swing_duration_s;
  recovery_offset_W_.setZero();
  return true;
}

Eigen::Vector2d WalkingController::RecoverySwingOffset(const WalkingMeasurement& measured, double t_s, double dt_s) {
  const RecoveryStepConfig& c = config_.recovery;
  const double T = recovery_in_.swing_duration_s;  // from swing_t0_s_
  const double tau = std::clamp(t_s / T, 0.0, 1.0);
  if (c.retarget_in_swing && !swing_touched_ && tau < c.retarget_until_fraction && last_dcm_.omega > 0.0) {
    // The lift-off's prediction again, from the DCM measured now over the swing time left.
    RecoveryStepInput in = recovery_in_;
    in.stance_W = measured.sole[static_cast<std::size_t>(Index(Other(in.swing_foot)))];
    in.xi_measured_W = (measured.p_WCom + measured.v_WCom / last_dcm_.omega).head<2>();
    in.xi_ref_W = last_dcm_.xi.head<2>();
    in.cop_ref_W = last_dcm_.p_WVrp.head<2>();
    const SolePose now = RecoveryFoothold(in, c, T - t_s, nullptr);
    const Eigen::Vector2d wanted = now.p_W.head<2>() - last_recovery_.target_W.p_W.head<2>();
    if (wanted.allFinite()) {
      const double k = c.retarget_filter_s > 0.0 ? dt_s / (c.retarget_filter_s + dt_s) : 1.0;
      recovery_offset_W_ += k * (wanted - recovery_offset_W_);
    }
  }
  // Carried along the swing's own progress (its horizontal quintic runs 0 -> 1 rest to rest).
  const double progress = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
  return progress * recovery_offset_W_;
}

bool WalkingController::Tick(const WalkingMeasurement& measured, double dt_s, WalkingReferences& out) {
  recovery_test_excess_m_ = std::numeric_limits<double>::quiet_NaN();  // until DecideRecovery runs this tick
  if (!started_ || !MeasurementFinite(measured) || !std::isfinite(dt_s) || dt_s < 0.0) {
    status_ = started_ ? WalkingStatus::kBadMeasurement : WalkingStatus::kNotStarted;
    out = last_;
    out.valid = false;
    return false;
  }
  StepMachineInput min;
  min.dt_s = dt_s;
  min.sole_force_z_N = measured.sole_force_z_N;
  min.knee_pitch_rad = measured.knee_pitch_rad;
  min.ankle_pitch_rad = measured.ankle_pitch_rad;
  min.toe_pitch_rad = measured.toe_pitch_rad;
  StepMachineOutput mo;
  machine_.Tick(min, mo);
  // The plan's clock waits for a late heel strike: past the nominal swing
  // end the time-indexed plan would already move the VRP towards a foot
  // that is not down yet (the tracker then drives the CoP to the stance
  // sole's inner edge). Held, the reference stays at the nominal touchdown
  // and the tracker keeps the DCM over the stance foot until the machine
  // sees the heel strike and replans (kStepStart).
  if (!(config_.hold_plan_while_late && mo.phase == StepPhase::kSingleSupport && mo.late)) plan_time_s_ += dt_s;
  last_dt_s_ = dt_s;

  if ((mo.events & kStepStart) != 0u) {
    const bool after_recovery = recovering_ && config_.recovery.replan_from_measured;
    recovering_ = false;
    const WalkingStatus s = Replan(measured, mo.step, false, -1.0, after_recovery);
    if (s != WalkingStatus::kOk) {
      // Keep the previous plan running: it is still a valid reference.
      status_ = s;
    }
  }
  const FootstepPlan& plan = machine_.Plan();
  NoteSettledSoles(measured, mo);
  if ((mo.events & kLiftOff) != 0u) {
    swing_touched_ = false;
    if (config_.terrain.enabled) AdaptFootholds(measured, mo.step);
    swing_t0_s_ = 0.0;
    if (config_.recovery.enabled) {
      DecideRecovery(measured, mo.step, 0.0);
      mo.phase_duration_s = plan[mo.step].swing_duration_s;
      const std::size_t st = static_cast<std::size_t>(Index(Other(plan[mo.step].swing_foot)));
      const double moved = (measured.sole[st].p_W - plan_feet_[st].p_W).head<2>().norm();
      const double d = config_.recovery.liftoff_replan_distance_m;
      if (recovering_ || (d > 0.0 && moved > d)) {
        // The DCM plan from this single support on, on the measured stance
        // sole, from the measured DCM (the running reference belongs to the
        // feet the last plan had).
        if (Replan(measured, mo.step, true, -1.0, config_.recovery.replan_from_measured) == WalkingStatus::kOk) {
          ++lift_off_replans_;
        }
      }
    }
    const Footstep& step = plan[mo.step];
    const std::size_t sw = static_cast<std::size_t>(Index(step.swing_foot));
    swing_.Configure(measured.sole[sw], step.target, SwingParametersOf(step, step.swing_duration_s));
    swing_integrator_.Reset();
    // Pelvis: to the heading between the stance foot and the foothold.
    const SolePose heading = MidFeet(measured.sole[static_cast<std::size_t>(Index(Other(step.swing_foot)))], step.target);
    pelvis_.Configure(step.swing_duration_s, last_.pelvis.R, YawRotation(Yaw(heading.q_W)));
  }

  if (config_.recovery.enabled && mo.phase == StepPhase::kSingleSupport && (mo.events & kLiftOff) == 0u &&
      !recovering_ && !swing_touched_ &&
      mo.phase_time_s < config_.recovery.mid_swing_until_fraction * mo.phase_duration_s &&
      DecideRecovery(measured, mo.step, mo.phase_time_s)) {
    // The swing under way becomes a recovery step: a new swing trajectory
    // from where its reference is now, and the DCM plan from the measured
    // DCM through the new foothold.
    const Footstep& step = plan[mo.step];
    const double T = step.swing_duration_s - mo.phase_time_s;
    SolePose from;
    from.p_W = last_.swing.p_W;
    from.q_W = Eigen::Quaterniond(last_.swing.R_W);
    if (swing_.Configure(from, step.target, SwingParametersOf(step, T))) swing_t0_s_ = mo.phase_time_s;
    mo.phase_duration_s = step.swing_duration_s;
    if (Replan(measured, mo.step, true, T, config_.recovery.replan_from_measured) == WalkingStatus::kOk) {
      ++lift_off_replans_;
    }
  }

  dcm::DcmReference ref;
  planner_.Evaluate(plan_time_s_, ref);
  if (config_.replan_blend_s > 0.0) {
    const double decay = std::exp(-plan_time_s_ / config_.replan_blend_s);
    ref.xi += decay * blend_offset_;
    ref.xi_dot -= (decay / config_.replan_blend_s) * blend_offset_;
    // The VRP that goes with the blended reference, from Hopkins (4).
    ref.p_WVrp = ref.xi - ref.xi_dot / (ref.omega - ref.omega_dot / ref.omega);
  }
  last_dcm_ = ref;

  dcm::DcmTrackerInput tin;
  tin.reference = ref;
  tin.p_WCom = measured.p_WCom;
  tin.v_WCom = measured.v_WCom;
  tin.k_WCom = measured.k_WCom;
  tin.mass_kg = config_.mass_kg;
  tin.gravity_mps2 = config_.gravity_mps2;
  dcm::DcmTrackerOutput tout;
  const bool tracked = tracker_.Update(tin, dt_s, tout);

  out.phase = mo.phase;
  out.step = mo.step;
  out.swing_foot = mo.swing_foot;
  out.events = mo.events;
  out.dcm = ref;
  out.momentum = tout;
  out.p_WCom = ref.p_WCom;
  out.v_WCom = ref.v_WCom;
  out.contacts = mo.contacts;
  out.hold_toe_pitch = mo.hold_toe_pitch;
  out.swing_active = mo.phase == StepPhase::kSingleSupport;
  out.swing_touching = false;
  if (out.swing_active) {
    SwingState s = swing_.Evaluate(mo.phase_time_s - swing_t0_s_);
    if (recovering_) s.p_W.head<2>() += RecoverySwingOffset(measured, mo.phase_time_s - swing_t0_s_, dt_s);
    if (config_.swing_integrator) {
      s.p_W = swing_integrator_.Update(s.p_W, measured.sole[static_cast<std::size_t>(Index(mo.swing_foot))].p_W, dt_s);
    }
    out.swing = s;
    out.pelvis = pelvis_.Evaluate(mo.phase_time_s);
    const double f_swing = measured.sole_force_z_N[static_cast<std::size_t>(Index(mo.swing_foot))];
    bool touching = config_.touchdown_force_N > 0.0 && std::isfinite(f_swing) &&
                    f_swing >= config_.touchdown_force_N &&
                    mo.phase_time_s >= config_.machine.heel_strike_earliest_fraction * mo.phase_duration_s;
    if (touching && config_.touchdown_tilt_rad > 0.0) {
      // Tilted against its reference by what it touched (a flat landing is not).
      const Eigen::Vector3d z_measured = measured.sole[static_cast<std::size_t>(Index(mo.swing_foot))].q_W * Eigen::Vector3d::UnitZ();
      const double cos_tilt = std::clamp(z_measured.dot(s.R_W.col(2)), -1.0, 1.0);
      touching = std::acos(cos_tilt) >= config_.touchdown_tilt_rad;
    }
    swing_touched_ = swing_touched_ || touching;
    out.swing_touching = swing_touched_;
  } else {
    out.pelvis = pelvis_.Evaluate(1e9);  // held at the end of the last turn
  }
  // A failed replan leaves the previous plan running (still a valid
  // reference); LastStatus() keeps the failure for diagnostics.
  out.valid = tracked;
  last_ = out;
  return out.valid;
}

}  // namespace wbc::behaviour
