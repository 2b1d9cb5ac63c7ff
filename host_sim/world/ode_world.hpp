#pragma once
// The robot and its terrain in ODE (Open Dynamics Engine, Debian's libode-dev,
// double precision), built from the SAME kinematic tree the generated model
// comes from (wbc::codegen::RobotModel: URDF + robot.yaml, fixed links
// merged): one ODE body per model body, at its centre of mass, with the
// model's mass and inertia; one hinge (or slider) per joint with the URDF's
// limits; the URDF's collision primitives (feet are boxes: 4 contact points
// each when flat, up to 8 on an edge or a step).
//
// Contacts (docs/simulator.md states the numbers):
//  - friction: dContactApprox1, ODE's friction-pyramid approximation in which
//    mu is a COEFFICIENT (|f_t| <= mu f_n, f_n the contact's normal force of
//    the same step), one pyramid face per tangent direction; without it ODE
//    reads mu as a force bound in newtons;
//  - soft contact from a stiffness k and damping c: ERP = h k / (h k + c),
//    CFM = 1 / (h k + c) (ODE manual, "Joint error and the ERP" / "Soft
//    constraint and CFM"): this is the implicit-Euler discretisation of a
//    spring-damper, stable for any h; k sets the penetration, and
//    w = sqrt(k / m_contact) sets how well a step h resolves it.
//
// Determinism: fixed step, dRandSetSeed, simple (ordered) spaces, no wall
// clock, every container ordered by body / joint index.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "codegen/model/robot_model.hpp"

namespace wbc::sim {

struct ContactParameters {
  double stiffness_N_per_m = 2.0e5;  ///< per contact point
  double damping_Ns_per_m = 2.0e3;
  double friction_coefficient = 0.8;
  int max_contacts_per_pair = 8;
};

enum class TerrainKind { kFlat, kSlope, kSteps, kDebris, kBalanceBoard, kBox };

struct TerrainSpec {
  TerrainKind kind = TerrainKind::kFlat;
  double slope_deg = 5.0;             ///< kSlope: incline about y (uphill along +x; < 0: downhill, from a plateau)
  double ramp_length_m = 1.0;         ///< kSlope, downhill: the ramp's horizontal length down to the ground
  double step_height_m = 0.05;        ///< kSteps: a staircase starting at step_start_x_m
  double step_depth_m = 0.3;          ///< kBox: one box this long (x) and step_height_m high from step_start_x_m
  double step_start_x_m = 0.35;
  int step_count = 3;
  int debris_count = 6;               ///< kDebris: small boxes ahead of the robot
  double debris_size_m = 0.02;
  double board_length_m = 0.6;        ///< kBalanceBoard (Hopkins 2015, Fig. 8): a plank on a pivot
  double board_width_m = 0.5;
  double board_thickness_m = 0.03;
  double board_mass_kg = 4.0;
  double pivot_height_m = 0.08;       ///< plank underside above the ground at the pivot
  bool board_pivot_about_x = true;    ///< tilts side to side (roll); false: fore-aft (pitch)
  double board_pivot_damping_Nms = 5.0;
};

/// The height of the ground the robot starts on (the origin's surface):
/// the plank of a balance board, the plateau above a downhill ramp, else 0.
double StartGroundHeight(const TerrainSpec& terrain);

struct WorldOptions {
  double time_step_s = 5e-4;
  ContactParameters contact;
  TerrainSpec terrain;
  double gravity_m_per_s2 = 9.81;
  bool fixed_base = false;             ///< weld the base to the world (model checks)
  bool limb_collisions = true;         ///< non-foot primitives collide with the terrain
  bool joint_limits = true;            ///< the URDF's position limits as ODE joint stops
  /// Rigid (non series-elastic) joints: add the reflected rotor inertia
  /// J_r N^2 about the joint axis to the child body (ODE has no armature);
  /// off for the checks against the generated model, whose mass matrix has
  /// no rotor inertia.
  bool lump_rigid_rotor_inertia = true;
  bool exact_solver = true;            ///< dWorldStep (Dantzig LCP); false: dWorldQuickStep
  int quickstep_iterations = 40;
  uint32_t seed = 1;
};

/// ERP and CFM of a spring k and damper c at step h (ODE manual, 3.8).
void ContactErpCfm(double stiffness, double damping, double h, double& erp, double& cfm);

/// The wrench the ground (or any terrain) exerts on one foot, summed over its
/// contacts, about the sole frame origin, world axes; plus the CoP.
struct FootContact {
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_W = Eigen::Vector3d::Zero();  ///< about the sole origin
  int contacts = 0;
};

class OdeWorld {
 public:
  /// Builds the robot at joint positions q_joints (model order) with the base
  /// at X_WB (R_WB, p_WB); the caller places it (see PlaceOnGround).
  OdeWorld(const codegen::RobotModel& model, const WorldOptions& options, const Eigen::VectorXd& q_joints,
           const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_WB);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  /// Joint torques held over the next Step (model joint order).
  void SetJointTorque(int joint, double tau_Nm) { joint_torque_[static_cast<size_t>(joint)] = tau_Nm; }
  /// A force at a point of a body (world), for the next Step only.
  void AddExternalForce(int body, const Eigen::Vector3d& f_W, const Eigen::Vector3d& p_W);
  void Step();

  double TimeS() const { return static_cast<double>(steps_) * options_.time_step_s; }
  uint64_t Steps() const { return steps_; }
  int NumJoints() const { return static_cast<int>(joints_.size()); }
  double JointPosition(int joint) const;
  double JointVelocity(int joint) const;
  /// Model coordinates (codegen/CONVENTIONS.md): q = [p_WB, quat xyzw, joints],
  /// v = [v_B, w_B (base frame), joint rates].
  void GetState(Eigen::VectorXd& q, Eigen::VectorXd& v) const;
  /// Pose and velocity of a body's frame (not its CoM).
  void BodyPose(int body, Eigen::Matrix3d& R_WB, Eigen::Vector3d& p_WB) const;
  Eigen::Vector3d PointVelocity(int body, const Eigen::Vector3d& p_W) const;
  Eigen::Vector3d AngularVelocity(int body) const;
  Eigen::Vector3d CenterOfMass() const;
  Eigen::Vector3d CenterOfMassVelocity() const;
  double TotalMass() const { return total_mass_; }
  /// Contact wrench on the body that holds `frame` (a sole), about that frame.
  FootContact FootWrench(int frame) const;
  /// The balance board's plank (terrain kBalanceBoard): the hinge's angle and
  /// rate, the plank's orientation and angular velocity (world); false without one.
  bool BoardState(double& hinge_angle_rad, double& hinge_rate_rad_per_s, Eigen::Matrix3d& R_W_board,
                  Eigen::Vector3d& w_W_board) const;
  /// Every contact force of the last step on bodies other than the feet (a fall touches down).
  int NonFootContacts() const { return non_foot_contacts_; }
  const codegen::RobotModel& Model() const { return model_; }
  const WorldOptions& Options() const { return options_; }

 private:
  struct Impl;
  const codegen::RobotModel& model_;
  WorldOptions options_;
  std::unique_ptr<Impl> impl_;
  std::vector<double> joint_torque_;
  std::vector<int> joints_;  // joint index -> body index
  std::vector<double> q0_;   // joint positions at construction (ODE angles start at 0)
  double total_mass_ = 0.0;
  uint64_t steps_ = 0;
  int non_foot_contacts_ = 0;
};

/// Forward kinematics of the model tree (no ODE): world poses of every body
/// for base pose X_WB and joint positions; used to place the robot.
void BodyPosesAt(const codegen::RobotModel& model, const Eigen::VectorXd& q_joints, const Eigen::Matrix3d& R_WB,
                 const Eigen::Vector3d& p_WB, std::vector<codegen::Pose>& X_WB_out);

/// Base height that puts the lower of the model's sole frames at z = ground_z.
double BaseHeightForSoles(const codegen::RobotModel& model, const Eigen::VectorXd& q_joints, double ground_z);

}  // namespace wbc::sim
