#include "host_sim/simulation.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "codegen/model/robot_config.hpp"
#include "codegen/model/urdf.hpp"

namespace wbc::sim {

class Simulation::Clock final : public hal::MonotonicClock {
 public:
  explicit Clock(const Simulation& sim) : sim_(sim) {}
  uint64_t NowNs() const override { return static_cast<uint64_t>(std::llround(sim_.TimeS() * 1e9)); }

 private:
  const Simulation& sim_;
};

/// Cheater mode: the ODE base state handed to the controller as if estimated.
class Simulation::GroundTruth final : public central::BaseStateSource {
 public:
  explicit GroundTruth(const OdeWorld& world) : world_(world) {}
  bool Update(const central::RobotInput&, central::BaseState& base) override {
    world_.GetState(q_, v_);
    for (int k = 0; k < 3; ++k) {
      base.p_WB[k] = q_[k];
      base.v_B[k] = v_[k];
      base.w_B[k] = v_[3 + k];
    }
    for (int k = 0; k < 4; ++k) base.quaternion_WB_xyzw[k] = q_[3 + k];
    base.valid = true;
    return true;
  }

 private:
  const OdeWorld& world_;
  Eigen::VectorXd q_, v_;
};

/// The central's port on one bus: forwards to the bus node and counts the
/// frames queued, so the simulator can tell when a period's commands are
/// still waiting for the bus at the next period (a command deadline miss).
class Simulation::CountingBus final : public hal::CanBus {
 public:
  explicit CountingBus(hal::VirtualCanBus::Node& node) : node_(node) {}
  hal::CanSendResult Send(const hal::CanFrame& frame) override {
    const hal::CanSendResult r = node_.Send(frame);
    if (r == hal::CanSendResult::kQueued) ++queued_;
    return r;
  }
  bool Receive(hal::CanFrame& frame) override { return node_.Receive(frame); }
  hal::CanErrorState ErrorState() const override { return node_.ErrorState(); }
  hal::CanBusStatistics Statistics() const override { return node_.Statistics(); }
  /// Frames queued but not yet on the wire. Bus-off flushes the queue: what
  /// was queued before it is gone, not pending.
  uint64_t Pending() {
    const hal::CanBusStatistics s = node_.Statistics();
    if (s.bus_off_events != bus_off_events_ || node_.ErrorState() == hal::CanErrorState::kBusOff) {
      bus_off_events_ = s.bus_off_events;
      queued_ = s.frames_sent;
    }
    return queued_ - s.frames_sent;
  }

 private:
  hal::VirtualCanBus::Node& node_;
  uint64_t queued_ = 0;
  uint64_t bus_off_events_ = 0;
};

codegen::RobotModel LoadRobotModel(const std::string& urdf_path, const std::string& config_path) {
  const codegen::UrdfRobot urdf = codegen::ParseUrdfFile(urdf_path);
  const codegen::RobotConfig config = codegen::ParseRobotConfigFile(config_path);
  return codegen::BuildRobotModel(urdf, &config);
}

ActuatorParameters ActuatorParametersOf(const codegen::Actuator& a, const SimSettings& settings) {
  ActuatorParameters p;
  p.series_elastic = a.spring_stiffness > 0.0;
  p.gear_ratio = a.gear_ratio;
  p.rotor_inertia_kgm2 = a.rotor_inertia;
  p.spring_stiffness_Nm_per_rad = a.spring_stiffness;
  p.spring_damping_Nms_per_rad = p.series_elastic ? settings.spring_damping_Nms_per_rad : 0.0;
  p.motor_friction_Nms = settings.motor_friction_Nms;
  p.joint_moves_on = settings.joints_move_on;
  p.torque_limit_Nm = a.torque_limit;
  p.joint_encoder_bits = settings.joint_encoder_bits;
  p.position_noise_rad = settings.position_noise_rad;
  p.velocity_noise_rad_per_s = settings.velocity_noise_rad_per_s;
  return p;
}

namespace {

uint32_t Divider(double fast_hz, double slow_hz, const char* what) {
  const double ratio = fast_hz / slow_hz;
  const auto n = static_cast<uint32_t>(std::llround(ratio));
  if (n < 1 || std::fabs(ratio - n) > 1e-9 * ratio) {
    throw std::runtime_error(std::string(what) + " must divide the board rate (" + std::to_string(fast_hz) + " Hz)");
  }
  return n;
}

}  // namespace

Simulation::Simulation(const codegen::RobotModel& model, const protocol::CanConfig& can, const SimSettings& settings,
                       const Scenario& scenario, const SimulationOptions& options)
    : model_(model), can_(can), settings_(settings), scenario_(scenario), options_(options), noise_(scenario.seed) {
  if (model.num_joints() != DefaultModel::kNumJoints) {
    throw std::runtime_error("the simulator's controller is built for the default robot (" +
                             std::to_string(DefaultModel::kNumJoints) + " joints); this model has " +
                             std::to_string(model.num_joints()));
  }
  board_period_s_ = 1.0 / settings.board_rate_hz;
  central_divider_ = Divider(settings.board_rate_hz, settings.central_rate_hz, "rates.central_hz");
  physics_divider_ = Divider(settings.board_rate_hz, settings.physics_rate_hz, "rates.physics_hz");
  log_divider_ = Divider(settings.board_rate_hz, options.log_rate_hz, "the log rate");
  end_tick_ = static_cast<uint64_t>(std::llround(scenario.duration_s * settings.board_rate_hz));

  // Standing posture, model order.
  const int nj = model.num_joints();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(nj);
  for (int k = 0; k < nj; ++k) {
    const std::string& name = model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(k)])].joint_name;
    const auto it = settings.standing_posture.find(name);
    if (it != settings.standing_posture.end()) q0[k] = it->second;
    standing_posture_[static_cast<size_t>(k)] = q0[k];
    posture_now_[static_cast<size_t>(k)] = q0[k];
  }
  for (size_t f = 0; f < model.frames.size(); ++f) {
    if (model.frames[f].name == "l_sole") sole_frames_[0] = static_cast<int>(f);
    if (model.frames[f].name == "r_sole") sole_frames_[1] = static_cast<int>(f);
    if (model.frames[f].role == "imu") imu_frame_ = static_cast<int>(f);
  }
  if (sole_frames_[0] < 0 || sole_frames_[1] < 0 || imu_frame_ < 0) {
    throw std::runtime_error("the robot configuration needs frames l_sole, r_sole and one of role imu");
  }

  // The world, the robot standing on the terrain.
  WorldOptions wo;
  wo.time_step_s = 1.0 / settings.physics_rate_hz;
  wo.contact = settings.contact;
  wo.terrain = scenario.terrain;
  wo.exact_solver = scenario.solver.empty() ? settings.exact_solver : scenario.solver == "exact";
  wo.quickstep_iterations = settings.quickstep_iterations;
  wo.seed = static_cast<uint32_t>(scenario.seed);
  const double ground_z = StartGroundHeight(scenario.terrain);
  const double base_z = BaseHeightForSoles(model, q0, ground_z);
  world_ = std::make_unique<OdeWorld>(model, wo, q0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, base_z));
  initial_base_z_ = base_z;
  q_.assign(static_cast<size_t>(nj), 0.0);
  qd_.assign(static_cast<size_t>(nj), 0.0);
  torque_sum_.assign(static_cast<size_t>(nj), 0.0);
  for (int k = 0; k < nj; ++k) q_[static_cast<size_t>(k)] = world_->JointPosition(k);

  // Actuators.
  for (int k = 0; k < nj; ++k) {
    ActuatorParameters p = ActuatorParametersOf(model.actuators[static_cast<size_t>(k)], settings);
    p.joint_moves_on = scenario.joints_move_on.value_or(settings.joints_move_on);
    actuators_.emplace_back(p, q0[k]);
    actuators_.back().SetJointState(q_[static_cast<size_t>(k)], 0.0);  // where ODE put the joint
  }

  // Buses, boards (the real joint firmware), captures.
  if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir + "/can");
  for (size_t b = 0; b < can.buses.size(); ++b) {
    buses_.push_back(std::make_unique<hal::VirtualCanBus>(can.buses[b].timing, scenario.seed * 1000u + b));
    central_nodes_.push_back(&buses_.back()->AddNode("central"));
    if (!options.out_dir.empty() && options.capture) {
      const std::string base = options.out_dir + "/can/" + can.buses[b].name;
      captures_.push_back(std::make_unique<hal::PcapWriter>(base + ".pcap"));
      buses_.back()->AddCaptureSink(captures_.back().get());
      captures_.push_back(std::make_unique<hal::CandumpLogWriter>(base + ".log", can.buses[b].name));
      buses_.back()->AddCaptureSink(captures_.back().get());
    }
    for (const protocol::JointCanEntry& joint : can.buses[b].joints) {
      int mj = -1;
      for (int k = 0; k < nj; ++k) {
        if (model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(k)])].joint_name == joint.name) mj = k;
      }
      if (mj < 0) throw std::runtime_error("CAN joint '" + joint.name + "' is not a joint of the robot model");
      VirtualBoard board{b, mj, &buses_.back()->AddNode(joint.name), {}, false};
      const codegen::Body& body = model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(mj)])];
      const ActuatorParameters& ap = actuators_[static_cast<size_t>(mj)].Parameters();
      firmware::JointBoardConfig c;
      c.command_id = joint.command_id;
      c.state_id = joint.state_id;
      c.loop_rate_hz = static_cast<float>(settings.board_rate_hz);
      // Limits a little beyond the URDF's (ODE's stops hold the joint there):
      // the supervisor catches what the stops cannot, a runaway.
      c.position_min_rad = static_cast<float>(std::max(body.lower - 0.15, -3.19));
      c.position_max_rad = static_cast<float>(std::min(body.upper + 0.15, 3.19));
      c.velocity_limit_rad_per_s = static_cast<float>(std::min(2.0 * body.velocity_limit, 29.0));
      c.torque_limit_Nm = static_cast<float>(ap.torque_limit_Nm);
      if (ap.series_elastic) {
        c.nominal = {static_cast<float>(ap.ReflectedInertia()), static_cast<float>(ap.motor_friction_Nms),
                     static_cast<float>(ap.spring_stiffness_Nm_per_rad)};
        c.sea_gains.output_limit = static_cast<float>(ap.torque_limit_Nm);
        // The board's default force-loop gains suit a 0.3 kg m^2 test actuator;
        // this one's reflected inertia is up to 17x that: keep kp and place
        // the loop's damping ratio (SeaForceLoopKd).
        c.sea_gains.kp = static_cast<float>(settings.sea_force_kp);
        c.sea_gains.ki = static_cast<float>(settings.sea_force_ki);
        c.sea_gains.dob_bandwidth_rad_per_s = static_cast<float>(settings.sea_dob_bandwidth_rad_per_s);
        c.sea_gains.kd = static_cast<float>(SeaForceLoopKd(ap, settings.sea_force_kp, settings.sea_force_damping_ratio));
      } else {
        // Rigid joint: the force loop passes the desired torque through
        // (no feedback, no observer); the "spring" is the torque sensor.
        c.nominal = {1.0f, 0.0f, static_cast<float>(kRigidSensorStiffness)};
        c.sea_gains = {0.0f, 0.0f, 0.0f, 3000.0f, 0.0f, static_cast<float>(ap.torque_limit_Nm), 0.0f, 0.8f};
      }
      const firmware::ConfigError error = board.board.Configure(c);
      if (error != firmware::ConfigError::kNone) {
        throw std::runtime_error("joint board " + joint.name + ": " + firmware::ConfigErrorText(error));
      }
      (void)board.node->AddReceiveFilter(joint.command_id, hal::kCanStandardIdMask);
      boards_.push_back(std::move(board));
    }
    for (const protocol::SensorCanEntry& sensor : can.buses[b].sensors) {
      const std::string what = "sensor " + sensor.name + " rate_hz (of rates.central_hz)";
      const uint32_t divider = Divider(settings.central_rate_hz, sensor.rate_hz, what.c_str());
      sensor_boards_.emplace_back(sensor, b, buses_.back()->AddNode(sensor.name), divider);
    }
  }

  // The central: the real cycle, the interim controller.
  clock_ = std::make_unique<Clock>(*this);
  // A sensor with a board on the bus reaches the central through its frames
  // (the cycle reads the bus); the others directly (SimImu, SimForceTorque).
  central::CentralSensors sensors;
  sensors.imu = &imu_;
  sensors.sole_ft[0] = &sole_ft_[0];
  sensors.sole_ft[1] = &sole_ft_[1];
  for (const VirtualSensorBoard& board : sensor_boards_) {
    if (board.Entry().kind == protocol::SensorKind::kImu) sensors.imu = nullptr;
    if (board.Entry().kind == protocol::SensorKind::kForceTorque) sensors.sole_ft[board.Entry().sole] = nullptr;
  }
  if (scenario.cheater) {
    ground_truth_ = std::make_unique<GroundTruth>(*world_);
    sensors.base_source = ground_truth_.get();
  }
  std::array<int, DefaultModel::kNumJoints> can_index{};
  can_index.fill(-1);
  central::PostureHoldConfig<DefaultModel> pc;
  pc.posture_rad = standing_posture_;
  for (int k = 0; k < nj; ++k) {
    const std::string& name = model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(k)])].joint_name;
    GainPair g{50.0, 2.0};
    for (const codegen::JointGroup& group : model.joint_groups) {
      for (const std::string& j : group.joints) {
        const auto it = settings.group_gains.find(group.name);
        if (j == name && it != settings.group_gains.end()) g = it->second;
      }
    }
    const auto jt = settings.joint_gains.find(name);
    if (jt != settings.joint_gains.end()) g = jt->second;
    pc.stiffness_Nm_per_rad[static_cast<size_t>(k)] = static_cast<float>(g.stiffness);
    pc.damping_Nms_per_rad[static_cast<size_t>(k)] = static_cast<float>(g.damping);
  }
  // Flat CAN order (CentralCycle::JointIndex): bus order, then position on the bus.
  {
    int flat = 0;
    for (const protocol::CanBusConfig& bus : can.buses) {
      for (const protocol::JointCanEntry& joint : bus.joints) {
        for (int k = 0; k < nj; ++k) {
          if (model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(k)])].joint_name == joint.name) {
            can_index[static_cast<size_t>(k)] = flat;
          }
        }
        ++flat;
      }
    }
  }
  std::vector<hal::CanBus*> central_buses;
  for (hal::VirtualCanBus::Node* node : central_nodes_) {
    central_ports_.push_back(std::make_unique<CountingBus>(*node));
    central_buses.push_back(central_ports_.back().get());
  }
  central::RobotController* active = nullptr;
  if (options.controller_factory) {
    // Another controller in the seam (the whole-body controller): scenario
    // keyframes do not reach it; the interim controller is not built.
    custom_controller_ = options.controller_factory(ControllerContext{can_index, standing_posture_, scenario.cheater, &scenario_});
    if (!custom_controller_) throw std::runtime_error("the controller factory returned no controller");
    active = custom_controller_.get();
    summary_.controller = options.controller_name.empty() ? "custom" : options.controller_name;
  } else {
    controller_ = std::make_unique<central::PostureHoldController<DefaultModel>>(pc, can_index);
    active = controller_.get();
    summary_.controller = "PostureHoldController (interim; no QP)";
  }
  cycle_ = std::make_unique<central::CentralCycle>(can_, central_buses, *active, sensors, clock_.get(),
                                                   settings.central_rate_hz, settings.stale_periods);
  for (int k = 0; k < nj; ++k) {
    const std::string& name = model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(k)])].joint_name;
    if (can_index[static_cast<size_t>(k)] != cycle_->JointIndex(name)) {
      throw std::runtime_error("joint order of the CAN configuration and the central cycle disagree at " + name);
    }
  }

  for (const FaultSpec& f : scenario.faults) faults_.push_back({f, false, false});

  if (!options.out_dir.empty()) {
    csv_ = std::fopen((options.out_dir + "/log.csv").c_str(), "w");
    if (csv_ == nullptr) throw std::runtime_error("cannot write " + options.out_dir + "/log.csv");
    std::fprintf(csv_,
                 "t_s,com_x,com_y,com_z,cop_x,cop_y,dcm_x,dcm_y,base_z,base_roll,base_pitch,l_fz,r_fz,l_foot_x,l_foot_y,"
                 "r_foot_x,r_foot_y,l_knee_q,l_knee_tau,r_knee_q,r_knee_tau,l_ankle_pitch_tau,states_rejected,"
                 "l_cop_x,l_cop_y,r_cop_x,r_cop_y,l_contacts,r_contacts,l_sole_roll,r_sole_roll,l_ankle_roll_q,l_ankle_roll_tau,"
                 "r_ankle_roll_q,r_ankle_roll_tau,board_angle,board_rate,board_roll,board_pitch,board_wx,l_sole_pitch,r_sole_pitch,l_hip_pitch_tau,l_hip_pitch_tau_des,l_knee_tau_des,l_ankle_pitch_tau_des,l_ankle_pitch_q,l_foot_yaw,r_foot_yaw\n");
  }
  summary_.scenario = scenario.name;
  summary_.placeholder = scenario.placeholder;
  summary_.placeholder_reason = scenario.placeholder_reason;
  summary_.duration_s = scenario.duration_s;
  summary_.base_height_min_m = base_z;
  for (const auto& bus : can.buses) summary_.bus_names.push_back(bus.name);
  const Eigen::Vector3d v_imu = world_->PointVelocity(0, Eigen::Vector3d::Zero());
  last_imu_velocity_W_ = v_imu;
  PublishSensors();
}

Simulation::~Simulation() {
  if (csv_ != nullptr) std::fclose(csv_);
  if (controller_csv_ != nullptr) std::fclose(controller_csv_);
}

size_t Simulation::FlatIndex(const std::string& joint) const {
  const int i = cycle_->JointIndex(joint);
  if (i < 0) throw std::runtime_error("no joint '" + joint + "' on the CAN buses");
  return static_cast<size_t>(i);
}

void Simulation::PublishSensors() {
  const uint64_t now_ns = clock_->NowNs();
  // IMU: orientation of its frame, angular velocity and specific force in it.
  const codegen::Frame& fi = model_.frames[static_cast<size_t>(imu_frame_)];
  Eigen::Matrix3d R_WB;
  Eigen::Vector3d p_WB;
  world_->BodyPose(fi.body, R_WB, p_WB);
  const Eigen::Matrix3d R_WI = R_WB * fi.X_BF.R;
  const Eigen::Vector3d w_I = R_WI.transpose() * world_->AngularVelocity(fi.body);
  const Eigen::Vector3d f_I = R_WI.transpose() * (imu_acceleration_W_ + Eigen::Vector3d(0, 0, 9.81));
  const Eigen::Quaterniond quat(R_WI);
  hal::ImuSample imu;
  for (int k = 0; k < 3; ++k) {
    imu.angular_velocity_I_rad_per_s[k] = static_cast<float>(w_I[k] + noise_.Normal(settings_.gyro_noise_rad_per_s));
    imu.specific_force_I_m_per_s2[k] = static_cast<float>(f_I[k] + noise_.Normal(settings_.accel_noise_m_per_s2));
  }
  imu.orientation_WI_xyzw[0] = static_cast<float>(quat.x());
  imu.orientation_WI_xyzw[1] = static_cast<float>(quat.y());
  imu.orientation_WI_xyzw[2] = static_cast<float>(quat.z());
  imu.orientation_WI_xyzw[3] = static_cast<float>(quat.w());
  imu.timestamp_ns = now_ns;
  imu.valid = true;
  // Sole F/T: the contact wrench on each foot, in the sole frame.
  hal::WrenchSample ft[2];
  for (int s = 0; s < 2; ++s) {
    const FootContact c = world_->FootWrench(sole_frames_[s]);
    const codegen::Frame& f = model_.frames[static_cast<size_t>(sole_frames_[s])];
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    world_->BodyPose(f.body, R, p);
    const Eigen::Matrix3d R_WS = R * f.X_BF.R;
    const Eigen::Vector3d force_S = R_WS.transpose() * c.force_W, torque_S = R_WS.transpose() * c.torque_W;
    for (int k = 0; k < 3; ++k) {
      ft[s].force_S_N[k] = static_cast<float>(force_S[k] + noise_.Normal(settings_.force_noise_N));
      ft[s].torque_S_Nm[k] = static_cast<float>(torque_S[k] + noise_.Normal(settings_.torque_noise_Nm));
    }
    ft[s].timestamp_ns = now_ns;
    ft[s].valid = true;
  }
  // Sensor faults of the scenario.
  const double t = TimeS();
  for (const ActiveFault& af : faults_) {
    if (af.spec.type != FaultType::kSensorNaN || !af.started || af.ended) continue;
    (void)t;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (af.spec.sensor == "imu") imu.angular_velocity_I_rad_per_s[0] = nan;
    if (af.spec.sensor == "left_ft") ft[0].force_S_N[2] = nan;
    if (af.spec.sensor == "right_ft") ft[1].force_S_N[2] = nan;
  }
  imu_.Publish(imu);
  sole_ft_[0].Publish(ft[0]);
  sole_ft_[1].Publish(ft[1]);
  PublishOnSensorBus(imu, ft);
}

void Simulation::ApplyKeyframes(double t) {
  while (next_stance_ < scenario_.stance.size() && t >= scenario_.stance[next_stance_].time_s) {
    if (options_.controller_support && custom_controller_) {
      options_.controller_support(*custom_controller_, scenario_.stance[next_stance_].support);
    }
    ++next_stance_;
  }
  if (!controller_ && !options_.controller_keyframe) return;  // keyframes cannot reach this controller
  while (next_keyframe_ < scenario_.keyframes.size() && t >= scenario_.keyframes[next_keyframe_].time_s) {
    const PostureKeyframe& key = scenario_.keyframes[next_keyframe_];
    std::array<double, DefaultModel::kNumJoints> posture = standing_posture_;
    for (const auto& [name, value] : key.joints) {
      bool found = false;
      for (int k = 0; k < model_.num_joints(); ++k) {
        if (model_.bodies[static_cast<size_t>(model_.joint_bodies[static_cast<size_t>(k)])].joint_name == name) {
          posture[static_cast<size_t>(k)] = value;
          found = true;
        }
      }
      if (!found) throw std::runtime_error("keyframe: no joint '" + name + "'");
    }
    // Keyframes are reached by interpolation: a ramp over the gap to the next one.
    ramp_from_ = posture_now_;
    ramp_to_ = posture;
    ramp_start_s_ = key.time_s;
    ramp_end_s_ = next_keyframe_ + 1 < scenario_.keyframes.size() ? scenario_.keyframes[next_keyframe_ + 1].time_s
                                                                   : key.time_s + 1.0;
    ramp_end_s_ = std::min(ramp_end_s_, key.time_s + 2.0);
    support_from_ = support_left_;
    support_to_ = key.support_fraction_left;
    com_height_from_ = com_height_now_;
    com_height_to_ = key.com_height_offset_m;
    ramping_ = true;
    ++next_keyframe_;
  }
  if (ramping_) {
    const double s = std::clamp((t - ramp_start_s_) / std::max(ramp_end_s_ - ramp_start_s_, 1e-6), 0.0, 1.0);
    // Smooth (C1) blend so the PD targets do not jump.
    const double blend = s * s * (3.0 - 2.0 * s);
    std::array<double, DefaultModel::kNumJoints> posture{};
    for (size_t k = 0; k < posture.size(); ++k) posture[k] = ramp_from_[k] + blend * (ramp_to_[k] - ramp_from_[k]);
    posture_now_ = posture;
    support_left_ = support_from_ + blend * (support_to_ - support_from_);
    com_height_now_ = com_height_from_ + blend * (com_height_to_ - com_height_from_);
    if (options_.controller_com_height && custom_controller_) {
      options_.controller_com_height(*custom_controller_, com_height_now_);
    }
    if (controller_) {
      controller_->SetPosture(posture);
      controller_->SetSupportFractionLeft(support_left_);
    } else {
      options_.controller_keyframe(*custom_controller_, posture, support_left_);
    }
    if (s >= 1.0) ramping_ = false;
  }
}

void Simulation::CentralCycleDue() {
  const uint64_t now_ns = clock_->NowNs();
  for (auto& bus : buses_) bus->AdvanceTo(now_ns);
  PublishSensors();
  ApplyKeyframes(TimeS());
  // A bus whose command period starts now must have put the last period's
  // commands on the wire (a bus-off node's flushed queue counts as sent).
  const uint64_t cycle = cycle_->Statistics().cycles;
  for (size_t b = 0; b < central_ports_.size(); ++b) {
    const uint32_t divider = cycle_->BusDividers()[b];
    if (cycle > 0 && cycle % divider == 0 && central_ports_[b]->Pending() > 0) {
      ++summary_.command_deadline_misses;
    }
  }
  cycle_->RunCycle();
  WriteDueQpReports();
  if (settings_.central_compute_s > 1.0 / settings_.central_rate_hz) ++summary_.central_deadline_misses;
  // New detections of the central's fault monitor, stamped with this time.
  const auto& events = cycle_->Monitor().Events();
  for (; monitor_events_seen_ < events.size(); ++monitor_events_seen_) {
    const central::FaultEvent& e = events[monitor_events_seen_];
    summary_.detected.push_back({central::FaultKindName(e.kind), SubjectOf(e), TimeS()});
  }
}

void Simulation::WriteDueQpReports() {
  const std::vector<double>& times = options_.qp_report_times_s;
  for (; qp_reports_written_ < times.size() && times[qp_reports_written_] <= TimeS(); ++qp_reports_written_) {
    if (!options_.controller_qp_report || !custom_controller_) {
      throw std::runtime_error("--qp-report: this run's controller has no QP to report");
    }
    char name[64];
    std::snprintf(name, sizeof name, "/qp_report_%.3f.txt", times[qp_reports_written_]);
    const std::string path = options_.out_dir + name;
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) throw std::runtime_error("cannot write " + path);
    options_.controller_qp_report(*custom_controller_, TimeS(), f);
    std::fclose(f);
  }
}

void Simulation::BoardsTick() {
  const uint64_t now_ns = clock_->NowNs();
  for (auto& bus : buses_) bus->AdvanceTo(now_ns);
  for (VirtualBoard& b : boards_) {
    const size_t k = static_cast<size_t>(b.model_joint);
    JointActuator& act = actuators_[k];
    if (b.silent) {
      // A board that stops answering: its processor is gone, the bridge is off.
      hal::CanFrame drop;
      while (b.node->Receive(drop)) {
      }
      act.Step(board_period_s_, 0.0, false);
    } else {
      hal::CanFrame frame;
      while (b.node->Receive(frame)) b.board.OnCommandFrame(frame);
      const hal::JointSensorSample sample = act.Sample(noise_);
      hal::CanFrame state;
      bool due = false;
      const hal::ActuatorCommand out = b.board.Tick(sample, state, due);
      if (due) (void)b.node->Send(state);
      act.Step(board_period_s_, out.motor_torque_Nm, out.enabled);
    }
    torque_sum_[k] += act.JointTorqueNm();
  }
}

void Simulation::PhysicsStep() {
  const double t = TimeS();
  for (size_t k = 0; k < torque_sum_.size(); ++k) {
    world_->SetJointTorque(static_cast<int>(k), torque_sum_[k] / physics_divider_);
    torque_sum_[k] = 0.0;
  }
  for (const Push& p : scenario_.pushes) {
    if (t >= p.time_s && t < p.time_s + p.duration_s) {
      const int body = model_.FindBody(p.body);
      if (body < 0) throw std::runtime_error("push: no body '" + p.body + "'");
      Eigen::Matrix3d R;
      Eigen::Vector3d pos;
      world_->BodyPose(body, R, pos);
      world_->AddExternalForce(body, p.force_N, pos + R * model_.bodies[static_cast<size_t>(body)].p_BCm);
    }
  }
  world_->Step();
  for (size_t k = 0; k < q_.size(); ++k) {
    q_[k] = world_->JointPosition(static_cast<int>(k));
    qd_[k] = world_->JointVelocity(static_cast<int>(k));
    actuators_[k].SetJointState(q_[k], qd_[k]);
  }
  // IMU acceleration by differencing the IMU point's velocity over the step.
  const codegen::Frame& fi = model_.frames[static_cast<size_t>(imu_frame_)];
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  world_->BodyPose(fi.body, R, p);
  const Eigen::Vector3d v = world_->PointVelocity(fi.body, p + R * fi.X_BF.p);
  const double h = 1.0 / settings_.physics_rate_hz;
  // The accelerometer's own anti-aliasing low-pass (first order, 50 Hz, as
  // MEMS parts' digital filters): raw differenced velocity carries the
  // solver's step-to-step jitter.
  const double alpha = h / (h + 1.0 / (2.0 * M_PI * 50.0));
  imu_acceleration_W_ += alpha * ((v - last_imu_velocity_W_) / h - imu_acceleration_W_);
  last_imu_velocity_W_ = v;
}

bool Simulation::Step() {
  if (tick_ >= end_tick_) return false;
  ApplyFaults(TimeS());
  if (tick_ % central_divider_ == 0) CentralCycleDue();
  BoardsTick();
  ++tick_;
  if (tick_ % physics_divider_ == 0) PhysicsStep();
  if (tick_ % log_divider_ == 0) Observe();
  return tick_ < end_tick_;
}

void Simulation::Run(void (*progress)(double)) {
  uint64_t next_report = 0;
  const uint64_t report_every = std::max<uint64_t>(end_tick_ / 100, 1);
  while (Step()) {
    if (progress != nullptr && tick_ >= next_report) {
      progress(static_cast<double>(tick_) / static_cast<double>(end_tick_));
      next_report += report_every;
    }
  }
  if (progress != nullptr) progress(1.0);
}

}  // namespace wbc::sim
