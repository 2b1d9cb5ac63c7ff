#pragma once
// The co-simulation: ONE simulated clock in board periods. Per board period
// (default 100 us, from can.board_period_us):
//   1. central cycle due (every board_rate / central_rate periods): the buses
//      run to now, the IMU and sole F/T samples are published, scenario
//      keyframes move the posture, and the REAL central code
//      (central::CentralCycle: read states, fault monitor, controller, send)
//      runs against the central's nodes on the virtual buses;
//   2. the buses run to now (arbitration, frame timing, faults: hal/virtual_can);
//   3. every joint board (the REAL joint firmware, firmware::JointBoard)
//      takes its command frames, reads its simulated sensors, ticks, answers;
//      its actuator (actuators.hpp) advances one board period;
//   4. physics step due (every board_rate / physics_rate periods): the joint
//      torques, averaged over the step's board periods, and any pushes act
//      on the ODE world for one step.
// Nothing reads the wall clock; a run is a pure function of its inputs and seed.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "firmware/central/central_cycle.hpp"
#include "firmware/central/posture_hold_controller.hpp"
#include "firmware/joint/joint_board.hpp"
#include "firmware/protocol/can_config.hpp"
#include "hal/virtual_can/capture.hpp"
#include "hal/virtual_can/virtual_bus.hpp"
#include "host_sim/actuators.hpp"
#include "host_sim/scenario.hpp"
#include "host_sim/sensor_boards.hpp"
#include "host_sim/sensors.hpp"
#include "host_sim/world/ode_world.hpp"

namespace wbc::sim {

using DefaultModel = robots::default_robot::Model;

/// What a controller factory is given to build a controller for the seam.
struct ControllerContext {
  std::array<int, DefaultModel::kNumJoints> can_index;          ///< model joint -> flat CAN index
  std::array<double, DefaultModel::kNumJoints> standing_posture; ///< sim.standing_posture, model order
  bool cheater;                                                  ///< scenario asks for the ground-truth base
  const Scenario* scenario = nullptr;                            ///< the run's scenario (walk:, ...)
};

struct SimulationOptions {
  std::string out_dir;        ///< empty: write nothing
  bool capture = true;        ///< pcap + candump logs (out_dir/can/)
  double log_rate_hz = 100.0; ///< CSV rows per simulated second
  bool quiet = false;
  /// Empty: the interim PostureHoldController. Otherwise the controller the
  /// central cycle drives (e.g. central::WholeBodyRobotController).
  std::function<std::unique_ptr<central::RobotController>(const ControllerContext&)> controller_factory;
  std::string controller_name;
  /// Called at Finish with the factory's controller: name/value pairs for
  /// summary.json's "qp" object (solve statistics, iterations).
  std::function<void(central::RobotController&, std::vector<std::pair<std::string, double>>&)> controller_statistics;
  /// Called with the keyframes' CoM height offset (m from the standing
  /// height, ramped like the posture) with the factory's controller.
  std::function<void(central::RobotController&, double com_height_offset_m)> controller_com_height;
  /// Called at a scenario's stance change (0 double, 1 left, 2 right) with
  /// the factory's controller; empty: stance changes do not reach it.
  std::function<void(central::RobotController&, int support)> controller_support;
  /// Called at every log row with the factory's controller: name/value pairs
  /// of its internal references (DCM, VRP, step phase, ...), written to
  /// out_dir/controller.csv. The names of the first call are the header; a
  /// later row is written by those names (a missing one as nan, a new one
  /// dropped and counted in summary.json's controller_log_columns_dropped).
  std::function<void(central::RobotController&, std::vector<std::pair<std::string, double>>&)> controller_trace;
  /// Called when a scenario keyframe moves the posture or the weight split
  /// (ramped, every central cycle while a ramp runs) with the factory's
  /// controller; empty: keyframes do not reach it.
  std::function<void(central::RobotController&, const std::array<double, DefaultModel::kNumJoints>& posture,
                     double support_fraction_left)>
      controller_keyframe;
  /// Simulated times (s) of the QP reports: after the first central cycle
  /// at or past each, controller_qp_report writes out_dir/qp_report_T.txt
  /// (T with three decimals) of the factory's controller.
  std::vector<double> qp_report_times_s;
  std::function<void(central::RobotController&, double t_s, std::FILE* out)> controller_qp_report;
  /// Called at Finish with the factory's controller: name/value pairs for
  /// summary.json's "teleop" object (host_sim/teleop_hook.hpp).
  std::function<void(central::RobotController&, std::vector<std::pair<std::string, double>>&)> teleop_statistics;
};

struct FaultRecord {
  std::string what;     ///< injected: fault type; detected: FaultKindName
  std::string subject;  ///< joint, bus or sensor name
  double time_s = 0.0;
};

/// One logged sample for the plots (world frame).
struct TracePoint {
  double t;
  Eigen::Vector3d com;
  Eigen::Vector2d cop;
  bool cop_valid;
  Eigen::Vector2d dcm;
  Eigen::Vector3d l_foot, r_foot;
  double cop_margin;  ///< signed distance of the CoP to the support polygon (NaN: no support or no CoP)
  std::vector<std::pair<std::string, double>> controller;  ///< the controller's trace row (may be empty)
};

struct SimulationSummary {
  std::string scenario;
  std::string controller;
  std::vector<std::pair<std::string, double>> controller_statistics;
  std::vector<std::pair<std::string, double>> teleop_statistics;  ///< empty: no teleoperation
  bool placeholder = false;
  std::string placeholder_reason;
  double duration_s = 0.0;
  double simulated_s = 0.0;
  bool fell = false;
  double fall_time_s = -1.0;
  std::string fall_reason;
  double com_error_max_m = 0.0, com_error_rms_m = 0.0;  ///< |CoM_xy - CoM_xy at t = 0.5 s|
  double cop_error_max_m = 0.0, cop_error_rms_m = 0.0;  ///< |CoP - CoM_xy| while in contact
  double dcm_error_max_m = 0.0, dcm_error_rms_m = 0.0;  ///< |DCM_xy - CoM_xy at t = 0.5 s|
  double base_height_min_m = 0.0;
  /// Smallest signed distance of the measured CoP to the support polygon of
  /// the loaded feet (> 0 inside) after t = 0.5 s, until a fall.
  double cop_margin_min_m = std::numeric_limits<double>::infinity();
  /// |commanded - measured CoP| (both relative to the middle of the soles),
  /// when the controller reports its commanded CoP (cop_cmd_rel_x/y in its trace).
  double cop_tracking_error_max_m = 0.0, cop_tracking_error_rms_m = 0.0;
  /// Its 95th and 99th percentiles over the log's samples: the max is one
  /// heel strike's impact, these say how much of the walk is within them.
  double cop_tracking_error_p95_m = 0.0, cop_tracking_error_p99_m = 0.0;
  std::array<double, 2> feet_travel_m{};  ///< mid-feet displacement, world xy, since the start
  double heading_change_rad = 0.0;        ///< mean sole heading change since the start
  std::vector<std::string> bus_names;
  std::vector<double> bus_load;
  uint64_t central_cycles = 0;
  uint64_t central_deadline_misses = 0;  ///< modelled compute time beyond the period
  uint64_t reply_deadline_misses = 0;    ///< a joint's state missing in its command period
  uint64_t command_deadline_misses = 0;  ///< a bus's commands of the last period still queued at the next
  uint64_t states_rejected_central = 0;
  uint64_t commands_rejected_boards = 0;
  uint64_t send_failures = 0;
  uint64_t board_timeouts = 0;
  uint64_t frames_on_bus = 0;
  /// Values of a controller trace row whose name is not in controller.csv's
  /// header (written from the first row): dropped, so counted.
  uint64_t controller_log_columns_dropped = 0;
  uint64_t sensor_frames_accepted_central = 0;  ///< IMU / F/T frames over the bus (0: sensors not on the bus)
  uint64_t sensor_frames_rejected_central = 0;
  std::vector<std::pair<std::string, uint64_t>> sensor_rejections;  ///< by reason (non-zero only)
  std::vector<FaultRecord> injected, detected;
};

class Simulation {
 public:
  Simulation(const codegen::RobotModel& model, const protocol::CanConfig& can, const SimSettings& settings,
             const Scenario& scenario, const SimulationOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One board period; false once the scenario's duration is over.
  bool Step();
  /// To the end; progress(fraction) every 1 % when given.
  void Run(void (*progress)(double fraction) = nullptr);
  /// Closes the files and fills the summary (also writes summary.json, plots).
  const SimulationSummary& Finish();

  double TimeS() const { return static_cast<double>(tick_) * board_period_s_; }
  OdeWorld& World() { return *world_; }
  /// The virtual actuator of model joint k (their parameters as the settings made them).
  const JointActuator& Actuator(size_t k) const { return actuators_.at(k); }
  central::CentralCycle& Cycle() { return *cycle_; }
  firmware::JointBoard& JointBoardAt(size_t flat) { return boards_[flat].board; }
  size_t FlatIndex(const std::string& joint) const;
  const SimulationSummary& Summary() const { return summary_; }

 private:
  struct VirtualBoard {
    size_t bus;
    int model_joint;
    hal::VirtualCanBus::Node* node;
    firmware::JointBoard board;
    bool silent = false;
  };
  struct ActiveFault {
    FaultSpec spec;
    bool started = false, ended = false;
  };
  void CentralCycleDue();
  void WriteDueQpReports();
  void BoardsTick();
  void PhysicsStep();
  void PublishSensors();
  void PublishOnSensorBus(const hal::ImuSample& imu, const hal::WrenchSample (&ft)[2]);
  void ApplyFaults(double t);
  void ApplyKeyframes(double t);
  void Observe();
  void WriteControllerRow(double t);
  std::string SubjectOf(const central::FaultEvent& e) const;

  const codegen::RobotModel& model_;
  protocol::CanConfig can_;
  SimSettings settings_;
  Scenario scenario_;
  SimulationOptions options_;
  std::unique_ptr<OdeWorld> world_;
  std::vector<JointActuator> actuators_;  // model joint order
  std::vector<double> q_, qd_;            // ODE joint state after the last physics step
  std::vector<double> torque_sum_;
  std::vector<std::unique_ptr<hal::VirtualCanBus>> buses_;
  std::vector<hal::VirtualCanBus::Node*> central_nodes_;
  std::vector<VirtualBoard> boards_;
  std::vector<std::unique_ptr<hal::CanCaptureSink>> captures_;
  SimImu imu_;
  SimForceTorque sole_ft_[2];
  std::vector<VirtualSensorBoard> sensor_boards_;  ///< IMU / F/T boards on the bus (can.buses[].sensors)
  std::vector<uint64_t> sensor_lead_ns_;            ///< per bus, this cycle's sensor frames' duration
  class Clock;
  class GroundTruth;
  class CountingBus;
  std::vector<std::unique_ptr<CountingBus>> central_ports_;
  std::unique_ptr<Clock> clock_;
  std::unique_ptr<GroundTruth> ground_truth_;
  std::unique_ptr<central::PostureHoldController<DefaultModel>> controller_;  ///< null when a factory's runs
  std::unique_ptr<central::RobotController> custom_controller_;
  std::unique_ptr<central::CentralCycle> cycle_;
  std::array<double, DefaultModel::kNumJoints> standing_posture_{};
  GaussianNoise noise_;
  std::vector<ActiveFault> faults_;
  size_t next_keyframe_ = 0;
  size_t next_stance_ = 0;
  std::array<double, DefaultModel::kNumJoints> ramp_from_{}, ramp_to_{};
  std::array<double, DefaultModel::kNumJoints> posture_now_{};  ///< the posture the keyframes last set
  double ramp_start_s_ = 0.0, ramp_end_s_ = 0.0;
  double support_from_ = 0.5, support_to_ = 0.5, support_left_ = 0.5;
  double com_height_from_ = 0.0, com_height_to_ = 0.0, com_height_now_ = 0.0;
  bool ramping_ = false;
  size_t monitor_events_seen_ = 0;
  size_t qp_reports_written_ = 0;  // of options_.qp_report_times_s, in order
  int sole_frames_[2] = {-1, -1};
  int imu_frame_ = -1;
  Eigen::Vector3d last_imu_velocity_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_acceleration_W_ = Eigen::Vector3d::Zero();
  double board_period_s_ = 1e-4;
  uint64_t tick_ = 0, end_tick_ = 0;
  uint32_t central_divider_ = 10, physics_divider_ = 5, log_divider_ = 100;
  double initial_base_z_ = 0.0;
  Eigen::Vector2d com_ref_ = Eigen::Vector2d::Zero();
  bool com_ref_set_ = false;
  double com_err_sq_ = 0.0, cop_err_sq_ = 0.0, dcm_err_sq_ = 0.0;
  uint64_t com_samples_ = 0, cop_samples_ = 0;
  double cop_tracking_sq_ = 0.0;
  uint64_t cop_tracking_samples_ = 0;
  std::vector<double> cop_tracking_errors_;  // every sample, for the percentiles
  Eigen::Vector2d feet_start_ = Eigen::Vector2d::Zero();
  double heading_start_ = 0.0;
  bool feet_start_set_ = false;
  std::FILE* csv_ = nullptr;
  std::FILE* controller_csv_ = nullptr;
  std::vector<std::pair<std::string, double>> controller_row_;
  std::vector<std::string> controller_columns_;  // controller.csv's header
  std::vector<TracePoint> trace_;
  SimulationSummary summary_;
  bool finished_ = false;
};

void WriteSummaryJson(const std::string& path, const SimulationSummary& summary);
/// com_cop.svg (CoM and CoP against time, x and y), footprint.svg (top
/// view: feet, CoM and CoP paths), com_feet_xz.svg (side view: CoM and soles),
/// and, when the controller traces them, dcm_vrp.svg (DCM and VRP reference
/// vs estimate/desired, Hopkins Fig. 6 style) and cop_support.svg (measured
/// vs commanded CoP and the CoP's margin to the support polygon), in the
/// style of the papers' figures.
void WritePlots(const std::string& dir, const std::vector<TracePoint>& trace, double foot_length_m,
                double foot_width_m);
void WriteControllerPlots(const std::string& dir, const std::vector<TracePoint>& trace);
void PrintSummary(std::FILE* out, const SimulationSummary& summary);

/// Builds the robot model from the URDF and robot.yaml (codegen front end).
codegen::RobotModel LoadRobotModel(const std::string& urdf_path, const std::string& config_path);
/// One joint's actuator in the simulator: the model's (gear, rotor, spring,
/// torque limit) with robot.yaml sim's friction, spring damping, encoders and
/// noise; the joints move on between physics steps as sim.joint_motion says.
ActuatorParameters ActuatorParametersOf(const codegen::Actuator& actuator, const SimSettings& settings);

}  // namespace wbc::sim
