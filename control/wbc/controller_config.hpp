#pragma once
// The whole-body controller's configuration as plain data: fixed-size arrays,
// no strings owned, no heap, so the firmware fills it from constants or from
// a host-side loader (controller_config_yaml.hpp) and hands it over at
// start-up. Frames and joints are indices of the generated model
// (Model::kFrame_<name>, Model::kJoints order). Units SI.
#include <array>
#include <cstdint>

namespace wbc::whole_body {

inline constexpr int kMaxTasks = 24;          ///< task slots of one controller
inline constexpr int kMaxLevels = 4;          ///< strict priority levels
inline constexpr int kMaxCorners = 4;         ///< contact points of one contact
inline constexpr int kMaxConfigJoints = 64;   ///< per-joint arrays in the config
inline constexpr int kNameLength = 32;
inline constexpr int kMaxConfigContacts = 4;  ///< contact slots in the config

/// Decision variables (Feng III, Hopkins III-C).
enum class Formulation : std::uint8_t {
  kFull,     ///< X = [q̈, τ, ρ]; all n equations of motion as equality (Feng III, Eq. 2)
  kReduced,  ///< X = [q̈, ρ]; τ eliminated by Hopkins (18), the 6 centroidal rows (13) as equality
};

enum class Priorities : std::uint8_t {
  kWeighted,  ///< one QP, the tasks' weights set their importance (all three papers)
  kStrict,    ///< a cascade of QPs, one per level (Ivaldi's stack of tasks)
};

/// How a strict level's optimum constrains the levels below it.
enum class StrictMode : std::uint8_t {
  kEquality,    ///< A_k X = A_k X*_k: the achieved task values are kept exactly
  kSlackBound,  ///< |A_k X - b_k| <= |A_k X*_k - b_k| + slack_tolerance, row by row
};

/// How a contact's force is parameterised (the variables ρ of that contact).
enum class ContactModel : std::uint8_t {
  kSurface,  ///< 6-D wrench in the sole frame; friction on the resultant, CoP in the sole rectangle (Feng III-B)
  kPoints,   ///< a 3-D force per corner, in the sole frame; linearised cone |Fx|,|Fy| <= μ Fz per corner
  kPyramid,  ///< 4 friction-pyramid generator magnitudes per corner, F = β ρ, ρ >= 0 (Hopkins (11))
};

enum class TaskType : std::uint8_t {
  kFramePose,            ///< 6 rows: position and orientation of a frame (Feng III-A.1, Hopkins (21), LQP (6))
  kFramePosition,        ///< 3 rows
  kFrameOrientation,     ///< 3 rows (2 with a free axis, Feng V-B.2)
  kCenterOfMass,         ///< 3 rows
  kLinearMomentumRate,   ///< 3 rows (Hopkins (19))
  kAngularMomentumRate,  ///< 3 rows
  kPosture,              ///< one row per joint (LQP (7), Hopkins (20))
  kCop,                  ///< 2 rows: centre of pressure of one contact (Feng III-A.2)
  kWeightDistribution,   ///< 1 row: Fz_a / (Fz_a + Fz_b) = w* (Feng III-A.3)
  kContactNoAcceleration,///< 6 rows: a contact frame does not accelerate (soft; Feng III-A.1 with ẍ* = 0)
  kRegularizeAcceleration, ///< q̈ -> 0 (Feng III-A.4)
  kRegularizeTorque,     ///< τ -> 0 (Feng III-A.4, LQP 3.1)
  kRegularizeForce,      ///< ρ -> 0 (Feng III-A.4, Hopkins (12))
  kTorqueChange,         ///< τ -> τ of the previous tick (Feng III-A.5)
  /// Every active contact's wrench (sole frame; moments over kWrenchChangeMomentArmM)
  /// -> its wrench of the previous tick: how fast the commanded CoP and the
  /// force split may move, which the joint boards' force loops follow with a lag.
  kWrenchChange,
  /// Every active contact's tangential force over the root of its normal
  /// force of the previous tick, at least its min_normal_force and 1 N (no
  /// division by a zero floor): w Σ_c (fx_c² + fy_c²) / fz_c. At its minimum
  /// every contact uses the same friction ratio, so a landing sole is not
  /// driven to its friction bound while the loaded sole could push instead.
  /// Tried on the terrain sweeps and left off in controller.yaml: more runs
  /// fell (docs/unmodelled-terrain.md, session 17).
  kFrictionUse,
};

/// The moment rows of kWrenchChange are divided by this arm (m), so that a
/// CoP moving by that much under a given normal force costs as much as the
/// force changing by itself: a sole's half-length.
inline constexpr double kWrenchChangeMomentArmM = 0.1;

/// 1.0 per joint (the per-joint task defaults). A constant, not a
/// constructor: the config structs stay aggregates, which the configuration
/// image's field walk needs (firmware/central/config_image/field_walk.hpp).
inline constexpr std::array<double, kMaxConfigJoints> kOnePerConfigJoint = [] {
  std::array<double, kMaxConfigJoints> a{};
  for (double& x : a) x = 1.0;
  return a;
}();

/// One task slot. Row selection: axes[0..2] linear x y z, axes[3..5] angular,
/// world axes (a frame task) or the momentum/CoM axes.
struct TaskConfig {
  char name[kNameLength] = {};
  TaskType type = TaskType::kPosture;
  bool enabled = true;
  double weight = 1.0;
  /// Strict priorities: 0 is the most important level. Regularisation tasks
  /// (kRegularize*, kTorqueChange, kWrenchChange, kFrictionUse) enter every level's cost whatever their level,
  /// so that each QP of the cascade is strictly convex.
  int level = 0;
  int frame = -1;       ///< frame tasks: Model::kFrame_<name>
  int contact = -1;     ///< kCop, kContactNoAcceleration; kWeightDistribution: contact a
  int contact_b = -1;   ///< kWeightDistribution: contact b
  std::array<bool, 6> axes = {true, true, true, true, true, true};
  /// Frame orientation: rotation about this axis (in the desired frame D) is free.
  bool free_axis = false;
  std::array<double, 3> free_axis_D = {0.0, 0.0, 1.0};
  /// PD gains of ẍ* = a_d + kd (v_d - v) + kp (x_d - x), per row (linear 0..2, angular 3..5).
  std::array<double, 6> kp = {0, 0, 0, 0, 0, 0};
  std::array<double, 6> kd = {0, 0, 0, 0, 0, 0};
  /// kPosture: per-joint gains (kp_joint * kp[0]) and row weights; default 1.
  std::array<double, kMaxConfigJoints> joint_gain_scale = kOnePerConfigJoint;
  std::array<double, kMaxConfigJoints> joint_weight = kOnePerConfigJoint;
};

struct ContactConfig {
  char name[kNameLength] = {};
  int frame = -1;                 ///< the sole frame: z is the contact normal
  ContactModel model = ContactModel::kSurface;
  int num_corners = 4;            ///< corners in the sole frame (z = 0 plane for a sole)
  std::array<std::array<double, 3>, kMaxCorners> corners{};
  double friction = 0.6;          ///< μ
  /// m, kSurface only: the CoP box lies this far inside the corners'
  /// rectangle on every side (CopRectangleOf). A CoP commanded on the very
  /// edge leaves no room for the sole's own tracking error, and a sole whose
  /// CoP reaches its edge rolls about it; 0 = the rectangle itself.
  double cop_margin = 0.0;
  /// N; a floor that keeps a foot in contact pressed on the ground (a
  /// landed sole left at 0 N hovers and spins: docs/unmodelled-terrain.md).
  /// Clipped to the ramped maximum, so a contact that takes off carries none
  /// (LQP (5)).
  double min_normal_force = 0.0;
  double max_normal_force = 2000.0;
  /// Contact creation and release ramp the maximum normal force over this
  /// time, never a jump (the minimum clipped to it); 0 switches at once.
  double ramp_time = 0.1;
  /// The no-acceleration condition J ẍ + J̇v = 0 (Feng III-A.1, LQP (3)):
  /// hard equality, or a soft task of this weight.
  bool hard_no_acceleration = true;
  double no_acceleration_weight = 1e3;
  bool active_at_start = true;
};

struct ControllerConfig {
  Formulation formulation = Formulation::kFull;
  Priorities priorities = Priorities::kWeighted;
  StrictMode strict_mode = StrictMode::kEquality;
  double slack_tolerance = 1e-6;
  double dt = 0.001;                  ///< control period, s
  double position_limit_horizon = 0.05;  ///< T of Hopkins (14), s
  bool position_limits = true;
  bool velocity_limits = true;
  bool torque_limits = true;
  /// A QP made infeasible by the joint position/velocity bounds (against the
  /// hard contacts) is solved again with the bounds that exclude q̈ = 0 as
  /// soft rows of joint_limit_soft_weight, then with no joint bound hard
  /// (priority_cascade.hpp); off: such a tick is a failed tick (safe output).
  bool relax_joint_limits = false;
  double joint_limit_soft_weight = 100.0;
  double torque_limit_scale = 1.0;    ///< of Model::kJoints[i].torque_limit
  double velocity_limit_scale = 1.0;  ///< of Model::kJoints[i].velocity_limit
  /// Safe output on a failed tick: the last good torques and wrenches times
  /// safe_decay^k after k failed ticks in a row (k >= 1).
  double safe_decay = 0.9;
  int max_qp_iterations = 0;          ///< 0: the solver's default bound
  bool warm_start = true;
  int num_tasks = 0;
  std::array<TaskConfig, kMaxTasks> tasks{};
  int num_contacts = 0;
  std::array<ContactConfig, kMaxConfigContacts> contacts{};
};

}  // namespace wbc::whole_body
