// The ODE robot against the generated model it shares its description with
// (boards/default_robot: URDF + robot.yaml through the codegen front end):
//  - free fall: every body accelerates at g, the joints do not move, as the
//    generated M(q) qdd = -h(q, 0) predicts;
//  - a passive swing with the base welded: all 30 joints released from a bent
//    posture follow the generated forward dynamics (RK4 on M, h) over 0.2 s;
//  - the contact ERP/CFM mapping and a static stance carrying the weight.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <utility>
#include <cstdio>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "codegen/fixed/crba.hpp"
#include "codegen/fixed/rnea.hpp"
#include "codegen/model/robot_config.hpp"
#include "codegen/model/urdf.hpp"
#include "host_sim/world/ode_world.hpp"

namespace wbc::sim {
namespace {

using Model = robots::default_robot::Model;

const codegen::RobotModel& DefaultRobot() {
  static const codegen::RobotModel model = [] {
    const std::string dir = std::string(WBC_SOURCE_DIR) + "/boards/default_robot/";
    const codegen::UrdfRobot urdf = codegen::ParseUrdfFile(dir + "default_robot.urdf");
    const codegen::RobotConfig config = codegen::ParseRobotConfigFile(dir + "robot.yaml");
    return codegen::BuildRobotModel(urdf, &config);
  }();
  return model;
}

/// A posture away from every limit, joints bent so gravity swings them.
Eigen::VectorXd BentPosture() {
  Eigen::VectorXd q(Model::kNumJoints);
  for (int k = 0; k < Model::kNumJoints; ++k) {
    const auto& j = Model::kJoints[static_cast<size_t>(k)];
    // 30 % .. 70 % of the range, varied per joint.
    q[k] = j.lower + (0.3 + 0.4 * std::fmod(0.37 * (k + 1), 1.0)) * (j.upper - j.lower);
  }
  return q;
}

WorldOptions InAir(bool fixed_base) {
  WorldOptions o;
  o.time_step_s = 1e-4;
  o.fixed_base = fixed_base;
  o.lump_rigid_rotor_inertia = false;  // the generated M(q) has no rotor inertia
  o.joint_limits = false;
  o.limb_collisions = false;
  return o;
}

TEST(SimWorld, ModelAndOdeAgreeOnMass) {
  const codegen::RobotModel& model = DefaultRobot();
  OdeWorld world(model, InAir(false), BentPosture(), Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 3));
  EXPECT_NEAR(world.TotalMass(), Model::kTotalMass, 1e-9);
  // Joint positions read back as built, and the model's state layout.
  Eigen::VectorXd q, v;
  world.GetState(q, v);
  ASSERT_EQ(q.size(), Model::kNq);
  ASSERT_EQ(v.size(), Model::kNv);
  EXPECT_NEAR((q.tail(Model::kNumJoints) - BentPosture()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(q[2], 3.0, 1e-12);
}

TEST(SimWorld, FreeFallMatchesGeneratedDynamics) {
  const codegen::RobotModel& model = DefaultRobot();
  const Eigen::VectorXd q0 = BentPosture();
  OdeWorld world(model, InAir(false), q0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 3));
  // The generated model's prediction at rest: qdd = -M^-1 g(q).
  static model::Data<Model, double> d;
  model::ConfigVector<Model, double> q;
  q.setZero();
  q[2] = 3.0;
  q[6] = 1.0;
  q.tail<Model::kNumJoints>() = q0;
  model::MassMatrixType<Model, double> M;
  model::TangentVector<Model, double> g;
  model::MassMatrix(d, q, M);
  model::GravityTorques(d, q, g);
  const model::TangentVector<Model, double> qdd = M.ldlt().solve(-g);
  EXPECT_NEAR(qdd.tail<Model::kNumJoints>().norm(), 0.0, 1e-9);  // joints: nothing to do in free fall
  EXPECT_NEAR(qdd[2], -9.81, 1e-9);                               // base: g (base frame = world here)

  const Eigen::Vector3d com0 = world.CenterOfMass();
  const int steps = 3000;  // 0.3 s
  for (int i = 0; i < steps; ++i) world.Step();
  const double t = steps * 1e-4;
  const Eigen::Vector3d com = world.CenterOfMass();
  // Semi-implicit Euler: z(n h) = z0 - g h^2 n (n + 1) / 2, exactly.
  EXPECT_NEAR(com.z() - com0.z(), -9.81 * 1e-8 * steps * (steps + 1) / 2.0, 1e-9);
  EXPECT_NEAR(com.x() - com0.x(), 0.0, 1e-9);
  EXPECT_NEAR(world.CenterOfMassVelocity().z(), -9.81 * t, 1e-9);
  for (int k = 0; k < Model::kNumJoints; ++k) {
    EXPECT_NEAR(world.JointPosition(k), q0[k], 1e-6) << k;
  }
}

TEST(SimWorld, PassiveSwingWithWeldedBaseMatchesGeneratedDynamics) {
  const codegen::RobotModel& model = DefaultRobot();
  const Eigen::VectorXd q0 = BentPosture();
  OdeWorld world(model, InAir(true), q0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 3));
  // Reference: the generated model with the base held (the joint block of
  // M qdd = -h), RK4 at the same step.
  static model::Data<Model, double> d;
  constexpr int n = Model::kNumJoints;
  using VecJ = Eigen::Matrix<double, n, 1>;
  auto accel = [&](const VecJ& qj, const VecJ& vj) {
    model::ConfigVector<Model, double> q = model::ConfigVector<Model, double>::Zero();
    q[2] = 3.0;
    q[6] = 1.0;
    q.tail<n>() = qj;
    model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
    v.tail<n>() = vj;
    model::MassMatrixType<Model, double> M;
    model::TangentVector<Model, double> h;
    model::MassMatrix(d, q, M);
    model::NonlinearEffects(d, q, v, h);
    const Eigen::Matrix<double, n, n> Mjj = M.bottomRightCorner<n, n>();
    return VecJ(Mjj.ldlt().solve(-h.tail<n>()));
  };
  VecJ qj = q0, vj = VecJ::Zero();
  const double h = 1e-4;
  const int steps = 2000;  // 0.2 s
  double max_motion = 0.0, max_error = 0.0;
  int worst = -1;
  for (int i = 0; i < steps; ++i) {
    world.Step();
    const VecJ k1q = vj, k1v = accel(qj, vj);
    const VecJ k2q = vj + 0.5 * h * k1v, k2v = accel(qj + 0.5 * h * k1q, vj + 0.5 * h * k1v);
    const VecJ k3q = vj + 0.5 * h * k2v, k3v = accel(qj + 0.5 * h * k2q, vj + 0.5 * h * k2v);
    const VecJ k4q = vj + h * k3v, k4v = accel(qj + h * k3q, vj + h * k3v);
    qj += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    vj += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  for (int k = 0; k < n; ++k) {
    max_motion = std::max(max_motion, std::fabs(qj[k] - q0[k]));
    const double e = std::fabs(world.JointPosition(k) - qj[k]);
    if (e > max_error) {
      max_error = e;
      worst = k;
    }
  }
  std::printf("passive swing 0.2 s: largest joint motion %.4f rad, largest ODE - generated difference %.2e rad (%s)\n",
              max_motion, max_error, Model::kJoints[static_cast<size_t>(worst)].name);
  // The limbs really swing (tenths of a radian), and ODE follows the generated
  // dynamics to a small fraction of that (first-order integrator vs RK4).
  EXPECT_GT(max_motion, 0.1);
  EXPECT_LT(max_error, 0.005 * max_motion) << "worst joint " << worst << " " << Model::kJoints[static_cast<size_t>(worst)].name;
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(world.JointVelocity(k), vj[k], 0.05 * vj.cwiseAbs().maxCoeff() + 1e-3) << Model::kJoints[static_cast<size_t>(k)].name;
  }
}

TEST(SimWorld, ContactErpCfmIsTheImplicitSpringDamper) {
  double erp = 0, cfm = 0;
  ContactErpCfm(2e5, 2e3, 5e-4, erp, cfm);
  EXPECT_NEAR(erp, 100.0 / 2100.0, 1e-15);
  EXPECT_NEAR(cfm, 1.0 / 2100.0, 1e-15);
}

TEST(SimWorld, StandingRobotRestsOnItsFeet) {
  // Base welded just above the stance height: the ground carries nothing;
  // released (floating) with welded-at-rest joints impossible in ODE, so the
  // check is the contact geometry: soles at z = 0 give 4 corner contacts each.
  const codegen::RobotModel& model = DefaultRobot();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(Model::kNumJoints);
  WorldOptions o;
  o.time_step_s = 5e-4;
  o.fixed_base = true;
  const double z = BaseHeightForSoles(model, q0, 0.0) - 0.0005;  // 0.5 mm into the ground
  OdeWorld world(model, o, q0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, z));
  world.Step();
  const int l = model.FindFrame("l_sole"), r = model.FindFrame("r_sole");
  const FootContact left = world.FootWrench(l), right = world.FootWrench(r);
  EXPECT_EQ(left.contacts, 4);
  EXPECT_EQ(right.contacts, 4);
  EXPECT_GT(left.force_W.z(), 0.0);  // pushes the foot up, out of the ground
  EXPECT_GT(right.force_W.z(), 0.0);
  EXPECT_NEAR(left.torque_W.z(), 0.0, 1e-6);
  EXPECT_EQ(world.NonFootContacts(), 0);
}

/// Contact points of each sole (left, right) after one step of a fixed-base
/// robot in its zero posture over `terrain`, its soles at height `ground`
/// + dz at x.
std::pair<int, int> SoleContactsOver(const TerrainSpec& terrain, double x, double ground, double dz) {
  const codegen::RobotModel& model = DefaultRobot();
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(Model::kNumJoints);
  WorldOptions o;
  o.time_step_s = 5e-4;
  o.fixed_base = true;
  o.terrain = terrain;
  OdeWorld world(model, o, q0, Eigen::Matrix3d::Identity(),
                 Eigen::Vector3d(x, 0, BaseHeightForSoles(model, q0, ground) + dz));
  world.Step();
  return {world.FootWrench(model.FindFrame("l_sole")).contacts, world.FootWrench(model.FindFrame("r_sole")).contacts};
}

TEST(SimWorld, StepsDownStartOnTheirPlateauAndDropToTheGround) {
  // step_height < 0: the robot starts step_count × |step_height| up; a sole
  // 0.5 mm into the plateau touches it, and beyond the last edge the ground
  // is at 0 (a sole there 0.5 mm into the ground touches, 1 mm above not).
  TerrainSpec t;
  t.kind = TerrainKind::kSteps;
  t.step_height_m = -0.01;
  t.step_count = 2;
  t.step_depth_m = 0.3;
  t.step_start_x_m = 0.4;
  EXPECT_NEAR(StartGroundHeight(t), 0.02, 1e-15);
  TerrainSpec up = t;
  up.step_height_m = 0.01;
  EXPECT_EQ(StartGroundHeight(up), 0.0);
  // At x = 0 on the plateau (0.02 m), at x = 0.55 on the middle step
  // (0.01 m), at x = 1.2 on the ground.
  for (const auto& [x, ground] : {std::pair{0.0, 0.02}, std::pair{0.55, 0.01}, std::pair{1.2, 0.0}}) {
    for (const double dz : {-0.0005, 0.001}) {
      EXPECT_EQ(SoleContactsOver(t, x, ground, dz).first, dz < 0.0 ? 4 : 0) << "x " << x << " dz " << dz;
    }
  }
}

TEST(SimWorld, ABoxIsSteppedOntoAndOffAgain) {
  // A 1 cm debris box from x = 0.4 to 0.7 m: soles 0.5 mm into its top touch
  // it at x = 0.55, before and after it the ground is at 0.
  TerrainSpec t;
  t.kind = TerrainKind::kBox;
  t.step_height_m = 0.01;
  t.step_depth_m = 0.3;
  t.step_start_x_m = 0.4;
  EXPECT_EQ(StartGroundHeight(t), 0.0);
  for (const auto& [x, ground] : {std::pair{0.0, 0.0}, std::pair{0.55, 0.01}, std::pair{1.0, 0.0}}) {
    for (const double dz : {-0.0005, 0.001}) {
      EXPECT_EQ(SoleContactsOver(t, x, ground, dz).first, dz < 0.0 ? 4 : 0) << "x " << x << " dz " << dz;
    }
  }
}

TEST(SimWorld, DownhillSlopeStartsOnItsPlateau) {
  // slope_deg < 0: the robot starts on a plateau ramp_length tan|slope| up;
  // soles 0.5 mm into it touch with 4 corners each, 1 mm above it nothing.
  TerrainSpec t;
  t.kind = TerrainKind::kSlope;
  t.slope_deg = -5.0;
  t.ramp_length_m = 1.0;
  t.step_start_x_m = 0.3;
  const double H = StartGroundHeight(t);
  EXPECT_NEAR(H, std::tan(5.0 * M_PI / 180.0), 1e-12);
  TerrainSpec up = t;
  up.slope_deg = 5.0;
  EXPECT_EQ(StartGroundHeight(up), 0.0);
  for (const double dz : {-0.0005, 0.001}) {
    const auto [left, right] = SoleContactsOver(t, 0.0, H, dz);
    EXPECT_EQ(left, dz < 0.0 ? 4 : 0) << dz;
    EXPECT_EQ(right, dz < 0.0 ? 4 : 0) << dz;
  }
}

}  // namespace
}  // namespace wbc::sim
