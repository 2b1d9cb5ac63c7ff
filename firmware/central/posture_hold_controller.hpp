#pragma once
// INTERIM CONTROLLER, not the whole-body controller: it makes a robot stand
// until the whole-body QP controller (control/wbc/) is plugged into the
// RobotController seam. Per joint an impedance command (joint PD about a
// posture, the SEA force loop on the board closes the torque) plus a
// feed-forward torque that holds the robot up in double support:
//
//   tau_ff = [ g(q) - J_L^T f_L - J_R^T f_R ]_joints
//
// g(q) the generated model's gravity torques (GravityTorques, rnea.hpp) at
// the measured joint positions with the base upright at the origin (no base
// estimate needed), J_L, J_R the sole Jacobians (FrameJacobian), and f_L, f_R
// pure vertical forces that split the robot's weight m g between the feet
// (support_fraction_left): the joint rows of the static equilibrium
// g = S^T tau + J_c^T f. It does not balance: no CoM or CoP feedback beyond
// what the stiff ankles give; a push it survives is one the posture's
// stiffness absorbs.
//
// Joints the fault monitor marks (stale, sensor fault, stuck encoder) or
// that sent no valid state are commanded damping. No allocation in Compute
// (the model workspace is allocated at construction).
#include <array>
#include <memory>
#include <vector>

#include "codegen/fixed/model_data.hpp"
#include "firmware/central/central_cycle.hpp"
#include "firmware/central/robot_controller.hpp"

namespace wbc::central {

template <class Model>
struct PostureHoldConfig {
  std::array<double, Model::kNumJoints> posture_rad{};  ///< model joint order
  std::array<float, Model::kNumJoints> stiffness_Nm_per_rad{};
  std::array<float, Model::kNumJoints> damping_Nms_per_rad{};
  double support_fraction_left = 0.5;
  bool gravity_feedforward = true;
  float damping_on_fault_Nms_per_rad = 5.0f;
};

template <class Model>
class PostureHoldController final : public RobotController {
 public:
  /// can_index[k]: the flat CAN index (CentralCycle::JointIndex) of model joint k, -1 = not on a bus.
  PostureHoldController(const PostureHoldConfig<Model>& config, const std::array<int, Model::kNumJoints>& can_index);
  ~PostureHoldController() override;
  void Compute(const RobotInput& input, std::vector<hal::JointCommand>& commands) override;
  /// The posture to hold from now on (a scenario's keyframes move it).
  void SetPosture(const std::array<double, Model::kNumJoints>& posture_rad) { config_.posture_rad = posture_rad; }
  void SetSupportFractionLeft(double fraction) { config_.support_fraction_left = fraction; }
  const PostureHoldConfig<Model>& Config() const { return config_; }
  /// Feed-forward torques of the last Compute (model order).
  const std::array<double, Model::kNumJoints>& FeedforwardTorques() const { return feedforward_; }

 private:
  PostureHoldConfig<Model> config_;
  std::array<int, Model::kNumJoints> can_index_;
  std::unique_ptr<model::Data<Model, double>> data_;
  int left_sole_ = -1, right_sole_ = -1;
  std::array<double, Model::kNumJoints> feedforward_{};
};

}  // namespace wbc::central
