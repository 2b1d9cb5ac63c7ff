// The whole-body robot controller, instantiated for the default robot only
// here (the fixed-size model templates are slow to compile).
#include "firmware/central/whole_body/whole_body_robot_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "codegen/fixed/centroidal.hpp"
#include "codegen/fixed/forward_kinematics.hpp"
#include "control/estimation/hal_imu.hpp"
#include "control/behaviour/support_share.hpp"

namespace wbc::central {
namespace {

template <class Model>
int FrameIndex(const char* name) {
  for (int f = 0; f < Model::kNumFrames; ++f) {
    if (std::strcmp(Model::kFrames[static_cast<std::size_t>(f)].name, name) == 0) return f;
  }
  return -1;
}

template <class Model>
int JointIndex(const char* name) {
  for (int j = 0; j < Model::kNumJoints; ++j) {
    if (std::strcmp(Model::kJoints[static_cast<std::size_t>(j)].name, name) == 0) return j;
  }
  return -1;
}

template <class Model>
int TaskIndex(const whole_body::ControllerConfig& c, const char* name) {
  for (int i = 0; i < c.num_tasks; ++i) {
    if (std::strncmp(c.tasks[static_cast<std::size_t>(i)].name, name, whole_body::kNameLength) == 0) return i;
  }
  return -1;
}

/// With DCM balance the momentum-rate tasks balance the robot and the CoM
/// task keeps only its height row: two horizontal laws would fight.
template <class Model>
whole_body::ControllerConfig BalanceConfig(const WholeBodyRobotSetup<Model>& setup) {
  whole_body::ControllerConfig c = setup.controller;
  const int linear = TaskIndex<Model>(c, "linear_momentum");
  const int angular = TaskIndex<Model>(c, "angular_momentum");
  const int com = TaskIndex<Model>(c, "com");
  if (!setup.dcm_balance || linear < 0) return c;
  c.tasks[static_cast<std::size_t>(linear)].enabled = true;
  if (angular >= 0) c.tasks[static_cast<std::size_t>(angular)].enabled = true;
  if (com >= 0) {
    auto& axes = c.tasks[static_cast<std::size_t>(com)].axes;
    axes[0] = axes[1] = false;
  }
  return c;
}

/// The rotation about world z closest to R (its yaw), so the torso is held upright.
Eigen::Matrix3d YawOnly(const Eigen::Matrix3d& R) {
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

template <class Model>
WholeBodyRobotController<Model>::WholeBodyRobotController(const WholeBodyRobotSetup<Model>& setup,
                                                          const std::array<int, kNj>& can_index)
    : setup_(setup),
      can_index_(can_index),
      wbc_(std::make_unique<Wbc>(BalanceConfig(setup))),
      estimator_(std::make_unique<Estimator>(setup.estimator)),
      output_(std::make_unique<output::JointSetpointStage<Model>>(setup.joint_output, setup.controller.dt)),
      data_(std::make_unique<model::Data<Model, double>>()),
      walking_(std::make_unique<behaviour::WalkingController>()) {
  left_sole_ = FrameIndex<Model>("l_sole");
  right_sole_ = FrameIndex<Model>("r_sole");
  task_com_ = wbc_->FindTask("com");
  task_torso_ = wbc_->FindTask("torso");
  task_posture_ = wbc_->FindTask("posture");
  task_split_ = wbc_->FindTask("split");
  task_linear_momentum_ = wbc_->FindTask("linear_momentum");
  task_angular_momentum_ = wbc_->FindTask("angular_momentum");
  dcm_balance_ = setup_.dcm_balance && task_linear_momentum_ >= 0;
  // Walking: the swing-foot pose tasks (enabled only on the swinging sole)
  // and the joints the step machine's toe-off check reads.
  task_swing_[0] = wbc_->FindTask("l_swing");
  task_swing_[1] = wbc_->FindTask("r_swing");
  task_pelvis_ = wbc_->FindTask("pelvis");
  contact_[0] = wbc_->FindContact("l_sole");
  contact_[1] = wbc_->FindContact("r_sole");
  for (int s = 0; s < 2; ++s) {
    if (contact_[s] < 0) continue;
    const whole_body::ContactConfig& c = setup_.controller.contacts[static_cast<std::size_t>(contact_[s])];
    const whole_body::SoleRectangle sole = whole_body::SoleRectangleOf(c), cop = whole_body::CopRectangleOf(c);
    sole_box_S_[static_cast<std::size_t>(s)] = {sole.x_min, sole.x_max, sole.y_min, sole.y_max};
    cop_box_S_[static_cast<std::size_t>(s)] = {cop.x_min, cop.x_max, cop.y_min, cop.y_max};
  }
  knee_joint_[0] = JointIndex<Model>("l_knee_pitch");
  knee_joint_[1] = JointIndex<Model>("r_knee_pitch");
  ankle_joint_[0] = JointIndex<Model>("l_ankle_pitch");
  ankle_joint_[1] = JointIndex<Model>("r_ankle_pitch");
  if (!wbc_->ConfigOk()) {
    config_error_ = wbc_->ConfigError();
  } else if (!output_->configured()) {
    config_error_ = "joint output table refused (joint_setpoints.hpp IsValid)";
  } else if (!tau_lead_.Configure(setup_.tau_lead_s, setup_.tau_lead_filter_s, setup_.controller.dt)) {
    config_error_ = "torque lead refused (tau_lead_s finite and >= 0, tau_lead_filter_s > 0)";
  } else if (!setup_.use_input_base && !estimator_->configured()) {
    config_error_ = "estimator: the IMU frame is not on the base body";
  } else if (left_sole_ < 0 || right_sole_ < 0) {
    config_error_ = "the model has no l_sole / r_sole frames";
  } else if (task_com_ < 0) {
    config_error_ = "the controller configuration has no task named 'com'";
  }
  if (!setup_.use_input_base) {
    estimator_->AddContactFrame(left_sole_);
    estimator_->AddContactFrame(right_sole_);
  }
}

template <class Model>
WholeBodyRobotController<Model>::~WholeBodyRobotController() = default;

template <class Model>
void WholeBodyRobotController<Model>::SetPosture(const std::array<double, kNj>& posture_rad) {
  setup_.posture_rad = posture_rad;
}

template <class Model>
void WholeBodyRobotController<Model>::SetSupportFractionLeft(double fraction) {
  if (std::isfinite(fraction)) setup_.support_fraction_left = std::clamp(fraction, 0.0, 1.0);
}

template <class Model>
void WholeBodyRobotController<Model>::SetComOffset(double dx_m, double dy_m) {
  if (std::isfinite(dx_m) && std::isfinite(dy_m)) com_offset_ = {dx_m, dy_m};
}

template <class Model>
void WholeBodyRobotController<Model>::SetComHeightOffset(double dz_m) {
  if (std::isfinite(dz_m)) com_height_offset_ = std::clamp(dz_m, -0.25, 0.05);
}

template <class Model>
bool WholeBodyRobotController<Model>::SetTaskActivation(const char* task, bool enabled, double weight, int level) {
  const int t = task != nullptr ? wbc_->FindTask(task) : -1;
  if (t < 0 || !std::isfinite(weight) || weight < 0.0) return false;
  return wbc_->SetTaskEnabled(t, enabled) && wbc_->SetTaskWeight(t, weight) && wbc_->SetTaskLevel(t, level);
}

template <class Model>
bool WholeBodyRobotController<Model>::ReadJoints(const RobotInput& input) {
  const std::vector<JointSnapshot>& joints = *input.joints;
  bool all_heard = true;
  for (int k = 0; k < kNj; ++k) {
    const std::size_t ku = static_cast<std::size_t>(k);
    const int c = can_index_[ku];
    if (c < 0) {  // not on any bus: it stays at the posture
      q_j_(k) = setup_.posture_rad[ku];
      qd_j_(k) = 0.0;
      faulted_[ku] = false;
      continue;
    }
    const JointSnapshot& s = joints[static_cast<std::size_t>(c)];
    const uint8_t health = input.joint_health != nullptr ? (*input.joint_health)[static_cast<std::size_t>(c)] : 0;
    faulted_[ku] = !s.fresh || health != kJointHealthy;
    if (!s.ever_received) {
      all_heard = false;
      continue;
    }
    // A faulted joint keeps its last value in the model (its own command is the safe one).
    if (!faulted_[ku]) {
      q_j_(k) = static_cast<double>(s.state.position_rad);
      qd_j_(k) = static_cast<double>(s.state.velocity_rad_per_s);
    }
  }
  return all_heard;
}

template <class Model>
bool WholeBodyRobotController<Model>::UpdateBase(const RobotInput& input) {
  constexpr int kNv = Model::kNv;
  if (setup_.use_input_base) {
    if (!input.base.valid) return false;
    q_.template head<3>() = Eigen::Vector3d(input.base.p_WB[0], input.base.p_WB[1], input.base.p_WB[2]);
    for (int i = 0; i < 4; ++i) q_(3 + i) = input.base.quaternion_WB_xyzw[i];
    q_.template tail<kNj>() = q_j_;
    v_.template head<3>() = Eigen::Vector3d(input.base.v_B[0], input.base.v_B[1], input.base.v_B[2]);
    v_.template segment<3>(3) = Eigen::Vector3d(input.base.w_B[0], input.base.w_B[1], input.base.w_B[2]);
    v_.template tail<kNv - 6>() = qd_j_;
    return true;
  }
  const estimation::ImuMeasurement imu = estimation::FromHal(input.imu);
  if (!started_) {
    // The world frame: z up through the middle of the soles, which rest at z = 0.
    if (!estimator_->Initialize(Eigen::Vector3d::Zero(), imu, q_j_)) return false;
    model::ConfigVector<Model, double> q0 = estimator_->q();
    model::ForwardKinematics(*data_, q0);
    Eigen::Matrix3d R;
    Eigen::Vector3d p_l, p_r;
    model::FramePose(*data_, left_sole_, R, p_l);
    model::FramePose(*data_, right_sole_, R, p_r);
    if (!estimator_->Initialize(-0.5 * (p_l + p_r), imu, q_j_)) return false;
  }
  // The feet the behaviour has on the ground (standing: both; walking: the
  // step machine's, the swinging foot's leg kinematics do not say where the base is).
  typename Estimator::ContactInput contacts{};
  contacts.in_contact[0] = foot_in_contact_[0];
  contacts.in_contact[1] = foot_in_contact_[1];
  const estimation::EstimatorStatus status = estimator_->Update(imu, q_j_, qd_j_, contacts);
  if (status != estimation::EstimatorStatus::kOk) ++stats_.estimator_rejections;
  if (status == estimation::EstimatorStatus::kNotInitialized) return false;
  q_ = estimator_->q();
  v_ = estimator_->v();
  return true;
}

template <class Model>
void WholeBodyRobotController<Model>::MeasureAtStart() {
  // Once, before the first QP tick (no model terms yet): CoM, its velocity and the angular momentum about it from the centroidal
  // momentum h_G = A v = [m v_com; k].
  model::JacobianMatrix<Model, double> A;
  Eigen::Vector3d com;
  model::CentroidalMomentumMatrix(*data_, q_, A, com);
  const model::Vector6<double> h = A * v_;
  behaviour::StandMeasurement& m = stand_measured_;
  m.p_WCom = com;
  m.v_WCom = h.template head<3>() / Model::kTotalMass;
  m.k_WCom = h.template tail<3>();
  const int soles[2] = {left_sole_, right_sole_};
  for (int s = 0; s < 2; ++s) {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    model::FramePose(*data_, soles[s], R, p);
    m.sole[static_cast<std::size_t>(s)].p_W = p;
    m.sole[static_cast<std::size_t>(s)].q_W = Eigen::Quaterniond(R);
    // The controller's own last normal forces: the sole sensors' frames and
    // signs are the robot configuration's business, not this balance loop's.
    m.sole_force_z_N[static_cast<std::size_t>(s)] = wbc_->outputs().wrench_W[static_cast<std::size_t>(s)](2);
  }
}

template <class Model>
void WholeBodyRobotController<Model>::MeasureForStand() {
  // Every tick, from the terms the controller's model update just computed
  // (UpdateModel: A, h_G = A v, the CoM, the sole poses): the same
  // quantities as MeasureAtStart without computing them a second time.
  const auto& terms = wbc_->terms();
  behaviour::StandMeasurement& m = stand_measured_;
  m.p_WCom = terms.p_WCom;
  m.v_WCom = terms.momentum.template head<3>() / Model::kTotalMass;
  m.k_WCom = terms.momentum.template tail<3>();
  const int soles[2] = {left_sole_, right_sole_};
  for (int s = 0; s < 2; ++s) {
    for (int k = 0; k < terms.num_frames; ++k) {
      const auto& f = terms.frames[static_cast<std::size_t>(k)];
      if (f.frame != soles[s]) continue;
      m.sole[static_cast<std::size_t>(s)].p_W = f.p_WF;
      m.sole[static_cast<std::size_t>(s)].q_W = Eigen::Quaterniond(f.R_WF);
      sole_w_W_[static_cast<std::size_t>(s)] = f.velocity.template tail<3>();
      break;
    }
    // The controller's own last normal force on a supporting foot; a lifted
    // foot (released contact) is landed by its sole sensor.
    const bool released = contact_[s] >= 0 && !wbc_->outputs().active[static_cast<std::size_t>(contact_[s])];
    m.sole_force_z_N[static_cast<std::size_t>(s)] = released ? sole_force_sensor_N_[static_cast<std::size_t>(s)]
                                                              : wbc_->outputs().wrench_W[static_cast<std::size_t>(s)](2);
  }
  // Feng V-A.3's integrator reads the CoP the soles measure; a sole under
  // kCopMinForce_N (lifted, touching down) has no CoP worth weighting.
  if (setup_.stand.com_offset_integrator) m.p_WCop = behaviour::NetMeasuredCop_W(m.sole, sole_wrench_, kCopMinForce_N);
}

template <class Model>
void WholeBodyRobotController<Model>::StartReferences() {
  model::ForwardKinematics(*data_, q_);
  Eigen::Matrix3d R_l, R_r;
  Eigen::Vector3d p_l, p_r;
  model::FramePose(*data_, left_sole_, R_l, p_l);
  model::FramePose(*data_, right_sole_, R_r, p_r);
  const Eigen::Vector3d com = model::CenterOfMass(*data_);
  p_W_left_sole_ = p_l;
  p_W_right_sole_ = p_r;
  com_height_ = com.z();
  if (task_torso_ >= 0) {
    const int frame = wbc_->config().tasks[static_cast<std::size_t>(task_torso_)].frame;
    Eigen::Matrix3d R_WT;
    Eigen::Vector3d p_WT;
    model::FramePose(*data_, frame, R_WT, p_WT);
    R_torso_ = YawOnly(R_WT);
  }
  if (dcm_balance_) {
    MeasureAtStart();
    behaviour::StandConfig config = setup_.stand;
    config.mass_kg = Model::kTotalMass;
    config.com_height_m = com.z() - 0.5 * (p_l.z() + p_r.z());
    stand_com_height_m_ = config.com_height_m;
    if (!stand_.Start(stand_measured_, config, 0)) dcm_balance_ = false;
  }
}

template <class Model>
void WholeBodyRobotController<Model>::SetReferences() {
  // The balance point lies between the soles where the weight split puts it:
  // a CoM over the point that divides the feet in the ratio of the split is
  // what lets the feet carry that split with their CoPs inside the soles.
  const double f = setup_.support_fraction_left;
  const Eigen::Vector3d between = f * p_W_left_sole_ + (1.0 - f) * p_W_right_sole_;
  const Eigen::Vector3d com_d(between.x() + com_offset_.x(), between.y() + com_offset_.y(),
                              com_height_ + com_height_offset_);
  wbc_->SetComReference(task_com_, com_d);
  // The weight split the split task asks for: the keyframes' (with the CoM
  // offset), or with the DCM law the one its CMP gives (below).
  double share_left = behaviour::SupportShareLeft(f, p_W_left_sole_, p_W_right_sole_, com_offset_);
  if (dcm_balance_) {
    MeasureForStand();
    // The weight split (and a scenario's offset) moves the balance point off
    // the middle of the feet. The DCM law is invariant to a horizontal
    // translation, so the behaviour is shown the CoM shifted by the opposite
    // amount instead of being given a second reference.
    const Eigen::Vector3d shift(com_d.x() - 0.5 * (p_W_left_sole_.x() + p_W_right_sole_.x()),
                                com_d.y() - 0.5 * (p_W_left_sole_.y() + p_W_right_sole_.y()), 0.0);
    stand_measured_.p_WCom -= shift;
    stand_measured_.p_WCop -= shift;  // the integrator compares the two in the same shifted frame
    // A lowered CoM (a squat, teleoperation's waist height) is the pendulum
    // the DCM law must use, and the height its vertical reference holds.
    stand_.SetComHeight(stand_com_height_m_ + com_height_offset_);
    if (stand_.Tick(stand_measured_, setup_.controller.dt, stand_refs_) && stand_refs_.valid) {
      // Hopkins (19): the DCM tracker's linear momentum rate.
      wbc_->SetMomentumReference(task_linear_momentum_, Model::kTotalMass * stand_measured_.v_WCom,
                                 stand_refs_.momentum.l_dot_W);
      if (task_angular_momentum_ >= 0) {
        wbc_->SetMomentumReference(task_angular_momentum_, Eigen::Vector3d::Zero(), stand_refs_.momentum.k_dot_W);
      }
      ApplyStandSupport();
      // The split that puts the net CoP at the law's CMP with each sole's
      // CoP at its origin. Standing still the CMP is under the balance point
      // and this is the keyframes' split; while the CoM moves it leads. A
      // split held at the keyframe's while the CoM was still over the other
      // foot sent both CoPs to the edges on that side, and the soles rolled
      // (weight_shift, session 13: CoP tracking 31 mm).
      share_left = behaviour::LeftShareAt((stand_refs_.momentum.p_WCmp + shift).template head<2>(),
                                          p_W_left_sole_.template head<2>(), p_W_right_sole_.template head<2>());
    }
  }
  if (task_torso_ >= 0) {
    wbc_->SetFrameReference(task_torso_, R_torso_, Eigen::Vector3d::Zero());
  }
  if (task_posture_ >= 0) {
    JointVector q_d;
    for (int k = 0; k < kNj; ++k) q_d(k) = setup_.posture_rad[static_cast<std::size_t>(k)];
    wbc_->SetPostureReference(task_posture_, q_d);
  }
  if (task_split_ >= 0) wbc_->SetWeightDistribution(task_split_, share_left);
}

template <class Model>
bool WholeBodyRobotController<Model>::RequestSupport(behaviour::Support support) {
  if (mode_ != BehaviourMode::kStand || !dcm_balance_ || !started_) return false;
  return stand_.RequestSupport(support);
}

template <class Model>
void WholeBodyRobotController<Model>::ApplyStandSupport() {
  // Single support (StandBehaviour): the free foot's contact is released
  // while it unloads (the WBC ramps it down) and created again when it has
  // landed; its sole follows the lift/lower trajectory through its swing task.
  const behaviour::StandState state = stand_.State();
  const bool steady_double = state == behaviour::StandState::kSteady && stand_.CurrentSupport() == behaviour::Support::kDouble;
  for (int s = 0; s < 2; ++s) {
    const behaviour::FootContact& c = stand_refs_.contacts[static_cast<std::size_t>(s)];
    const bool free = behaviour::Index(stand_refs_.free_foot) == s && !steady_double;
    const bool swinging = c.mode == behaviour::ContactMode::kSwing;
    const bool unloading = free && state == behaviour::StandState::kUnloading;
    if (contact_[s] >= 0) wbc_->SetContactActive(contact_[s], !swinging && !unloading);
    foot_in_contact_[static_cast<std::size_t>(s)] = !swinging;
    if (task_swing_[s] < 0) continue;
    const bool track = free && stand_refs_.free_foot_active;
    wbc_->SetTaskEnabled(task_swing_[s], track);
    if (track) {
      const behaviour::SwingState& f = stand_refs_.free_foot_ref;
      typename Wbc::Vector6 v = Wbc::Vector6::Zero(), a = Wbc::Vector6::Zero();
      v << f.v_W, f.w_W;
      a << f.a_W, f.w_dot_W;
      wbc_->SetFrameReference(task_swing_[s], f.R_W, f.p_W, v, a);
    }
  }
  // The weight split would pull weight back onto the free foot.
  if (task_split_ >= 0) wbc_->SetTaskEnabled(task_split_, steady_double);
}

template <class Model>
void WholeBodyRobotController<Model>::Emit(std::vector<hal::JointCommand>& commands, bool safe) {
  if (safe) {
    output_->SafeCommands(model_commands_);
    tau_lead_.Reset();  // the next torques start from themselves, without a step's lead
  } else {
    const auto& out = wbc_->outputs();
    const JointVector qdd = out.qdd.template tail<kNj>();
    JointVector q_d;
    JointVector tau = out.tau;
    for (int k = 0; k < kNj; ++k) {
      q_d(k) = setup_.posture_rad[static_cast<std::size_t>(k)];
      tau(k) += setup_.tau_per_qdd[static_cast<std::size_t>(k)] * qdd(k);  // rotor inertia (setup)
    }
    // The force loops' lag (setup). Not the QP's safe output: led, its
    // decay (0.9 per tick, faster than any lag) would turn into a reversal
    // of every torque for ~10 ms, and the recovery's step would be amplified.
    if (out.safe_output) {
      tau_lead_.Reset();
    } else {
      tau_lead_.Apply(tau);
    }
    output_->Update(q_d, qdd, tau, qd_j_, model_commands_);
  }
  for (int k = 0; k < kNj; ++k) {
    const std::size_t ku = static_cast<std::size_t>(k);
    const int c = can_index_[ku];
    if (c < 0) continue;
    hal::JointCommand cmd = model_commands_[ku];
    if (faulted_[ku]) {
      cmd = hal::JointCommand{};
      cmd.mode = hal::JointMode::kDamping;
      cmd.position_rad = static_cast<float>(q_j_(k));
      cmd.damping_Nms_per_rad = static_cast<float>(setup_.joint_output[ku].safe_damping_Nms_per_rad);
      ++stats_.faulted_joint_ticks;
    }
    commands[static_cast<std::size_t>(c)] = cmd;
  }
}

template <class Model>
void WholeBodyRobotController<Model>::Compute(const RobotInput& input, std::vector<hal::JointCommand>& commands) {
  ++stats_.ticks;
  const bool joints_heard = ReadJoints(input);
  if (config_error_ != nullptr || !joints_heard || !UpdateBase(input)) {
    ++stats_.waiting_ticks;
    Emit(commands, /*safe=*/true);
    return;
  }
  if (!started_) {
    StartReferences();
    output_->Reset(q_j_, qd_j_);
    started_ = true;
  }
  for (int s = 0; s < 2; ++s) {
    const hal::WrenchSample& w = input.sole_wrench[static_cast<std::size_t>(s)];
    sole_force_sensor_N_[static_cast<std::size_t>(s)] =
        w.valid ? static_cast<double>(w.force_S_N[2]) : std::numeric_limits<double>::quiet_NaN();
    behaviour::SoleWrenchSample& sample = sole_wrench_[static_cast<std::size_t>(s)];
    sample.valid = w.valid;
    for (int a = 0; a < 3; ++a) {
      sample.f_S_N(a) = static_cast<double>(w.force_S_N[static_cast<std::size_t>(a)]);
      sample.tau_S_Nm(a) = static_cast<double>(w.torque_S_Nm[static_cast<std::size_t>(a)]);
    }
  }
  wbc_->SetState(q_, v_);
  // The controller's stages one by one: the references are set between the
  // model update and the QP, from the model terms the update computed (CoM,
  // centroidal momentum, sole poses), so A and the kinematics are computed
  // once per tick.
  if (wbc_->PrepareTick()) {
    wbc_->UpdateModel();
    if (mode_ == BehaviourMode::kStand && walk_requested_ && ticks_started_ >= walk_start_tick_) StartWalk(input);
    if (mode_ == BehaviourMode::kWalk) {
      SetWalkReferences(input);
    } else {
      SetReferences();
    }
    wbc_->FinishTick(wbc_->SolveProblem());
  }
  ++ticks_started_;
  const auto& out = wbc_->outputs();
  stats_.total_iterations += static_cast<uint64_t>(out.iterations);
  stats_.max_iterations = std::max(stats_.max_iterations, out.iterations);
  if (out.safe_output) ++stats_.qp_failures;
  // The controller's safe output (decayed torques, q̈ = 0) is a defined command too.
  Emit(commands, /*safe=*/false);
}

template class WholeBodyRobotController<robots::default_robot::Model>;

}  // namespace wbc::central
