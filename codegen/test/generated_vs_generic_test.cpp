// A generated model (WBC_ROBOT_HEADER, generated at build time from
// WBC_ROBOT_URDF) against the generic implementation built from the same
// URDF at run time: every quantity equal to 1e-10 relative on random states,
// no heap use in the generated algorithms, and the float variant close.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "codegen/fixed/centroidal.hpp"
#include "codegen/fixed/crba.hpp"
#include "codegen/fixed/jacobian.hpp"
#include "codegen/fixed/rnea.hpp"
#include "codegen/generic/centroidal.hpp"
#include "codegen/generic/crba.hpp"
#include "codegen/generic/jacobian.hpp"
#include "codegen/generic/rnea.hpp"
#include "codegen/test/robot_corpus.hpp"
#include "tests/harness/allocation_counter.hpp"
#include "tests/harness/test_scale.hpp"
#include WBC_ROBOT_HEADER

// One suite name per robot, so the discovered ctest names do not collide.
#define WBC_CAT2(a, b) a##b
#define WBC_CAT(a, b) WBC_CAT2(a, b)
#define WBC_SUITE WBC_CAT(GeneratedModel_, WBC_ROBOT_NAMESPACE)

namespace {

namespace gen = wbc::model;
namespace generic = wbc::codegen::generic;
using Model = wbc::robots::WBC_ROBOT_NAMESPACE::Model;
using Config = gen::ConfigVector<Model, double>;
using Tangent = gen::TangentVector<Model, double>;

constexpr int kStates = wbc::testing::CasesForThisBuild(20, 3, 3);

using wbc::codegen::testing::Rel;

wbc::codegen::RobotModel LoadGeneric() {
  const std::string config_path = WBC_ROBOT_CONFIG;
  wbc::codegen::RobotConfig config;
  if (!config_path.empty()) config = wbc::codegen::ParseRobotConfigFile(config_path);
  return wbc::codegen::BuildRobotModel(wbc::codegen::ParseUrdfFile(WBC_ROBOT_URDF),
                                       config_path.empty() ? nullptr : &config);
}

struct Worst {
  std::map<std::string, double> e;
  void operator()(const std::string& what, double x) { e[what] = std::max(e[what], x); }
  ~Worst() {
    for (const auto& [k, v] : e) std::printf("worst %s %-28s %.3e\n", Model::kRobotName, k.c_str(), v);
  }
};

TEST(WBC_SUITE, DimensionsMatchTheGenericModel) {
  const auto model = LoadGeneric();
  EXPECT_EQ(Model::kNq, model.nq());
  EXPECT_EQ(Model::kNv, model.nv());
  EXPECT_EQ(Model::kNumBodies, model.num_bodies());
  EXPECT_EQ(Model::kNumFrames, static_cast<int>(model.frames.size()));
  EXPECT_NEAR(Model::kTotalMass, model.total_mass(), 1e-12 * model.total_mass());
  EXPECT_NEAR(gen::TotalMass<Model>(), model.total_mass(), 1e-12 * model.total_mass());
}

TEST(WBC_SUITE, EqualsGenericOnRandomStates) {
  const auto model = LoadGeneric();
  static gen::Data<Model, double> d;
  static gen::MassMatrixType<Model, double> M;
  static gen::JacobianMatrix<Model, double> J, A;
  Worst worst;
  std::mt19937 rng(11);
  for (int trial = 0; trial < kStates; ++trial) {
    const Config q = generic::RandomConfiguration(model, rng);
    const Tangent v = generic::RandomVelocity(model, rng);
    const Tangent a = generic::RandomVelocity(model, rng);
    Tangent tau, h, g;
    Eigen::Vector3d com;
    gen::Vector6<double> frame_v, frame_bias;
    std::size_t allocations = 0;
    {
      wbc::testing::AllocationCounter counter;
      gen::InverseDynamics(d, q, v, a, tau);
      gen::NonlinearEffects(d, q, v, h);
      gen::GravityTorques(d, q, g);
      gen::MassMatrix(d, q, M);
      gen::CentroidalMomentumMatrix(d, q, A, com);
      allocations = counter.Count();
    }
    EXPECT_EQ(allocations, 0u);
    const double e_tau = Rel(tau, generic::InverseDynamics(model, q, v, a));
    const double e_h = Rel(h, generic::NonlinearEffects(model, q, v));
    const double e_g = Rel(g, generic::GravityTorques(model, q));
    const double e_m = Rel(M, generic::MassMatrix(model, q));
    const double e_a = Rel(A, generic::CentroidalMomentumMatrix(model, q));
    const double e_c = Rel(com, generic::CenterOfMass(model, q));
    const double e_ab = Rel(gen::CentroidalMomentumBias(d, q, v), generic::CentroidalMomentumBias(model, q, v));
    Eigen::Matrix<double, 3, Model::kNv> J_com;
    gen::CenterOfMassJacobian(d, q, J_com, com);
    const double e_jc = Rel(J_com, generic::CenterOfMassJacobian(model, q));
    worst("RNEA", e_tau);
    worst("h", e_h);
    worst("gravity", e_g);
    worst("M", e_m);
    worst("A (CMM)", e_a);
    worst("CoM", e_c);
    worst("A'v", e_ab);
    worst("CoM Jacobian", e_jc);
    EXPECT_LT(e_tau, 1e-10);
    EXPECT_LT(e_h, 1e-10);
    EXPECT_LT(e_g, 1e-10);
    EXPECT_LT(e_m, 1e-10);
    EXPECT_LT(e_a, 1e-10);
    EXPECT_LT(e_c, 1e-10);
    EXPECT_LT(e_ab, 1e-10);
    EXPECT_LT(e_jc, 1e-10);
    gen::ForwardKinematics(d, q);
    const generic::TreeState s = generic::ForwardKinematics(model, q);
    double e_pose = 0.0;
    for (int i = 0; i < Model::kNumBodies; ++i) {
      e_pose = std::max(e_pose, Rel(d.p_WB[static_cast<size_t>(i)], s.X_WB[static_cast<size_t>(i)].p));
      e_pose = std::max(e_pose, Rel(d.R_WB[static_cast<size_t>(i)], s.X_WB[static_cast<size_t>(i)].R));
    }
    worst("body poses", e_pose);
    EXPECT_LT(e_pose, 1e-10);
    for (int f = 0; f < Model::kNumFrames; ++f) {
      gen::ForwardKinematics(d, q);
      Eigen::Matrix3d R;
      Eigen::Vector3d p;
      gen::FramePose(d, f, R, p);
      const wbc::codegen::Pose X = generic::FramePose(model, s, f);
      const double e_fp = std::max(Rel(p, X.p), Rel(R, X.R));
      gen::FrameJacobian(d, f, J);
      const double e_j = Rel(J, generic::FrameJacobian(model, q, f));
      gen::FrameVelocityAndBias(d, q, v, f, frame_v, frame_bias);
      const double e_fv = Rel(frame_v, generic::FrameVelocity(model, q, v, f));
      const double e_fb = Rel(frame_bias, generic::FrameAccelerationBias(model, q, v, f));
      worst("frame poses", e_fp);
      worst("frame Jacobians", e_j);
      worst("frame velocities", e_fv);
      worst("frame J'v", e_fb);
      EXPECT_LT(e_fp, 1e-10);
      EXPECT_LT(e_j, 1e-10) << Model::kFrames[static_cast<size_t>(f)].name;
      EXPECT_LT(e_fv, 1e-10);
      EXPECT_LT(e_fb, 1e-10);
    }
  }
}

// The float instantiation (the joint boards') stays close to double.
TEST(WBC_SUITE, FloatVariantTracksDouble) {
  const auto model = LoadGeneric();
  static gen::Data<Model, float> df;
  static gen::Data<Model, double> d;
  std::mt19937 rng(3);
  const Config q = generic::RandomConfiguration(model, rng);
  gen::TangentVector<Model, float> gf;
  Tangent g;
  gen::GravityTorques(df, q.cast<float>().eval(), gf);
  gen::GravityTorques(d, q, g);
  EXPECT_LT(Rel(gf.cast<double>(), g), 1e-4);
  gen::MassMatrixType<Model, float>* Mf = new gen::MassMatrixType<Model, float>;
  gen::MassMatrix(df, q.cast<float>().eval(), *Mf);
  EXPECT_LT(Rel(Mf->cast<double>(), generic::MassMatrix(model, q)), 1e-4);
  delete Mf;
}

}  // namespace
