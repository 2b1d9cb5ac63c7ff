#pragma once
// What a simulation run is made of, as data:
//  - SimSettings: the `rates:` and `sim:` sections of robot.yaml (loop rates,
//    contact model, actuator and sensor details, the standing posture and its
//    gains); codegen ignores both sections.
//  - Scenario: host_sim/scenarios/<name>.yaml (duration, terrain, pushes,
//    posture keyframes, faults), every value overridable from the command line.
// Schema: docs/simulator.md. Host only (yaml-cpp, exceptions on bad input).
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/world/ode_world.hpp"

namespace wbc::sim {

struct GainPair {
  double stiffness = 0.0;
  double damping = 0.0;
};

struct SimSettings {
  // rates:
  double central_rate_hz = 1000.0;
  double physics_rate_hz = 2000.0;
  double board_rate_hz = 10000.0;  ///< from can.board_period_us unless rates.board_hz is given
  double central_compute_s = 2e-4; ///< modelled compute time of a central cycle (deadline check)
  uint32_t stale_periods = 3;
  // sim:
  ContactParameters contact;
  bool exact_solver = true;
  int quickstep_iterations = 40;
  double motor_friction_Nms = 2.0;
  double spring_damping_Nms_per_rad = 2.0;
  /// sim.joint_motion: between two physics steps the joints move on at the
  /// velocity ODE reported (move_on, true) or are held (hold; actuators.hpp).
  bool joints_move_on = true;
  double sea_force_kp = 3.0;              ///< joint boards' SEA force loop (firmware default 3)
  double sea_force_ki = 30.0;
  double sea_force_damping_ratio = 0.8;   ///< sets the loop's kd per actuator
  double sea_dob_bandwidth_rad_per_s = 300.0;  ///< 0 = observer off
  double joint_encoder_bits = 19;
  double position_noise_rad = 2e-5;
  double velocity_noise_rad_per_s = 2e-3;
  double gyro_noise_rad_per_s = 2e-3;
  double accel_noise_m_per_s2 = 2e-2;
  double force_noise_N = 0.5;
  double torque_noise_Nm = 0.05;
  std::map<std::string, double> standing_posture;  ///< joint name -> rad (others 0)
  std::map<std::string, GainPair> group_gains;     ///< joint group -> PD gains
  std::map<std::string, GainPair> joint_gains;     ///< per-joint overrides
};

struct Push {
  std::string body = "pelvis";
  double time_s = 0.0;
  double duration_s = 0.1;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();  ///< world frame, at the body's CoM
};

struct PostureKeyframe {
  double time_s = 0.0;
  std::map<std::string, double> joints;  ///< absolute targets; unnamed joints keep the standing posture
  double support_fraction_left = 0.5;
  /// CoM height reference, offset from the standing height (m, negative: lower),
  /// whole-body pipeline only; a keyframe without it returns to 0.
  double com_height_offset_m = 0.0;
};

enum class FaultType { kBoardSilent, kDropFrames, kCorruptFrames, kSensorNaN, kStuckEncoder, kBusOff, kDelayFrames };

/// A support change of the standing robot (whole-body pipeline): at time_s
/// the weight moves onto one foot and the other lifts, or back to both.
struct StanceChange {
  double time_s = 0.0;
  int support = 0;  ///< 0: double, 1: left foot, 2: right foot (behaviour::Support)
};

struct FaultSpec {
  FaultType type = FaultType::kBoardSilent;
  double time_s = 0.0;
  double duration_s = 0.0;  ///< 0 = until the end
  std::string joint;        ///< board_silent, drop/corrupt/delay (the joint's board), sensor_nan joint:, stuck_encoder
  /// sensor_nan: "imu", "left_ft", "right_ft" or "joint"; drop/corrupt/delay
  /// frames: the sensor board of that name (can.buses[].sensors) instead of a joint's
  std::string sensor;
  std::string bus;          ///< bus_off: the bus name (the central's controller goes bus-off)
  double probability = 1.0; ///< drop / corrupt
  double delay_s = 0.0;     ///< delay_frames (delay_ms:): receivers get the board's frames this much later
};
const char* FaultTypeName(FaultType type);

struct Scenario {
  std::string name = "stand";
  std::string description;
  std::string file;
  double duration_s = 10.0;
  uint64_t seed = 1;
  bool cheater = false;      ///< ground-truth base state to the controller (debugging only)
  bool placeholder = false;  ///< the interim controller cannot do what this scenario asks
  std::string placeholder_reason;
  TerrainSpec terrain;
  /// `sim: {solver: exact|quick}`: this scenario's ODE solver instead of
  /// robot.yaml's sim.solver ("" keeps it). The balance board needs the exact
  /// one (docs/simulator.md, "Terrain"): 20 quickstep iterations do not
  /// converge on the chain world-hinge-plank-contacts-robot, and the robot's
  /// joints chatter with the error.
  std::string solver;
  std::optional<bool> joints_move_on;  ///< sim.joint_motion override (move_on: true, hold: false); unset: the robot's
  std::vector<Push> pushes;
  std::vector<PostureKeyframe> keyframes;
  std::vector<FaultSpec> faults;
  std::vector<StanceChange> stance;
  // walk: (whole-body pipeline, walk mode) what the robot walks.
  bool walk = false;
  std::string walk_type = "straight";  ///< straight | sideways | turn | plan
  double step_length_m = 0.0;    ///< straight: stride (negative: backwards); sideways: side step (+: left)
  double step_duration_s = 0.0;  ///< transfer + swing of one step
  double transfer_fraction = 0.2;  ///< share of step_duration in double support
  double swing_apex_m = 0.05;
  double turn_angle_rad = 0.0;   ///< turn
  double max_turn_step_rad = 0.4;
  double walk_start_s = 1.0;     ///< standing time before the first step
  std::string footsteps_file;    ///< plan: FootstepPlan YAML (footholds in the start mid-feet frame); empty: inline
  int steps = 0;
  // The walk's own settings: each one given overrides that member of the
  // controller's behaviour::WalkingConfig (ApplyScenarioWalkSettings,
  // whole_body_factory.hpp); an absent key leaves the controller's value, so a
  // scenario never restates, or silently overrides, a controller default.
  // Late touchdowns (docs/balance-walking.md):
  std::optional<bool> hold_plan_while_late;         ///< WalkingConfig::hold_plan_while_late
  std::optional<double> late_heel_strike_force_N;   ///< StepMachineConfig::late_heel_strike_force_N
  // Unmodelled terrain (docs/unmodelled-terrain.md):
  std::optional<bool> terrain_footholds;            ///< TerrainFootholdConfig::enabled
  std::optional<double> touchdown_force_N;          ///< WalkingConfig::touchdown_force_N (0: no touchdown compliance)
  std::optional<double> touchdown_tilt_rad;         ///< WalkingConfig::touchdown_tilt_rad (key in degrees)
  std::optional<bool> partial_footholds;            ///< PartialFootholdConfig::enabled
  std::optional<double> estimator_edge_margin_m;    ///< WalkingConfig::estimator_edge_margin_m
  // The touchdown's own parameters (docs/balance-walking.md, "CoP tracking
  // through touchdowns (session 7)"):
  std::optional<double> heel_strike_force_N;        ///< StepMachineConfig::heel_strike_force_N (before the nominal end)
  std::optional<double> contact_ramp_s;             ///< StepMachineConfig::contact_ramp_s
  std::optional<double> touchdown_speed_mps;        ///< WalkingConfig::touchdown_speed_mps
  std::optional<double> replan_vrp_bridge_s;        ///< WalkingConfig::replan_vrp_bridge_s (0: off)
  std::optional<double> start_vrp_bridge_s;         ///< WalkingConfig::start_vrp_bridge_s (0: the replans')
  std::optional<double> transfer_split_weight;      ///< WalkingConfig::transfer_split_weight (0: off)
  // `walk: {recovery: {enabled, min_swing, foothold_gain, margin, reach: [x_min, x_max, y_min, y_max],
  // liftoff_replan_distance, mid_swing_until, mid_swing_persist}}` (behaviour::RecoveryStepConfig,
  // docs/unmodelled-terrain.md "A recovery step after a bad landing (session 8)").
  std::optional<bool> recovery_enabled;
  std::optional<double> recovery_min_swing_s;
  std::optional<double> recovery_foothold_gain;
  std::optional<double> recovery_margin_m;          ///< RecoveryStepConfig::stance_margin_m
  std::optional<std::vector<double>> recovery_reach_m;  ///< [x_min, x_max, y_min, y_max]
  std::optional<double> recovery_liftoff_replan_m;  ///< RecoveryStepConfig::liftoff_replan_distance_m (0: at recovery steps only)
  std::optional<double> recovery_mid_swing_until;   ///< RecoveryStepConfig::mid_swing_until_fraction (0: at lift-offs only)
  std::optional<double> recovery_mid_swing_persist_s;  ///< RecoveryStepConfig::mid_swing_persist_s
  // `walk: {toe_off: true, knee_soft: [min, max], ankle_soft: [min, max]}`
  // (rad): the step machine's reactive toe-off and its soft limits
  // (StepMachineConfig); absent: the robot's configuration (controller.yaml toe_off:).
  std::optional<bool> toe_off;                      ///< StepMachineConfig::enable_toe_off
  // `walk: {edge_contact: true}`: a landing sole on its toe or heel edge is
  // a line contact there until it is flat (WalkingConfig::edge_contact,
  // edge_contact.hpp); absent: controller.yaml edge_contact:.
  std::optional<bool> edge_contact;                 ///< EdgeContactConfig::enabled
  std::optional<std::vector<double>> knee_soft_rad;   ///< [knee_soft_min_rad, knee_soft_max_rad]
  std::optional<std::vector<double>> ankle_soft_rad;  ///< [ankle_soft_min_rad, ankle_soft_max_rad]
};

/// Reads the `rates:` and `sim:` sections (and can.board_period_us) of robot.yaml.
SimSettings LoadSimSettings(const std::string& robot_yaml_path);
Scenario LoadScenario(const std::string& path);
/// A name (host_sim/scenarios/<name>.yaml under `scenario_dir`) or a path.
std::string ResolveScenarioPath(const std::string& name_or_path, const std::string& scenario_dir);

}  // namespace wbc::sim
