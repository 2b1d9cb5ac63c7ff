// One IK tick (Feng IV QP: two anchored soles, a hand pose task, CoM,
// posture, one Cartesian limit) and one estimator tick (Hopkins V, two feet
// in contact) on the default robot, beside the model's ForwardKinematics and
// one FrameJacobian as the reference (what any kinematic tick pays at least).
//   build/<preset>/bench/ik_estimation_bench
// Counters: qp_iterations (add/drop steps of the IK QP per tick).
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <memory>

#include "control/estimation/default_robot_estimator.hpp"
#include "control/ik/default_robot_ik.hpp"

namespace {

using Model = wbc::robots::default_robot::Model;
using Ik = wbc::ik::DefaultRobotIk;
using Estimator = wbc::estimation::DefaultRobotEstimator;

Ik::Config Standing() {
  Ik::Config q = Ik::Config::Zero();
  q(6) = 1.0;
  q(7 + 2) = q(7 + 8) = -0.3;
  q(7 + 3) = q(7 + 9) = 0.6;
  q(7 + 4) = q(7 + 10) = -0.3;
  q(7 + 19) = q(7 + 26) = -0.5;
  q(2) = 0.9;
  return q;
}

void BM_ReferenceForwardKinematicsAndOneJacobian(benchmark::State& state) {
  auto data = std::make_unique<wbc::model::Data<Model, double>>();
  wbc::model::JacobianMatrix<Model, double> J;
  Ik::Config q = Standing();
  for (auto _ : state) {
    q(7) += 1e-9;
    wbc::model::ForwardKinematics(*data, q);
    wbc::model::FrameJacobian(*data, Model::kFrame_r_palm, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_ReferenceForwardKinematicsAndOneJacobian);

void BM_IkTick(benchmark::State& state) {
  Ik::Options options;
  options.dt = 0.002;
  auto ik = std::make_unique<Ik>(options);
  ik->Initialize(Standing());
  const int l = ik->AddContact(Model::kFrame_l_sole, 100.0, 20.0, 0.5);
  const int r = ik->AddContact(Model::kFrame_r_sole, 100.0, 20.0, 0.5);
  ik->SetContactActive(l, true);
  ik->SetContactActive(r, true);
  ik->SetPostureTask(1e-4, 2.0, Standing().tail<Model::kNumJoints>());
  ik->SetComTask(10.0, 5.0);
  ik->SetComTarget(ik->CenterOfMass());
  const int hand = ik->AddFrameTask(Model::kFrame_r_palm, wbc::ik::FrameTaskKind::kPose, 1.0, 5.0);
  Eigen::Matrix3d R;
  Eigen::Vector3d p0, p_l, p_r;
  ik->FramePoseOf(Model::kFrame_r_palm, R, p0);
  ik->FramePoseOf(Model::kFrame_l_sole, R, p_l);
  ik->FramePoseOf(Model::kFrame_r_sole, R, p_r);
  const double inf = std::numeric_limits<double>::infinity();
  ik->AddCartesianLimit(Model::kFrame_r_palm, Eigen::Vector3d::Constant(-inf),
                        Eigen::Vector3d(inf, inf, p0.z() + 0.08));
  long k = 0;
  double iterations = 0, proximal = 0;
  for (auto _ : state) {
    const double t = 0.002 * static_cast<double>(k++);
    ik->SetFrameTarget(hand, p0 + Eigen::Vector3d(0.1 * std::sin(t), 0.05 * std::sin(2 * t), 0.1),
                       Eigen::Matrix3d::Identity());
    ik->SetMeasuredContact(l, p_l, Eigen::Matrix3d::Identity());
    ik->SetMeasuredContact(r, p_r, Eigen::Matrix3d::Identity());
    benchmark::DoNotOptimize(ik->Tick());
    iterations += ik->last_iterations();
    proximal += ik->last_proximal_iterations();
  }
  state.counters["proximal_rounds"] = benchmark::Counter(proximal, benchmark::Counter::kAvgIterations);
  state.counters["qp_iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_IkTick);

void BM_EstimatorTick(benchmark::State& state) {
  Estimator::Options options;
  options.dt = 0.002;
  options.imu_frame = Model::kFrame_imu;
  auto est = std::make_unique<Estimator>(options);
  est->AddContactFrame(Model::kFrame_l_sole);
  est->AddContactFrame(Model::kFrame_r_sole);
  wbc::estimation::ImuMeasurement imu;
  imu.valid = true;
  imu.specific_force_I = Eigen::Vector3d(0, 0, 9.81);
  const Estimator::JointVector q = Standing().tail<Model::kNumJoints>();
  est->Initialize(Eigen::Vector3d(0, 0, 0.9), imu, q);
  Estimator::ContactInput contacts;
  contacts.in_contact[0] = contacts.in_contact[1] = true;
  Estimator::JointVector qd = Estimator::JointVector::Zero();
  for (auto _ : state) {
    qd(0) += 1e-9;
    benchmark::DoNotOptimize(est->Update(imu, q, qd, contacts));
  }
}
BENCHMARK(BM_EstimatorTick);

}  // namespace

BENCHMARK_MAIN();
