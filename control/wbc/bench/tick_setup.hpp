#pragma once
// The benchmark's problem: the default robot standing with 8 contact points
// (4 corners per foot), a hand reaching, the posture and CoM tasks; the full
// formulation with 3-D corner forces (Feng), the reduced one with friction
// pyramids (Hopkins).
#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/default_robot_controller.hpp"
#include "control/wbc/test/standing_setup.hpp"

namespace wbc::whole_body::bench {

using Model = wbc::robots::default_robot::Model;
using Controller = WholeBodyController<Model, 2>;

inline ControllerConfig TickConfig(Formulation f, bool warm) {
  const auto lc = testing::CornersOf<Model>(Model::kContactPoints, Model::kFrame_l_sole);
  const auto rc = testing::CornersOf<Model>(Model::kContactPoints, Model::kFrame_r_sole);
  ControllerConfig cfg = testing::StandingConfig(
      Model::kFrame_l_sole, Model::kFrame_r_sole, lc, rc, Model::kFrame_torso, Model::kFrame_l_palm,
      Model::kFrame_r_palm, f == Formulation::kFull ? ContactModel::kPoints : ContactModel::kPyramid, f);
  cfg.tasks[5].enabled = true;  // r_hand
  cfg.tasks[9].enabled = true;  // torque change
  cfg.warm_start = warm;
  return cfg;
}

inline model::ConfigVector<Model, double> TickState() {
  return testing::StandingConfiguration<Model>(
      Model::kFrame_l_sole, Model::kFrame_r_sole,
      {{{2, -0.2}, {3, 0.4}, {4, -0.2}, {8, -0.2}, {9, 0.4}, {10, -0.2}, {19, -0.3}, {26, -0.3}}});
}

/// One tick with a slowly moving hand target (tick index i).
inline const Controller::Outputs& Tick(Controller& c, const model::ConfigVector<Model, double>& q, int i) {
  c.SetState(q, model::TangentVector<Model, double>::Zero());
  c.SetFrameReference(5, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.3 + 0.05 * std::sin(0.01 * i), -0.25, 0.9));
  return c.Solve();
}

}  // namespace wbc::whole_body::bench
