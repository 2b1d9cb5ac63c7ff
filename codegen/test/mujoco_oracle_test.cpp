// The generic model (and through codegen_generated_*_test the generated one)
// against MuJoCo, an independent implementation, on every shared robot and
// the default robot: total mass, CoM, body poses, M(q), gravity, Coriolis
// and RNEA torques to 1e-6 relative on random states.
//
// MuJoCo reads the same URDF, stripped of visuals, meshes and foreign
// elements, with a massless root link and a floating joint added (a free
// joint in MuJoCo), static bodies fused, inertia taken from <inertial> only.
// MuJoCo knows no mimic joints, so the comparison runs on the expanded tree
// (every moving body its own coordinate). Velocity conventions differ
// (codegen/CONVENTIONS.md, "MuJoCo"): v_mj = T v with T = diag(R_WB, 1, 1).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "codegen/generic/centroidal.hpp"
#include "codegen/generic/crba.hpp"
#include "codegen/generic/rnea.hpp"
#include "codegen/test/mujoco_urdf.hpp"
#include "codegen/test/robot_corpus.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::codegen {
namespace {

constexpr int kStates = wbc::testing::CasesForThisBuild(6, 2, 6);

using testing::Record;
using testing::Rel;
const auto* const kReport = testing::RegisterWorstErrorReport("worst vs MuJoCo");

class AgainstMujoco : public ::testing::TestWithParam<std::string> {};

TEST_P(AgainstMujoco, AgreesOnRandomStates) {
  RobotModel model = BuildRobotModel(ParseUrdfFile(GetParam()), nullptr);
  // MuJoCo has no mimic joints: compare on the expanded tree.
  model.joint_bodies.clear();
  for (int b = 1; b < model.num_bodies(); ++b) {
    Body& body = model.bodies[static_cast<size_t>(b)];
    body.is_mimic = false;
    body.multiplier = 1.0;
    body.offset = 0.0;
    body.joint_index = model.num_joints();
    model.joint_bodies.push_back(b);
  }
  const std::string robot = model.name;
  const auto mj = LoadMujoco(UrdfForMujoco(GetParam(), model.bodies[0].name));
  ASSERT_TRUE(mj);
  const mjModel* m = mj->m;
  mjData* d = mj->d;
  ASSERT_EQ(m->nv, model.nv()) << robot;
  ASSERT_EQ(m->nq, model.nq()) << robot;
  // Our velocity index -> MuJoCo dof; our joints -> MuJoCo qpos address.
  std::vector<int> dof(static_cast<size_t>(model.nv())), qadr(static_cast<size_t>(model.num_joints()));
  for (int k = 0; k < 6; ++k) dof[static_cast<size_t>(k)] = k;
  for (int j = 0; j < model.num_joints(); ++j) {
    const Body& b = model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(j)])];
    const int id = mj_name2id(m, mjOBJ_JOINT, b.joint_name.c_str());
    ASSERT_GE(id, 0) << b.joint_name;
    dof[static_cast<size_t>(6 + j)] = m->jnt_dofadr[id];
    qadr[static_cast<size_t>(j)] = m->jnt_qposadr[id];
  }
  Record(robot, "total mass", std::abs(mj_getTotalmass(m) - model.total_mass()) / model.total_mass());
  EXPECT_NEAR(mj_getTotalmass(m), model.total_mass(), 1e-9 * model.total_mass());

  std::mt19937 rng(5);
  for (int trial = 0; trial < kStates; ++trial) {
    const Eigen::VectorXd q = generic::RandomConfiguration(model, rng);
    Eigen::VectorXd v = generic::RandomVelocity(model, rng);
    const Eigen::VectorXd a = generic::RandomVelocity(model, rng);
    // Every other state has zero base angular velocity (h then needs no
    // T-dot correction at all).
    if (trial % 2 == 0) v.segment<3>(3).setZero();
    const Pose X_WB = generic::BasePose(model, q);
    for (int k = 0; k < 3; ++k) d->qpos[k] = q(k);
    d->qpos[3] = q(6);
    d->qpos[4] = q(3);
    d->qpos[5] = q(4);
    d->qpos[6] = q(5);
    for (int j = 0; j < model.num_joints(); ++j) d->qpos[qadr[static_cast<size_t>(j)]] = q(7 + j);
    // T and T-dot v in MuJoCo's dof order.
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(model.nv(), model.nv());
    for (int i = 0; i < model.nv(); ++i) T(dof[static_cast<size_t>(i)], i) = 1.0;
    T.block<3, 3>(0, 0) = X_WB.R;
    Eigen::VectorXd Tdot_v = Eigen::VectorXd::Zero(model.nv());
    Tdot_v.head<3>() = X_WB.R * v.segment<3>(3).cross(v.head<3>());
    const Eigen::VectorXd v_mj = T * v;
    const Eigen::VectorXd a_mj = T * a + Tdot_v;
    for (int i = 0; i < model.nv(); ++i) {
      d->qvel[i] = v_mj(i);
      d->qacc[i] = a_mj(i);
    }
    mj_forward(m, d);
    Eigen::MatrixXd M_mj(model.nv(), model.nv());
    mj_fullM(m, M_mj.data(), d->qM);  // symmetric: row/column order irrelevant
    Eigen::Map<const Eigen::VectorXd> bias(d->qfrc_bias, model.nv());
    const Eigen::MatrixXd M = generic::MassMatrix(model, q);
    const double e_m = Rel(M, T.transpose() * M_mj * T);
    Record(robot, "M", e_m);
    EXPECT_LT(e_m, 1e-6) << robot;
    const Eigen::VectorXd h = generic::NonlinearEffects(model, q, v);
    const double e_h = Rel(h, T.transpose() * (bias + M_mj * Tdot_v));
    Record(robot, "h (gravity + Coriolis)", e_h);
    EXPECT_LT(e_h, 1e-6) << robot;
    // Gravity alone: MuJoCo at zero velocity.
    for (int i = 0; i < model.nv(); ++i) d->qvel[i] = 0.0;
    mj_forward(m, d);
    const double e_g = Rel(generic::GravityTorques(model, q), T.transpose() * bias);
    Record(robot, "gravity", e_g);
    EXPECT_LT(e_g, 1e-6) << robot;
    const Eigen::VectorXd c_mj = T.transpose() * (bias);  // keep d at v = 0 below
    (void)c_mj;
    // RNEA with acceleration.
    for (int i = 0; i < model.nv(); ++i) {
      d->qvel[i] = v_mj(i);
      d->qacc[i] = a_mj(i);
    }
    mj_forward(m, d);
    for (int i = 0; i < model.nv(); ++i) d->qacc[i] = a_mj(i);  // mj_forward overwrote it
    Eigen::VectorXd tau_mj(model.nv());
    mj_rne(m, d, 1, tau_mj.data());
    const double e_tau = Rel(generic::InverseDynamics(model, q, v, a), T.transpose() * tau_mj);
    Record(robot, "RNEA", e_tau);
    EXPECT_LT(e_tau, 1e-6) << robot;
    // CoM and body poses.
    const Eigen::Vector3d com_mj(d->subtree_com[3 * 1 + 0], d->subtree_com[3 * 1 + 1], d->subtree_com[3 * 1 + 2]);
    const double e_c = Rel(generic::CenterOfMass(model, q), com_mj);
    Record(robot, "CoM", e_c);
    EXPECT_LT(e_c, 1e-6) << robot;
    const generic::TreeState s = generic::ForwardKinematics(model, q);
    double e_pose = 0.0;
    for (int b = 0; b < model.num_bodies(); ++b) {
      const int id = mj_name2id(m, mjOBJ_BODY, model.bodies[static_cast<size_t>(b)].name.c_str());
      ASSERT_GE(id, 0) << model.bodies[static_cast<size_t>(b)].name;
      const Eigen::Map<const Eigen::Vector3d> p(d->xpos + 3 * id);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * id);
      e_pose = std::max({e_pose, Rel(s.X_WB[static_cast<size_t>(b)].p, p), Rel(s.X_WB[static_cast<size_t>(b)].R, R)});
    }
    Record(robot, "body poses", e_pose);
    EXPECT_LT(e_pose, 1e-6) << robot;
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, AgainstMujoco,
                         ::testing::ValuesIn(testing::RobotUrdfs(WBC_SOURCE_DIR, WBC_SHARED_ROBOTS_DIR)),
                         testing::UrdfTestName);

}  // namespace
}  // namespace wbc::codegen
