// The interim posture-hold controller, instantiated for the default robot
// only here (the fixed-size model templates are slow to compile).
#include "firmware/central/posture_hold_controller.hpp"

#include <cmath>
#include <cstring>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "codegen/fixed/jacobian.hpp"
#include "codegen/fixed/rnea.hpp"

namespace wbc::central {

template <class Model>
PostureHoldController<Model>::PostureHoldController(const PostureHoldConfig<Model>& config,
                                                    const std::array<int, Model::kNumJoints>& can_index)
    : config_(config), can_index_(can_index), data_(std::make_unique<model::Data<Model, double>>()) {
  for (int f = 0; f < Model::kNumFrames; ++f) {
    if (std::strcmp(Model::kFrames[static_cast<size_t>(f)].name, "l_sole") == 0) left_sole_ = f;
    if (std::strcmp(Model::kFrames[static_cast<size_t>(f)].name, "r_sole") == 0) right_sole_ = f;
  }
}

template <class Model>
PostureHoldController<Model>::~PostureHoldController() = default;

template <class Model>
void PostureHoldController<Model>::Compute(const RobotInput& input, std::vector<hal::JointCommand>& commands) {
  const std::vector<JointSnapshot>& joints = *input.joints;
  model::ConfigVector<Model, double> q = model::ConfigVector<Model, double>::Zero();
  constexpr int kBq = Model::kFloatingBase ? 7 : 0;
  constexpr int kBv = Model::kFloatingBase ? 6 : 0;
  if constexpr (Model::kFloatingBase) q[6] = 1.0;  // upright: quaternion (0, 0, 0, 1)
  for (int k = 0; k < Model::kNumJoints; ++k) {
    const int c = can_index_[static_cast<size_t>(k)];
    const bool have = c >= 0 && joints[static_cast<size_t>(c)].ever_received;
    q[kBq + k] = have ? static_cast<double>(joints[static_cast<size_t>(c)].state.position_rad)
                      : config_.posture_rad[static_cast<size_t>(k)];
  }
  feedforward_.fill(0.0);
  if (config_.gravity_feedforward) {
    model::TangentVector<Model, double> g;
    model::GravityTorques(*data_, q, g);
    model::TangentVector<Model, double> tau = g;
    if (Model::kFloatingBase && left_sole_ >= 0 && right_sole_ >= 0) {
      model::ForwardKinematics(*data_, q);
      model::JacobianMatrix<Model, double> J;
      const double weight = Model::kTotalMass * 9.81;
      const double fraction[2] = {config_.support_fraction_left, 1.0 - config_.support_fraction_left};
      const int sole[2] = {left_sole_, right_sole_};
      for (int s = 0; s < 2; ++s) {
        model::FrameJacobian(*data_, sole[s], J);
        // J^T f with f = (0, 0, fraction m g, 0, 0, 0): the third row.
        tau -= J.row(2).transpose() * (fraction[s] * weight);
      }
    }
    for (int k = 0; k < Model::kNumJoints; ++k) feedforward_[static_cast<size_t>(k)] = tau[kBv + k];
  }
  for (int k = 0; k < Model::kNumJoints; ++k) {
    const int c = can_index_[static_cast<size_t>(k)];
    if (c < 0) continue;
    hal::JointCommand& out = commands[static_cast<size_t>(c)];
    out = hal::JointCommand{};
    const uint8_t health = input.joint_health != nullptr ? (*input.joint_health)[static_cast<size_t>(c)] : 0;
    if (!joints[static_cast<size_t>(c)].fresh || health != kJointHealthy) {
      out.mode = hal::JointMode::kDamping;
      out.damping_Nms_per_rad = config_.damping_on_fault_Nms_per_rad;
      continue;
    }
    out.mode = hal::JointMode::kImpedance;
    out.position_rad = static_cast<float>(config_.posture_rad[static_cast<size_t>(k)]);
    out.stiffness_Nm_per_rad = config_.stiffness_Nm_per_rad[static_cast<size_t>(k)];
    out.damping_Nms_per_rad = config_.damping_Nms_per_rad[static_cast<size_t>(k)];
    out.feedforward_torque_Nm = static_cast<float>(feedforward_[static_cast<size_t>(k)]);
  }
}

template class PostureHoldController<robots::default_robot::Model>;

}  // namespace wbc::central
