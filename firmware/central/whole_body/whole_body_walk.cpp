// The whole-body robot controller's walk mode (Hopkins et al. IV-B): the
// footstep plan built from the measured feet, the step behaviour's
// references (DCM momentum rates, CoM height, pelvis, swing foot) and the
// contact switches it asks for. Kept apart from the stand pipeline
// (whole_body_robot_controller.cpp) because each half is one person's read;
// the members are instantiated for the default robot here, the class itself
// in the other file.
#include <algorithm>
#include <cmath>
#include <limits>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/behaviour/estimator_contacts.hpp"
#include "firmware/central/whole_body/whole_body_robot_controller.hpp"

namespace wbc::central {
template <class Model>
bool WholeBodyRobotController<Model>::Walk(const WalkCommand& command) {
  if (mode_ != BehaviourMode::kStand || walk_requested_) return false;
  if (stand_.State() != behaviour::StandState::kSteady || stand_.CurrentSupport() != behaviour::Support::kDouble) {
    if (started_) return false;  // walks start from double support
  }
  if (!std::isfinite(command.start_after_s) || !std::isfinite(command.distance)) return false;
  walk_command_ = command;
  walk_requested_ = true;
  walk_start_tick_ = ticks_started_ + static_cast<uint64_t>(std::max(0.0, command.start_after_s) / setup_.controller.dt);
  return true;
}

template <class Model>
void WholeBodyRobotController<Model>::MeasureForWalk(const RobotInput& input) {
  MeasureForStand();  // CoM, momentum, soles from the model update
  behaviour::WalkingMeasurement& m = walk_measured_;
  m.p_WCom = stand_measured_.p_WCom;
  m.v_WCom = stand_measured_.v_WCom;
  m.k_WCom = stand_measured_.k_WCom;
  m.sole = stand_measured_.sole;
  for (int s = 0; s < 2; ++s) {
    const auto su = static_cast<std::size_t>(s);
    // Heel strike from the sole's own force sensor (normal force on the
    // foot, sole frame); a missing or non-finite sample counts as "not
    // loaded" in the step machine, never as a touchdown.
    const hal::WrenchSample& w = input.sole_wrench[su];
    m.sole_force_z_N[su] = w.valid ? static_cast<double>(w.force_S_N[2]) : std::numeric_limits<double>::quiet_NaN();
    m.knee_pitch_rad[su] = knee_joint_[s] >= 0 ? q_j_(knee_joint_[s]) : 0.0;
    m.ankle_pitch_rad[su] = ankle_joint_[s] >= 0 ? q_j_(ankle_joint_[s]) : 0.0;
    // The toe pitch since the toe-off began (the machine holds it at its
    // critical value: hold_toe_pitch); 0 for a flat foot.
    m.toe_pitch_rad[su] = behaviour::IsToeOff(toe_mode_[su])
        ? behaviour::ToePitch(toe_off_R_WS_start_[su], m.sole[su].q_W.normalized().toRotationMatrix())
        : 0.0;
    const double fz = m.sole_force_z_N[su];
    sole_cop_measured_S_[su] = std::isfinite(fz) && std::abs(fz) > 1e-6
        ? Eigen::Vector2d(-static_cast<double>(w.torque_S_Nm[1]) / fz, static_cast<double>(w.torque_S_Nm[0]) / fz)
        : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    // On its area, as the estimator's fixed feet are, and no edge under it
    // found this stance (its partial foothold's box still whole).
    m.sole_on_ground[su] = std::isfinite(fz) && fz >= setup_.walking.estimator_contact_force_N &&
                           behaviour::CopInsideSole(sole_cop_measured_S_[su], sole_box_S_[su],
                                                    setup_.walking.estimator_edge_margin_m) &&
                           !partial_foothold_[su].Shrunk();
    m.sole_cop_S[su] = sole_cop_measured_S_[su];
  }
}

template <class Model>
bool WholeBodyRobotController<Model>::StartWalk(const RobotInput& input) {
  walk_requested_ = false;
  if (!dcm_balance_) {  // walking needs the momentum-rate tasks
    ++walks_refused_;
    return false;
  }
  MeasureForWalk(input);
  behaviour::StanceFeet start;
  start.sole = walk_measured_.sole;
  behaviour::FootstepPlan& plan = walk_plan_;
  plan = behaviour::FootstepPlan{};
  bool built = true;
  switch (walk_command_.kind) {
    case WalkCommand::Kind::kPlan: {
      // Footholds given in the frame of the middle of the feet.
      const behaviour::SolePose mid = behaviour::MidFeet(start.sole[0], start.sole[1]);
      const Eigen::Matrix3d R_WM = Eigen::AngleAxisd(behaviour::Yaw(mid.q_W), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      plan = walk_command_.plan;
      for (int i = 0; i < plan.num_steps; ++i) {
        behaviour::Footstep& st = plan.steps[static_cast<std::size_t>(i)];
        st.target.p_W = mid.p_W + R_WM * st.target.p_W;
        st.target.q_W = Eigen::Quaterniond(R_WM) * st.target.q_W;
      }
      break;
    }
    case WalkCommand::Kind::kStraight:
      built = behaviour::WalkStraight(start, walk_command_.steps, walk_command_.distance, walk_command_.timing, plan);
      break;
    case WalkCommand::Kind::kSideways:
      built = behaviour::WalkSideways(start, walk_command_.steps, walk_command_.distance, walk_command_.timing, plan);
      break;
    case WalkCommand::Kind::kTurn:
      built = behaviour::TurnInPlace(start, walk_command_.distance, walk_command_.max_turn_step_rad,
                                     walk_command_.timing, plan);
      break;
  }
  behaviour::WalkingConfig config = setup_.walking;
  config.mass_kg = Model::kTotalMass;
  config.com_height_m = walk_measured_.p_WCom.z() - 0.5 * (start.sole[0].p_W.z() + start.sole[1].p_W.z());
  // Toe-off (config.machine.enable_toe_off): the machine's contact modes
  // become the sole contacts' toe strip and toe-edge pivot (ApplyToeOff).
  // The recovery step's stance test: the CoP the QP can reach on each sole.
  config.recovery.stance_cop_box_S = cop_box_S_;
  if (!built || walking_->Start(plan, walk_measured_, config) != behaviour::WalkingStatus::kOk) {
    ++walks_refused_;
    return false;
  }
  mode_ = BehaviourMode::kWalk;
  // The step plan moves the weight (and with transfer_split_weight the
  // transfers' split follows it: ApplyTransferSplit).
  if (task_split_ >= 0) wbc_->SetTaskEnabled(task_split_, false);
  transfer_split_.Reset();
  if (task_pelvis_ >= 0) wbc_->SetTaskEnabled(task_pelvis_, true);
  // The start feet are new stances for the partial footholds: their boxes
  // whole (before, the first stance of a walk had an empty box to cut and
  // a later walk began with the last one's cuts).
  ResetPartialFootholds();
  return true;
}

template <class Model>
void WholeBodyRobotController<Model>::ResetPartialFootholds() {
  for (int s = 0; s < 2; ++s) {
    const auto su = static_cast<std::size_t>(s);
    if (partial_foothold_[su].Shrunk() && contact_[s] >= 0) wbc_->ResetContactCopBox(contact_[s]);
    partial_foothold_[su].Reset(cop_box_S_[su]);
  }
}

template <class Model>
void WholeBodyRobotController<Model>::EndWalk() {
  mode_ = BehaviourMode::kStand;
  ResetPartialFootholds();  // the stand has the whole soles
  for (int s = 0; s < 2; ++s) {
    if (task_swing_[s] >= 0) wbc_->SetTaskEnabled(task_swing_[s], false);
    if (contact_[s] >= 0) wbc_->SetContactActive(contact_[s], true);
    foot_in_contact_[static_cast<std::size_t>(s)] = true;
  }
  if (task_split_ >= 0) {
    wbc_->SetTaskEnabled(task_split_, true);
    wbc_->SetTaskWeight(task_split_, setup_.controller.tasks[static_cast<std::size_t>(task_split_)].weight);
  }
  for (int s = 0; s < 2; ++s) {
    EndToeOff(s);
    if (edge_pivot_set_[static_cast<std::size_t>(s)] && contact_[s] >= 0) wbc_->ClearContactPivotLine(contact_[s]);
    edge_pivot_set_[static_cast<std::size_t>(s)] = false;
    edge_contact_[static_cast<std::size_t>(s)].Yield();
    if (other_sole_narrowed_[static_cast<std::size_t>(s)] && contact_[s] >= 0) wbc_->ResetContactCopBox(contact_[s]);
    other_sole_narrowed_[static_cast<std::size_t>(s)] = false;
  }
  if (task_pelvis_ >= 0) wbc_->SetTaskEnabled(task_pelvis_, false);
  setup_.support_fraction_left = 0.5;
  com_offset_.setZero();
  // Stand again over the feet where they are now.
  StartReferences();
}

template <class Model>
void WholeBodyRobotController<Model>::ApplyContacts(const std::array<behaviour::FootContact, 2>& contacts) {
  for (int s = 0; s < 2; ++s) {
    const behaviour::FootContact& c = contacts[static_cast<std::size_t>(s)];
    const bool swinging = c.mode == behaviour::ContactMode::kSwing;
    // The step machine's ramp is the WBC contact's force-bound ramp
    // (Hopkins IV-B): one ramp, so the foot the QP still loads is the foot
    // the machine still counts as loaded; at 0 the contact takes off, and a
    // landing foot's contact comes back with the machine's reloading ramp.
    const double ramp = swinging ? 0.0 : std::clamp(c.ramp, 0.0, 1.0);
    if (contact_[s] >= 0) wbc_->SetContactRamp(contact_[s], std::isfinite(ramp) ? ramp : 0.0);
    foot_in_contact_[static_cast<std::size_t>(s)] = !swinging;
  }
  // The estimator's fixed feet: only the loaded ones standing on their
  // soles (a landed foot the QP does not load rebounds and slides; a sole
  // loaded on its edge rotates about it: either would drag the base estimate
  // and the DCM with it; docs/balance-walking.md, issue 8).
  foot_in_contact_ = behaviour::LoadedContacts(foot_in_contact_, walk_measured_.sole_force_z_N, sole_cop_measured_S_,
                                               sole_box_S_, setup_.walking.estimator_contact_force_N,
                                               setup_.walking.estimator_edge_margin_m);
  // A sole pivoting about its toe edge turns: it is no fixed foot, while
  // the other foot is one.
  for (int s = 0; s < 2; ++s) {
    const auto su = static_cast<std::size_t>(s);
    if (contacts[su].mode == behaviour::ContactMode::kToePivot && foot_in_contact_[1 - su]) foot_in_contact_[su] = false;
  }
}

template <class Model>
void WholeBodyRobotController<Model>::ApplyTransferSplit(const behaviour::WalkingReferences& r) {
  const double weight = setup_.walking.transfer_split_weight;
  if (task_split_ < 0 || !(weight > 0.0)) return;
  const behaviour::TransferSplitOutput split =
      transfer_split_.Update(r.phase, r.events, r.contacts, r.momentum.p_WCmp.template head<2>(),
                             walk_measured_.sole[0].p_W.template head<2>(), walk_measured_.sole[1].p_W.template head<2>());
  wbc_->SetTaskEnabled(task_split_, split.enabled);
  if (!split.enabled) return;
  wbc_->SetTaskWeight(task_split_, weight);
  wbc_->SetWeightDistribution(task_split_, split.share_left);
}

template <class Model>
void WholeBodyRobotController<Model>::RestoreFootholdCopBox(int s) {
  // The sole's CoP box as its partial foothold has it (the whole box if none).
  const behaviour::PartialFoothold& pf = partial_foothold_[static_cast<std::size_t>(s)];
  const behaviour::CopBox& b = pf.Box();
  if (!pf.Shrunk() || !wbc_->SetContactCopBox(contact_[s], whole_body::SoleRectangle{b.x_min, b.x_max, b.y_min, b.y_max})) {
    wbc_->ResetContactCopBox(contact_[s]);
  }
}

template <class Model>
void WholeBodyRobotController<Model>::EndToeOff(int s) {
  const auto su = static_cast<std::size_t>(s);
  if (contact_[s] >= 0 && behaviour::IsToeOff(toe_mode_[su])) {
    wbc_->ClearContactPivotLine(contact_[s]);
    RestoreFootholdCopBox(s);
  }
  toe_mode_[su] = behaviour::ContactMode::kFull;
}

template <class Model>
void WholeBodyRobotController<Model>::ApplyToeOff(const behaviour::WalkingReferences& r) {
  for (int s = 0; s < 2; ++s) {
    const auto su = static_cast<std::size_t>(s);
    const behaviour::ContactMode mode = r.contacts[su].mode;
    if (contact_[s] < 0) continue;
    if (!behaviour::IsToeOff(mode)) {
      EndToeOff(s);
      toe_mode_[su] = mode;
      continue;
    }
    if (!behaviour::IsToeOff(toe_mode_[su])) {
      toe_off_R_WS_start_[su] = walk_measured_.sole[su].q_W.normalized().toRotationMatrix();
      ++stats_.walk_toe_offs;
    }
    if (mode == behaviour::ContactMode::kToePivot && toe_mode_[su] != behaviour::ContactMode::kToePivot) {
      ++stats_.walk_toe_pivots;
    }
    stats_.walk_toe_pitch_max_rad = std::max(stats_.walk_toe_pitch_max_rad, walk_measured_.toe_pitch_rad[su]);
    const behaviour::PartialFoothold& pf = partial_foothold_[su];
    const behaviour::ToeOffContact toe =
        behaviour::ToeOffContactOf(sole_box_S_[su], cop_box_S_[su], pf.Shrunk() ? &pf.Box() : nullptr, setup_.walking.toe_off);
    if (mode == behaviour::ContactMode::kToeShifted) {
      wbc_->SetContactCopBox(contact_[s], whole_body::SoleRectangle{toe.box.x_min, toe.box.x_max, toe.box.y_min, toe.box.y_max});
    } else {
      whole_body::PivotLine line;
      line.a_S = toe.a_S;
      line.b_S = toe.b_S;
      line.hold_rotation = r.hold_toe_pitch;
      line.hold_damping_per_s = setup_.walking.toe_off.hold_damping_per_s;
      wbc_->SetContactPivotLine(contact_[s], line);
      if (r.hold_toe_pitch) ++stats_.walk_toe_pitch_hold_ticks;
    }
    toe_mode_[su] = mode;
  }
}

template <class Model>
void WholeBodyRobotController<Model>::SetWalkReferences(const RobotInput& input) {
  MeasureForWalk(input);
  behaviour::WalkingReferences& r = walk_refs_;
  if (!walking_->Tick(walk_measured_, setup_.controller.dt, r) || !r.valid) {
    // A failed replan or a bad measurement: stand where the feet are.
    ++walks_refused_;
    EndWalk();
    SetReferences();
    return;
  }
  ++stats_.walk_ticks;
  if (r.events & behaviour::kLiftOff) ++stats_.walk_steps_started;
  if (r.events & (behaviour::kHeelStrikeEarly | behaviour::kHeelStrikeOnTime | behaviour::kHeelStrikeLate)) {
    ++stats_.walk_heel_strikes;
  }
  if (r.events & behaviour::kTouchdownMissed) ++stats_.walk_touchdowns_missed;
  const double dcm_error = (r.momentum.xi - r.dcm.xi).template head<2>().norm();
  stats_.walk_dcm_error_max_m = std::max(stats_.walk_dcm_error_max_m, dcm_error);
  stats_.walk_dcm_error_sq_sum += dcm_error * dcm_error;
  wbc_->SetMomentumReference(task_linear_momentum_, Model::kTotalMass * walk_measured_.v_WCom, r.momentum.l_dot_W);
  if (task_angular_momentum_ >= 0) {
    wbc_->SetMomentumReference(task_angular_momentum_, Eigen::Vector3d::Zero(), r.momentum.k_dot_W);
  }
  // The com task keeps only its height row: the plan's CoM height.
  wbc_->SetComReference(task_com_, r.p_WCom, r.v_WCom);
  if (task_torso_ >= 0) {
    typename Wbc::Vector6 w = Wbc::Vector6::Zero(), w_dot = Wbc::Vector6::Zero();
    w.template tail<3>() = r.pelvis.w;
    w_dot.template tail<3>() = r.pelvis.w_dot;
    wbc_->SetFrameReference(task_torso_, r.pelvis.R, Eigen::Vector3d::Zero(), w, w_dot);
  }
  if (task_pelvis_ >= 0) {
    // The pelvis itself: the torso task alone lets the waist joints take up
    // the pelvis's pitch and roll in single support (-0.3..+0.14 rad measured).
    typename Wbc::Vector6 w = Wbc::Vector6::Zero(), w_dot = Wbc::Vector6::Zero();
    w.template tail<3>() = r.pelvis.w;
    w_dot.template tail<3>() = r.pelvis.w_dot;
    wbc_->SetFrameReference(task_pelvis_, r.pelvis.R, Eigen::Vector3d::Zero(), w, w_dot);
  }
  if (task_posture_ >= 0) {
    JointVector q_d;
    for (int k = 0; k < kNj; ++k) q_d(k) = setup_.posture_rad[static_cast<std::size_t>(k)];
    wbc_->SetPostureReference(task_posture_, q_d);
  }
  const bool single_support = r.phase == behaviour::StepPhase::kSingleSupport;
  for (int s = 0; s < 2; ++s) {
    if (task_swing_[s] < 0) continue;
    const bool swinging = single_support && r.swing_active && behaviour::Index(r.swing_foot) == s;
    wbc_->SetTaskEnabled(task_swing_[s], swinging);
    if (swinging) {
      typename Wbc::Vector6 v = Wbc::Vector6::Zero(), a = Wbc::Vector6::Zero();
      v << r.swing.v_W, r.swing.w_W;
      a << r.swing.a_W, r.swing.w_dot_W;
      wbc_->SetFrameReference(task_swing_[s], r.swing.R_W, r.swing.p_W, v, a);
    }
    SetSwingCompliance(s, swinging && r.swing_touching);
  }
  ApplyContacts(r.contacts);
  ApplyTransferSplit(r);
  UpdatePartialFootholds(r.contacts);
  // The toe-off last: a sole in toe-off has the contact line and box the
  // toe-off gives it, whatever the edge contacts did to it before.
  ApplyEdgeContacts(r);
  ApplyToeOff(r);
  if (r.phase == behaviour::StepPhase::kDone) {
    ++walks_finished_;
    EndWalk();
  }
}

template <class Model>
void WholeBodyRobotController<Model>::SetSwingCompliance(int s, bool touching) {
  // A swing foot that touched the ground (early on a step or a slope, or on
  // its heel or toe edge) is no longer turned to the planned orientation:
  // the stiffness of its roll and pitch rows (world x, y) is scaled down, the
  // damping kept, so that the contact's own torque tilts the sole flat onto
  // what it hit, while the position rows keep pressing it down and the
  // heel-strike force builds up.
  const auto& nominal = setup_.controller.tasks[static_cast<std::size_t>(task_swing_[s])];
  std::array<double, 6> kp = nominal.kp;
  if (touching) {
    const double scale = std::clamp(setup_.walking.touchdown_tilt_stiffness_scale, 0.0, 1.0);
    kp[3] *= scale;
    kp[4] *= scale;
  }
  wbc_->SetTaskGains(task_swing_[s], kp, nominal.kd);
}

template <class Model>
void WholeBodyRobotController<Model>::UpdatePartialFootholds(const std::array<behaviour::FootContact, 2>& contacts) {
  // A sole resting on an edge: the CoP the QP commanded on it last tick
  // against the one its F/T sensor measures (partial_foothold.hpp). A
  // swinging foot's box is whole again for its next landing.
  const typename Wbc::Outputs& o = wbc_->outputs();
  for (int s = 0; s < 2; ++s) {
    const auto su = static_cast<std::size_t>(s);
    if (contact_[s] < 0) continue;
    behaviour::PartialFoothold& pf = partial_foothold_[su];
    if (contacts[su].mode == behaviour::ContactMode::kSwing) {
      if (pf.Shrunk()) wbc_->ResetContactCopBox(contact_[s]);
      pf.Reset(cop_box_S_[su]);
      continue;
    }
    // In a toe-off the box is the toe's (ApplyToeOff): the heel is meant to
    // unload, which is no partial foothold; the foothold's box is kept as it
    // was for the toe strip to be cut to.
    if (behaviour::IsToeOff(contacts[su].mode)) continue;
    const Eigen::Vector2d cop_commanded_S = o.cop[static_cast<std::size_t>(contact_[s])];
    const behaviour::PartialFootholdConfig& config = setup_.walking.partial_foothold;
    const double fz = walk_measured_.sole_force_z_N[su];
    const bool pinned = pf.Update(cop_commanded_S, sole_cop_measured_S_[su], fz, setup_.controller.dt, config);
    const Eigen::Vector3d w_S = walk_measured_.sole[su].q_W.normalized().conjugate() * sole_w_W_[su];
    const bool pivoted = pf.UpdatePivot(w_S, sole_cop_measured_S_[su], fz, setup_.controller.dt, config);
    const behaviour::CopBox& b = pf.Box();
    if ((pinned || pivoted) &&
        wbc_->SetContactCopBox(contact_[s], whole_body::SoleRectangle{b.x_min, b.x_max, b.y_min, b.y_max})) {
      ++stats_.walk_cop_boxes_shrunk;
      if (pivoted) ++stats_.walk_foothold_pivots;
    }
  }
}

template <class Model>
void WholeBodyRobotController<Model>::ApplyEdgeContacts(const behaviour::WalkingReferences& r) {
  // A sole that landed on its toe or heel edge (edge_contact.hpp): until its
  // other edge is down, its contact is that edge, the rotation driven flat.
  const behaviour::EdgeContactConfig& config = setup_.walking.edge_contact;
  // Off (the default), nothing below is ever set: no sole's orientation to
  // build, no box to narrow, every tick.
  if (!config.enabled) return;
  for (int s = 0; s < 2; ++s) {
    const auto su = static_cast<std::size_t>(s);
    if (contact_[s] < 0) continue;
    behaviour::SoleEdgeContact& edge = edge_contact_[su];
    const behaviour::ContactMode mode = r.contacts[su].mode;
    behaviour::EdgeContactOutput out;
    if (mode == behaviour::ContactMode::kSwing) {
      if (r.swing_active && behaviour::Index(r.swing_foot) == s) edge.Swing(r.swing.R_W);
    } else if (behaviour::IsToeOff(mode)) {
      edge.Yield();
      edge_pivot_set_[su] = false;  // the toe-off owns the contact's line now (ApplyToeOff)
      continue;
    } else {
      out = edge.Update(sole_cop_measured_S_[su], walk_measured_.sole_force_z_N[su],
                        walk_measured_.sole[su].q_W.normalized().toRotationMatrix(), sole_box_S_[su], config,
                        setup_.controller.dt);
    }
    if (!out.pivot) {
      if (edge_pivot_set_[su]) wbc_->ClearContactPivotLine(contact_[s]);
      edge_pivot_set_[su] = false;
      continue;
    }
    const behaviour::CopBox& box = sole_box_S_[su];
    whole_body::PivotLine line;
    line.a_S = Eigen::Vector2d(out.edge_x_S, box.y_min);
    line.b_S = Eigen::Vector2d(out.edge_x_S, box.y_max);
    line.hold_rotation = true;
    line.hold_damping_per_s = config.damping_per_s;
    line.hold_acceleration_rad_per_s2 = out.rotation_acceleration;
    if (wbc_->SetContactPivotLine(contact_[s], line)) {
      if (!edge_pivot_set_[su]) ++stats_.walk_edge_pivots;
      edge_pivot_set_[su] = true;
    }
  }
  // The other sole, loaded flat, keeps its CoP other_sole_margin_m off its
  // toe and heel edges meanwhile: with the landing sole held to its edge the
  // QP put the net CoP the plan asks for onto the other sole's far edge, and
  // that sole tipped onto it (the slope down: DCM error 24 -> 64 mm).
  for (int s = 0; s < 2; ++s) {
    const auto su = static_cast<std::size_t>(s);
    if (contact_[s] < 0) continue;
    const behaviour::PartialFoothold& pf = partial_foothold_[su];
    const bool narrow = edge_pivot_set_[1 - su] && !edge_pivot_set_[su] && config.other_sole_margin_m > 0.0 &&
                        r.contacts[su].mode == behaviour::ContactMode::kFull;
    if (narrow) {
      behaviour::CopBox b = pf.Shrunk() ? pf.Box() : cop_box_S_[su];
      const double mid = 0.5 * (b.x_min + b.x_max);
      b.x_min = std::min(b.x_min + config.other_sole_margin_m, mid);
      b.x_max = std::max(b.x_max - config.other_sole_margin_m, mid);
      other_sole_narrowed_[su] =
          wbc_->SetContactCopBox(contact_[s], whole_body::SoleRectangle{b.x_min, b.x_max, b.y_min, b.y_max});
    } else if (other_sole_narrowed_[su]) {
      other_sole_narrowed_[su] = false;
      // A toe-off that began meanwhile has set its own box (ApplyToeOff).
      RestoreFootholdCopBox(s);
    }
  }
}

// (Clang's -Wpedantic refuses a typedef as the qualifier of an explicit instantiation.)
template bool WholeBodyRobotController<robots::default_robot::Model>::Walk(const WalkCommand&);
template void WholeBodyRobotController<robots::default_robot::Model>::MeasureForWalk(const RobotInput&);
template bool WholeBodyRobotController<robots::default_robot::Model>::StartWalk(const RobotInput&);
template void WholeBodyRobotController<robots::default_robot::Model>::EndWalk();
template void WholeBodyRobotController<robots::default_robot::Model>::ApplyContacts(
    const std::array<behaviour::FootContact, 2>&);
template void WholeBodyRobotController<robots::default_robot::Model>::SetWalkReferences(const RobotInput&);
template void WholeBodyRobotController<robots::default_robot::Model>::SetSwingCompliance(int, bool);
template void WholeBodyRobotController<robots::default_robot::Model>::ApplyToeOff(const behaviour::WalkingReferences&);
template void WholeBodyRobotController<robots::default_robot::Model>::EndToeOff(int);
template void WholeBodyRobotController<robots::default_robot::Model>::RestoreFootholdCopBox(int);
template void WholeBodyRobotController<robots::default_robot::Model>::ApplyTransferSplit(const behaviour::WalkingReferences&);
template void WholeBodyRobotController<robots::default_robot::Model>::ApplyEdgeContacts(const behaviour::WalkingReferences&);
template void WholeBodyRobotController<robots::default_robot::Model>::ResetPartialFootholds();
template void WholeBodyRobotController<robots::default_robot::Model>::UpdatePartialFootholds(
    const std::array<behaviour::FootContact, 2>&);

}  // namespace wbc::central
