#include "host_sim/whole_body_factory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "control/behaviour/footstep_plan_yaml.hpp"
#include "firmware/central/whole_body/whole_body_setup_yaml.hpp"
#include "host_sim/qp_report.hpp"

namespace wbc::sim {
namespace {

/// The scenario's walk: section as the pipeline's walk command.
central::WalkCommand WalkCommandOf(const Scenario& sc) {
  central::WalkCommand cmd;
  cmd.start_after_s = sc.walk_start_s;
  cmd.steps = sc.steps;
  const double step_s = sc.step_duration_s > 0.0 ? sc.step_duration_s : 1.0;
  cmd.timing.transfer_duration_s = std::clamp(sc.transfer_fraction, 0.05, 0.95) * step_s;
  cmd.timing.swing_duration_s = step_s - cmd.timing.transfer_duration_s;
  cmd.timing.swing_apex_m = sc.swing_apex_m;
  cmd.max_turn_step_rad = sc.max_turn_step_rad;
  if (sc.walk_type == "straight") {
    cmd.kind = central::WalkCommand::Kind::kStraight;
    cmd.distance = sc.step_length_m;
  } else if (sc.walk_type == "sideways") {
    cmd.kind = central::WalkCommand::Kind::kSideways;
    cmd.distance = sc.step_length_m;
  } else if (sc.walk_type == "turn") {
    cmd.kind = central::WalkCommand::Kind::kTurn;
    cmd.distance = sc.turn_angle_rad;
  } else {
    cmd.kind = central::WalkCommand::Kind::kPlan;
    std::string error;
    if (!behaviour::LoadFootstepPlan(sc.footsteps_file, cmd.plan, error)) throw std::runtime_error(error);
  }
  return cmd;
}

}  // namespace

void ApplyScenarioWalkSettings(const Scenario& sc, behaviour::WalkingConfig& walking) {
  auto set = [](const auto& given, auto& member) {
    if (given) member = *given;
  };
  set(sc.hold_plan_while_late, walking.hold_plan_while_late);
  set(sc.late_heel_strike_force_N, walking.machine.late_heel_strike_force_N);
  set(sc.heel_strike_force_N, walking.machine.heel_strike_force_N);
  set(sc.contact_ramp_s, walking.machine.contact_ramp_s);
  set(sc.terrain_footholds, walking.terrain.enabled);
  set(sc.touchdown_force_N, walking.touchdown_force_N);
  set(sc.touchdown_tilt_rad, walking.touchdown_tilt_rad);
  set(sc.partial_footholds, walking.partial_foothold.enabled);
  set(sc.estimator_edge_margin_m, walking.estimator_edge_margin_m);
  set(sc.touchdown_speed_mps, walking.touchdown_speed_mps);
  set(sc.replan_vrp_bridge_s, walking.replan_vrp_bridge_s);
  set(sc.start_vrp_bridge_s, walking.start_vrp_bridge_s);
  set(sc.transfer_split_weight, walking.transfer_split_weight);
  behaviour::RecoveryStepConfig& r = walking.recovery;
  set(sc.recovery_enabled, r.enabled);
  set(sc.recovery_min_swing_s, r.min_swing_s);
  set(sc.recovery_foothold_gain, r.foothold_gain);
  set(sc.recovery_margin_m, r.stance_margin_m);
  set(sc.recovery_liftoff_replan_m, r.liftoff_replan_distance_m);
  set(sc.recovery_mid_swing_until, r.mid_swing_until_fraction);
  set(sc.recovery_mid_swing_persist_s, r.mid_swing_persist_s);
  set(sc.toe_off, walking.machine.enable_toe_off);
  set(sc.edge_contact, walking.edge_contact.enabled);
  if (sc.knee_soft_rad && sc.knee_soft_rad->size() == 2) {
    walking.machine.knee_soft_min_rad = (*sc.knee_soft_rad)[0];
    walking.machine.knee_soft_max_rad = (*sc.knee_soft_rad)[1];
  }
  if (sc.ankle_soft_rad && sc.ankle_soft_rad->size() == 2) {
    walking.machine.ankle_soft_min_rad = (*sc.ankle_soft_rad)[0];
    walking.machine.ankle_soft_max_rad = (*sc.ankle_soft_rad)[1];
  }
  if (sc.recovery_reach_m && sc.recovery_reach_m->size() == 4) {
    const std::vector<double>& b = *sc.recovery_reach_m;
    r.reach_x_min_m = b[0];
    r.reach_x_max_m = b[1];
    r.reach_y_min_m = b[2];
    r.reach_y_max_m = b[3];
  }
}

void UseWholeBodyController(SimulationOptions& options, const std::string& controller_yaml) {
  using Controller = central::WholeBodyRobotController<DefaultModel>;
  central::WholeBodyRobotSetup<DefaultModel> setup;
  std::string error;
  if (!central::LoadWholeBodySetup(controller_yaml, setup, error)) throw std::runtime_error(error);
  options.controller_name = "WholeBodyRobotController (whole-body QP, " + controller_yaml + ")";
  options.controller_factory = [setup](const ControllerContext& context) mutable {
    setup.posture_rad = context.standing_posture;
    setup.use_input_base = context.cheater;
    if (context.scenario != nullptr && context.scenario->walk) {
      ApplyScenarioWalkSettings(*context.scenario, setup.walking);
    }
    auto c = std::make_unique<Controller>(setup, context.can_index);
    if (!c->ConfigOk()) throw std::runtime_error(std::string("whole-body controller: ") + c->ConfigError());
    if (context.scenario != nullptr && context.scenario->walk && !c->Walk(WalkCommandOf(*context.scenario))) {
      throw std::runtime_error("whole-body controller: the walk command was refused");
    }
    return std::unique_ptr<central::RobotController>(std::move(c));
  };
  // The hooks below get the controller the factory built: the cast is to its own type.
  options.controller_keyframe = [](central::RobotController& c,
                                   const std::array<double, DefaultModel::kNumJoints>& posture, double support_left) {
    auto& wbc = static_cast<Controller&>(c);
    wbc.SetPosture(posture);
    wbc.SetSupportFractionLeft(support_left);
  };
  options.controller_com_height = [](central::RobotController& c, double offset_m) {
    static_cast<Controller&>(c).SetComHeightOffset(offset_m);
  };
  options.controller_support = [](central::RobotController& c, int support) {
    const auto target = support == 1 ? behaviour::Support::kLeft
                        : support == 2 ? behaviour::Support::kRight : behaviour::Support::kDouble;
    if (!static_cast<Controller&>(c).RequestSupport(target)) {
      std::fprintf(stderr, "wbc-sim: the stance change was refused (a change still running, or walking)\n");
    }
  };
  // The ankle rolls' joint indices, looked up once (the trace runs every 10 ms).
  std::array<int, 2> ankle_roll{-1, -1};
  std::array<int, 3> left_pitch{-1, -1, -1};
  for (int k = 0; k < DefaultModel::kNumJoints; ++k) {
    const std::string_view name = DefaultModel::kJoints[static_cast<std::size_t>(k)].name;
    if (name == "l_ankle_roll") ankle_roll[0] = k;
    if (name == "r_ankle_roll") ankle_roll[1] = k;
    if (name == "l_hip_pitch") left_pitch[0] = k;
    if (name == "l_knee_pitch") left_pitch[1] = k;
    if (name == "l_ankle_pitch") left_pitch[2] = k;
  }
  options.controller_trace = [ankle_roll, left_pitch](central::RobotController& c,
                                          std::vector<std::pair<std::string, double>>& out) {
    const auto& wbc = static_cast<Controller&>(c);
    const bool walking = wbc.Mode() == central::BehaviourMode::kWalk;
    const auto& w = wbc.WalkRefs();
    const auto& st = wbc.StandRefs();
    const auto& o = wbc.LastOutputs();
    // The DCM reference and estimate, the VRP, the CoM reference, as the behaviour running has them.
    const Eigen::Vector3d xi_ref = walking ? w.dcm.xi : st.dcm.xi;
    const Eigen::Vector3d xi = walking ? w.momentum.xi : st.momentum.xi;
    const Eigen::Vector3d vrp = walking ? w.momentum.p_WVrp : st.momentum.p_WVrp;
    const Eigen::Vector3d vrp_ref = walking ? w.dcm.p_WVrp : st.dcm.p_WVrp;
    const Eigen::Vector3d com_ref = walking ? w.p_WCom : st.p_WCom;
    out.push_back({"mode", walking ? 1.0 : 0.0});
    out.push_back({"phase", static_cast<double>(w.phase)});
    out.push_back({"step", static_cast<double>(w.step)});
    out.push_back({"swing_foot", static_cast<double>(w.swing_foot)});
    out.push_back({"xi_ref_x", xi_ref.x()});
    out.push_back({"xi_ref_y", xi_ref.y()});
    out.push_back({"xi_x", xi.x()});
    out.push_back({"xi_y", xi.y()});
    out.push_back({"vrp_ref_x", vrp_ref.x()});
    out.push_back({"vrp_ref_y", vrp_ref.y()});
    out.push_back({"vrp_x", vrp.x()});
    out.push_back({"vrp_y", vrp.y()});
    out.push_back({"com_ref_x", com_ref.x()});
    out.push_back({"com_ref_y", com_ref.y()});
    out.push_back({"com_ref_z", com_ref.z()});
    const auto& q = wbc.LastConfiguration();
    out.push_back({"base_est_x", q(0)});
    out.push_back({"base_est_y", q(1)});
    out.push_back({"base_est_z", q(2)});
    for (int s = 0; s < 2; ++s) {
      const char* side = s == 0 ? "l" : "r";
      const auto su = static_cast<std::size_t>(s);
      out.push_back({std::string(side) + "_ramp", o.ramp[su]});
      // The QP's contact wrench (world axes, at the sole): its normal
      // force, and the horizontal forces and yaw moment a sole on an edge
      // or a single corner cannot hold (slip, spin: session 13).
      out.push_back({std::string(side) + "_fz_cmd", o.wrench_W[su](2)});
      out.push_back({std::string(side) + "_fx_cmd", o.wrench_W[su](0)});
      out.push_back({std::string(side) + "_fy_cmd", o.wrench_W[su](1)});
      out.push_back({std::string(side) + "_mz_cmd", o.wrench_W[su](5)});
      out.push_back({std::string(side) + "_machine_ramp", w.contacts[su].ramp});
      out.push_back({std::string(side) + "_cop_x", o.cop[su].x()});
      out.push_back({std::string(side) + "_cop_y", o.cop[su].y()});
      out.push_back({std::string(side) + "_contact_mode", static_cast<double>(w.contacts[su].mode)});
      out.push_back({std::string(side) + "_pivoting", o.pivoting[su] ? 1.0 : 0.0});
      // The CoP box the QP holds this sole's CoP in (a partial foothold's
      // cut, a toe-off's strip, or the whole sole), sole frame; not used
      // while the sole pivots (_pivoting: its line holds the CoP then).
      const whole_body::SoleRectangle box = wbc.SoleCopBox(s);
      out.push_back({std::string(side) + "_cop_box_x_min", box.x_min});
      out.push_back({std::string(side) + "_cop_box_x_max", box.x_max});
      out.push_back({std::string(side) + "_cop_box_y_min", box.y_min});
      out.push_back({std::string(side) + "_cop_box_y_max", box.y_max});
    }
    // The recovery steps (recovery_step.hpp): how many so far, the replans
    // they and the slid stance soles caused, the last decision's excess of
    // the hold CoP beyond the stance box (> 0: it recovered), and the test
    // of the tick logged (NaN when it did not run; with --log-rate 1000
    // every tick's: a mid-swing decision follows one tick's input).
    out.push_back({"recovery_steps", static_cast<double>(wbc.Walking().RecoverySteps())});
    out.push_back({"lift_off_replans", static_cast<double>(wbc.Walking().LiftOffReplans())});
    out.push_back({"recovery_excess", wbc.Walking().LastRecovery().excess_m});
    out.push_back({"recovery_test_excess",
                   walking ? wbc.Walking().RecoveryTestExcess() : std::numeric_limits<double>::quiet_NaN()});
    out.push_back({"swing_x", w.swing.p_W.x()});
    out.push_back({"swing_y", w.swing.p_W.y()});
    out.push_back({"swing_z", w.swing.p_W.z()});
    const auto& m = wbc.WalkMeasured();
    for (int s = 0; s < 2; ++s) {
      const char* side = s == 0 ? "l" : "r";
      const auto su = static_cast<std::size_t>(s);
      out.push_back({std::string(side) + "_sole_x", m.sole[su].p_W.x()});
      out.push_back({std::string(side) + "_sole_y", m.sole[su].p_W.y()});
      out.push_back({std::string(side) + "_sole_z", m.sole[su].p_W.z()});
      out.push_back({std::string(side) + "_fz_sensor", m.sole_force_z_N[su]});
      out.push_back({std::string(side) + "_knee", m.knee_pitch_rad[su]});
      out.push_back({std::string(side) + "_ankle", m.ankle_pitch_rad[su]});
      out.push_back({std::string(side) + "_toe_pitch", m.toe_pitch_rad[su]});
    }
    // The net CoP of the commanded contact wrenches (world axes at the sole
    // origins), on the plane of the soles, relative to their middle.
    {
      const auto& sm = wbc.StandMeasured();
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
      for (int s = 0; s < 2; ++s) {
        const auto su = static_cast<std::size_t>(s);
        if (!o.active[su]) continue;
        const Eigen::Vector3d p = sm.sole[su].p_W;
        force += o.wrench_W[su].head<3>();
        torque += o.wrench_W[su].tail<3>() + p.cross(o.wrench_W[su].head<3>());
      }
      const Eigen::Vector3d mid = 0.5 * (sm.sole[0].p_W + sm.sole[1].p_W);
      double x = std::numeric_limits<double>::quiet_NaN(), y = x;
      if (force.z() > 20.0) {
        const Eigen::Vector3d tau = torque - Eigen::Vector3d(0, 0, mid.z()).cross(force);
        x = -tau.y() / force.z() - mid.x();
        y = tau.x() / force.z() - mid.y();
      }
      out.push_back({"cop_cmd_rel_x", x});
      out.push_back({"cop_cmd_rel_y", y});
    }
    out.push_back({"qp_status", static_cast<double>(o.status)});
    // The QP's ankle roll torques (what the joint boards are asked for).
    if (ankle_roll[0] >= 0) out.push_back({"l_ankle_roll_tau_cmd", o.tau(ankle_roll[0])});
    if (ankle_roll[1] >= 0) out.push_back({"r_ankle_roll_tau_cmd", o.tau(ankle_roll[1])});
    const char* pitch_names[3] = {"l_hip_pitch_tau_id", "l_knee_tau_id", "l_ankle_pitch_tau_id"};
    for (int i = 0; i < 3; ++i) {
      if (left_pitch[static_cast<std::size_t>(i)] >= 0) out.push_back({pitch_names[i], o.tau(left_pitch[static_cast<std::size_t>(i)])});
    }
    // Task-space tracking in the controller's own frame (its estimate): the
    // pelvis and torso tilt, and for the swinging sole the acceleration the
    // QP's q̈ gives (J q̈ + J̇v) beside the task's PD + feed-forward demand.
    const auto& terms = wbc.WholeBody().terms();
    auto slot = [&](const char* frame) -> const whole_body::FrameTerms<DefaultModel>* {
      for (int k = 0; k < terms.num_frames; ++k) {
        const auto& f = terms.frames[static_cast<std::size_t>(k)];
        if (std::string(DefaultModel::kFrames[static_cast<std::size_t>(f.frame)].name) == frame) return &f;
      }
      return nullptr;
    };
    auto tilt = [](const Eigen::Matrix3d& R, double& roll, double& pitch) {
      roll = std::atan2(R(2, 1), R(2, 2));
      pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
    };
    double roll = 0.0, pitch = 0.0;
    const Eigen::Quaterniond q_WB(q(6), q(3), q(4), q(5));
    tilt(q_WB.toRotationMatrix(), roll, pitch);
    out.push_back({"pelvis_roll_est", roll});
    out.push_back({"pelvis_pitch_est", pitch});
    // The columns do not depend on which frames the QP holds this tick
    // (none on the first ticks): a frame that is absent logs NaN, so every
    // row has the header's columns at any log rate.
    constexpr double kAbsent = std::numeric_limits<double>::quiet_NaN();
    const auto* torso = slot("torso");
    if (torso != nullptr) tilt(torso->R_WF, roll, pitch);
    out.push_back({"torso_roll_est", torso != nullptr ? roll : kAbsent});
    out.push_back({"torso_pitch_est", torso != nullptr ? pitch : kAbsent});
    const Eigen::Matrix<double, DefaultModel::kNv, 1> qdd = o.qdd;
    for (int s = 0; s < 2; ++s) {
      const char* side = s == 0 ? "l" : "r";
      const auto* f = slot(s == 0 ? "l_sole" : "r_sole");
      Eigen::Matrix<double, 6, 1> a = Eigen::Matrix<double, 6, 1>::Constant(kAbsent), v = a;
      double sole_roll = kAbsent, sole_pitch = kAbsent;
      if (f != nullptr) {
        a = f->J * qdd + f->bias;
        v = f->velocity;
        tilt(f->R_WF, sole_roll, sole_pitch);
      }
      out.push_back({std::string(side) + "_sole_az_qp", a(2)});
      out.push_back({std::string(side) + "_sole_ax_qp", a(0)});
      out.push_back({std::string(side) + "_sole_vz", v(2)});
      out.push_back({std::string(side) + "_sole_vx", v(0)});
      out.push_back({std::string(side) + "_sole_pitch_est", sole_pitch});
      out.push_back({std::string(side) + "_sole_wy", v(4)});
      out.push_back({std::string(side) + "_sole_wy_dot_qp", a(4)});
    }
    tilt(w.swing.R_W, roll, pitch);
    out.push_back({"swing_pitch", pitch});
    out.push_back({"swing_vz", w.swing.v_W.z()});
    out.push_back({"swing_az", w.swing.a_W.z()});
    out.push_back({"swing_vx", w.swing.v_W.x()});
    out.push_back({"swing_ax", w.swing.a_W.x()});
  };
  options.controller_qp_report = [](central::RobotController& c, double t_s, std::FILE* out) {
    WriteQpReport(static_cast<Controller&>(c).WholeBodyForDiagnostics(), t_s, out);
  };
  options.controller_statistics = [](central::RobotController& c, std::vector<std::pair<std::string, double>>& out) {
    const central::WholeBodyRobotStatistics& s = static_cast<Controller&>(c).Statistics();
    out.push_back({"ticks", static_cast<double>(s.ticks)});
    out.push_back({"waiting_ticks", static_cast<double>(s.waiting_ticks)});
    out.push_back({"qp_failures", static_cast<double>(s.qp_failures)});
    out.push_back({"iterations_max", static_cast<double>(s.max_iterations)});
    const uint64_t solved = s.ticks - s.waiting_ticks;
    out.push_back({"iterations_mean",
                   solved > 0 ? static_cast<double>(s.total_iterations) / static_cast<double>(solved) : 0.0});
    out.push_back({"faulted_joint_ticks", static_cast<double>(s.faulted_joint_ticks)});
    out.push_back({"estimator_rejections", static_cast<double>(s.estimator_rejections)});
    const auto& wbc = static_cast<Controller&>(c);
    // Ticks whose QP was infeasible with the joint bounds, solved without them.
    out.push_back({"joint_limit_relaxations", static_cast<double>(wbc.WholeBody().outputs().joint_limit_relaxations)});
    // The walk counters whenever a walk was asked for: a walk refused at its start runs no walk
    // tick, and hiding it would make a refused walk look like one never requested.
    if (s.walk_ticks > 0 || wbc.WalksRefused() > 0 || wbc.WalksFinished() > 0) {
      out.push_back({"walks_finished", static_cast<double>(wbc.WalksFinished())});
      out.push_back({"walks_refused", static_cast<double>(wbc.WalksRefused())});
    }
    if (s.walk_ticks > 0) {
      out.push_back({"walk_steps_started", static_cast<double>(s.walk_steps_started)});
      out.push_back({"walk_heel_strikes", static_cast<double>(s.walk_heel_strikes)});
      out.push_back({"walk_touchdowns_missed", static_cast<double>(s.walk_touchdowns_missed)});
      out.push_back({"walk_cop_boxes_shrunk", static_cast<double>(s.walk_cop_boxes_shrunk)});
      out.push_back({"walk_foothold_pivots", static_cast<double>(s.walk_foothold_pivots)});
      out.push_back({"walk_toe_offs", static_cast<double>(s.walk_toe_offs)});
      out.push_back({"walk_toe_pivots", static_cast<double>(s.walk_toe_pivots)});
      out.push_back({"walk_edge_pivots", static_cast<double>(s.walk_edge_pivots)});
      out.push_back({"walk_toe_pitch_hold_ticks", static_cast<double>(s.walk_toe_pitch_hold_ticks)});
      out.push_back({"walk_toe_pitch_max_rad", s.walk_toe_pitch_max_rad});
      out.push_back({"walk_recovery_steps", static_cast<double>(wbc.Walking().RecoverySteps())});
      out.push_back({"walk_dcm_error_max_m", s.walk_dcm_error_max_m});
      out.push_back({"walk_dcm_error_rms_m", std::sqrt(s.walk_dcm_error_sq_sum / static_cast<double>(s.walk_ticks))});
    }
  };
}

}  // namespace wbc::sim
