// Identities the generic algorithms must satisfy on every shared robot, on
// random states: M symmetric positive definite; M' - 2C skew-symmetric;
// Jacobians, J'v and A'v equal finite differences; A v equals the summed body
// momenta about the CoM; RNEA(q, v, M^-1 (tau - h)) = tau.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "codegen/generic/centroidal.hpp"
#include "codegen/generic/crba.hpp"
#include "codegen/generic/jacobian.hpp"
#include "codegen/generic/rnea.hpp"
#include "codegen/test/robot_corpus.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::codegen::generic {
namespace {

constexpr int kStates = wbc::testing::CasesForThisBuild(5, 2, 2);

using testing::Record;
using testing::Rel;

class Identities : public ::testing::TestWithParam<std::string> {};

TEST_P(Identities, HoldOnRandomStates) {
  const RobotModel model = BuildRobotModel(ParseUrdfFile(GetParam()), nullptr);
  const std::string robot = model.name;
  std::mt19937 rng(7);
  const double h = 1e-6;
  for (int trial = 0; trial < kStates; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(model, rng);
    const Eigen::VectorXd v = RandomVelocity(model, rng);
    const Eigen::VectorXd tau = RandomVelocity(model, rng) * 10.0;
    const Eigen::MatrixXd M = MassMatrix(model, q);
    const Eigen::VectorXd hq = NonlinearEffects(model, q, v);

    // M symmetric positive definite.
    Record(robot, "M symmetric", Rel(M, M.transpose()));
    EXPECT_LT(Rel(M, M.transpose()), 1e-12);
    const double min_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff();
    EXPECT_GT(min_eig, 0.0) << robot;

    // RNEA(q, v, M^-1 (tau - h)) = tau.
    const Eigen::VectorXd a = M.llt().solve(tau - hq);
    const double e_inv = Rel(InverseDynamics(model, q, v, a), tau);
    Record(robot, "RNEA(M^-1(tau-h)) = tau", e_inv);
    EXPECT_LT(e_inv, 1e-9) << robot;

    // M a = RNEA(q, v, a) - h.
    const double e_m = Rel(M * a, InverseDynamics(model, q, v, a) - hq);
    EXPECT_LT(e_m, 1e-9);

    // Floating base, in quasi-velocities: the energy form v^T (M' - 2C) v = 0
    // with C v = h - g (the matrix form is checked on the fixed-base tree below).
    const Eigen::VectorXd qp = Integrate(model, q, v, h), qm = Integrate(model, q, v, -h);
    const Eigen::MatrixXd Mdot = (MassMatrix(model, qp) - MassMatrix(model, qm)) / (2 * h);
    const Eigen::VectorXd Cv = hq - GravityTorques(model, q);
    const double e_skew = std::abs(v.dot(Mdot * v - 2.0 * Cv)) / std::max(1.0, std::abs(v.dot(Mdot * v)));
    Record(robot, "v'(M'-2C)v = 0", e_skew);
    EXPECT_LT(e_skew, 1e-5) << robot;

    // Jacobians and J'v against finite differences, on a few frames.
    const int nf = static_cast<int>(model.frames.size());
    for (int f : {0, nf / 3, nf - 1}) {
      const Eigen::MatrixXd J = FrameJacobian(model, q, f);
      const Vector6d Vf = FrameVelocity(model, q, v, f);
      const Pose Xp = FramePose(model, ForwardKinematics(model, qp), f);
      const Pose Xm = FramePose(model, ForwardKinematics(model, qm), f);
      Vector6d fd;
      fd.head<3>() = (Xp.p - Xm.p) / (2 * h);
      const Eigen::Matrix3d dR = (Xp.R - Xm.R) / (2 * h) * FramePose(model, ForwardKinematics(model, q), f).R.transpose();
      fd.tail<3>() << dR(2, 1), dR(0, 2), dR(1, 0);
      const double e_j = Rel(J * v, fd);
      Record(robot, "J v = d/dt pose (FD)", e_j);
      EXPECT_LT(e_j, 1e-6) << robot << " frame " << model.frames[static_cast<size_t>(f)].name;
      EXPECT_LT(Rel(J * v, Vf), 1e-12);
      const Eigen::VectorXd Jdv = (FrameJacobian(model, qp, f) - FrameJacobian(model, qm, f)) / (2 * h) * v;
      const double e_jd = Rel(FrameAccelerationBias(model, q, v, f), Jdv);
      Record(robot, "J'v (FD)", e_jd);
      EXPECT_LT(e_jd, 1e-5) << robot;
    }

    // Centroidal: A v = sum of body momenta; A'v = FD; CoM Jacobian = FD.
    const Eigen::MatrixXd A = CentroidalMomentumMatrix(model, q);
    const double e_a = Rel(A * v, CentroidalMomentum(model, q, v));
    Record(robot, "A v = sum of momenta", e_a);
    EXPECT_LT(e_a, 1e-12);
    const Eigen::VectorXd Adv = (CentroidalMomentumMatrix(model, qp) - CentroidalMomentumMatrix(model, qm)) / (2 * h) * v;
    const double e_ad = Rel(CentroidalMomentumBias(model, q, v), Adv);
    Record(robot, "A'v (FD)", e_ad);
    EXPECT_LT(e_ad, 1e-5) << robot;
    const Eigen::VectorXd dc = (CenterOfMass(model, qp) - CenterOfMass(model, qm)) / (2 * h);
    const double e_c = Rel(CenterOfMassJacobian(model, q) * v, dc);
    Record(robot, "J_com v (FD)", e_c);
    EXPECT_LT(e_c, 1e-6);
    EXPECT_LT(Rel(A.topRows<3>() / model.total_mass(), CenterOfMassJacobian(model, q)), 1e-12);
  }
}

// M' - 2C skew-symmetric as matrices, on the robot's fixed-base tree (there
// v = q_dot and C has the Christoffel form C_ij = sum_k c_ijk v_k with
// c_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) / 2, from central
// differences of M), and C v = h - g.
TEST_P(Identities, MdotMinusTwoCIsSkewOnTheFixedBaseTree) {
  RobotModel model = BuildRobotModel(ParseUrdfFile(GetParam()), nullptr);
  model.floating_base = false;
  const int n = model.nv();
  std::mt19937 rng(9);
  const Eigen::VectorXd q = RandomConfiguration(model, rng);
  const Eigen::VectorXd v = RandomVelocity(model, rng);
  const double h = 1e-6;
  std::vector<Eigen::MatrixXd> dM(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp(k) += h;
    qm(k) -= h;
    dM[static_cast<size_t>(k)] = (MassMatrix(model, qp) - MassMatrix(model, qm)) / (2 * h);
  }
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n), Mdot = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) Mdot += dM[static_cast<size_t>(k)] * v(k);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        C(i, j) += 0.5 * (dM[static_cast<size_t>(k)](i, j) + dM[static_cast<size_t>(j)](i, k) -
                          dM[static_cast<size_t>(i)](j, k)) * v(k);
  const Eigen::MatrixXd S = Mdot - 2.0 * C;
  const double e_skew = (S + S.transpose()).norm() / std::max(1.0, Mdot.norm());
  Record(model.name, "M'-2C skew (fixed base, matrix)", e_skew);
  EXPECT_LT(e_skew, 1e-6);
  const double e_cv = Rel(C * v, NonlinearEffects(model, q, v) - GravityTorques(model, q));
  Record(model.name, "C v = h - g (fixed base)", e_cv);
  EXPECT_LT(e_cv, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(SharedRobots, Identities,
                         ::testing::ValuesIn(testing::RobotUrdfs(WBC_SOURCE_DIR, WBC_SHARED_ROBOTS_DIR)),
                         testing::UrdfTestName);

const auto* const kReport = testing::RegisterWorstErrorReport("worst");

}  // namespace
}  // namespace wbc::codegen::generic
