#pragma once
// The stand behaviour (Hopkins et al. 2015, IV-A): balance in double or
// single support while the upper body tracks given joint trajectories.
//
//  * Momentum (IV-A.1): a DCM reference over the support (the middle of the
//    feet, or the stance sole), tracked by the PI law of II-B; the linear
//    momentum rate from (19) and angular momentum damping.
//  * Feng V-A.3: the desired DCM (and CoM) is offset by the integral of the
//    error between it and the measured CoP, so the true CoM settles over the
//    intended point despite model errors (only while steady: standing still).
//  * Support changes: double -> single moves the DCM onto the stance sole
//    (minimum-jerk, transfer_s), unloads the other foot (contact ramp), then
//    lifts it by lift_height_m (minimum-jerk); single -> double lowers it until
//    its sole force says it landed, reloads it and moves the DCM back.
//  * Upper body (IV-A.2): JointTrajectory + PD (20).
#include <array>
#include <cstdint>

#include "control/behaviour/contact_ramp.hpp"
#include "control/behaviour/feng_integrators.hpp"
#include "control/behaviour/footstep_plan.hpp"
#include "control/behaviour/joint_trajectory.hpp"
#include "control/behaviour/min_jerk.hpp"
#include "control/behaviour/step_state_machine.hpp"
#include "control/behaviour/swing_trajectory.hpp"
#include "control/dcm/dcm_tracker.hpp"

namespace wbc::behaviour {

enum class Support : std::uint8_t { kDouble, kLeft, kRight };  // kLeft: standing on the left foot

struct StandConfig {
  double mass_kg = 61.0;
  double gravity_mps2 = 9.81;
  double com_height_m = 0.85;
  dcm::DcmTrackerGains tracker{};
  double transfer_s = 1.5;
  double contact_ramp_s = 0.2;
  double lift_height_m = 0.05;
  double lift_s = 1.0;
  double landing_force_N = 150.0;
  double landing_speed_mps = 0.03;  // keep lowering at this speed until the sole is loaded
  // Feng V-A.3 (needs the measured CoP in StandMeasurement::p_WCop); off by default, as in the
  // default robot's controller.yaml (docs/balance-walking.md says why).
  bool com_offset_integrator = false;
  double com_offset_gain_per_s = 0.5;
  double com_offset_limit_m = 0.03;
  double upper_body_kq = 15.0;  // Hopkins Table I, arms
  double upper_body_bq = 10.0;
};

struct StandMeasurement {
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();
  Eigen::Vector3d k_WCom = Eigen::Vector3d::Zero();
  std::array<SolePose, 2> sole{};
  std::array<double, 2> sole_force_z_N{};
  Eigen::Vector3d p_WCop = Eigen::Vector3d::Zero();  // measured net CoP
  JointVector q_upper = JointVector::Zero();
  JointVector qd_upper = JointVector::Zero();
};

enum class StandState : std::uint8_t { kSteady, kShifting, kUnloading, kLifting, kLowering, kLoading, kReturning };

struct StandReferences {
  Support support = Support::kDouble;  // the support being held (or reached)
  StandState state = StandState::kSteady;
  dcm::DcmReference dcm{};
  dcm::DcmTrackerOutput momentum{};
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();
  std::array<FootContact, 2> contacts{};
  bool free_foot_active = false;  // the lifted (or lifting/lowering) foot's pose reference below is live
  Foot free_foot = Foot::kLeft;
  SwingState free_foot_ref{};
  Eigen::Matrix3d R_WPelvis = Eigen::Matrix3d::Identity();
  JointVector qdd_upper = JointVector::Zero();  // (20)
  Eigen::Vector2d com_offset = Eigen::Vector2d::Zero();
  bool valid = false;
};

class StandBehaviour {
 public:
  bool Start(const StandMeasurement& measured, const StandConfig& config, int num_upper_joints);
  /// Requests a support change; false while a transition runs or for a no-op.
  bool RequestSupport(Support target);
  /// The CoM height above the soles to balance at, from now on (a squat,
  /// teleoperation's waist height): the DCM reference's height and
  /// ω = sqrt(g / h) follow it, so that the DCM law is the one of the
  /// pendulum the robot is, and its vertical reference does not pull the CoM
  /// back to the height it started at. False (nothing changed) before Start
  /// or for a height that is not finite or under 0.1 m.
  bool SetComHeight(double height_m);
  /// Replaces the upper-body trajectory (its time runs from the call).
  bool SetUpperBodyTrajectory(const JointTrajectory& trajectory);
  bool Tick(const StandMeasurement& measured, double dt_s, StandReferences& out);

  StandState State() const { return state_; }
  Support CurrentSupport() const { return support_; }

 private:
  Eigen::Vector3d SupportPoint(Support s) const;
  void StartDcmMove(const Eigen::Vector3d& target);

  StandConfig config_{};
  int num_upper_ = 0;
  std::array<SolePose, 2> soles_{};  // footholds (the free foot's: where it left)
  Support support_ = Support::kDouble;
  Support target_ = Support::kDouble;
  StandState state_ = StandState::kSteady;
  double state_time_ = 0.0;
  double omega_ = 3.4;
  double com_height_m_ = 0.85;  // SetComHeight's; config_.com_height_m until then
  std::array<Quintic, 3> dcm_move_{};
  Eigen::Vector3d xi_nominal_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_ref_ = Eigen::Vector3d::Zero();
  std::array<ContactRamp, 2> ramp_{};
  std::array<ContactMode, 2> mode_{ContactMode::kFull, ContactMode::kFull};
  Quintic free_foot_z_{};  // height of the free foot over its phase
  double free_foot_ground_z_ = 0.0;
  JointTrajectory upper_{};
  double upper_time_ = 0.0;
  dcm::DcmTracker tracker_{};
  ComOffsetIntegrator com_offset_{};
  Eigen::Matrix3d R_pelvis_ = Eigen::Matrix3d::Identity();
  bool started_ = false;
  StandReferences last_{};
};

}  // namespace wbc::behaviour
