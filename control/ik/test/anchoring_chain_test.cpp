// The three units connected as the integrator will connect them, through
// plain Eigen vectors only: the estimator (Hopkins V) measures the robot,
// forward kinematics of its q gives the measured sole poses, the IK anchors
// its contacts to them (Feng (3)) and its root follows the estimator's
// ("we can use x*_contact_d to update IK's root position to match the state
// estimator's", Feng IV-A.1); the output stage turns the IK joints into
// joint commands.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "control/estimation/default_robot_estimator.hpp"
#include "control/ik/default_robot_ik.hpp"
#include "control/output/joint_setpoints.hpp"

namespace wbc::ik {
namespace {

using Model = wbc::robots::default_robot::Model;
using Estimator = wbc::estimation::DefaultRobotEstimator;
using Ik = DefaultRobotIk;
constexpr double kDt = 0.002;

TEST(ik_anchoring_chain, IkRootFollowsTheEstimatorThroughTheContactAnchors) {
  // The real robot stands still, bent knees, soles on the ground.
  Ik::Config q_true = Ik::Config::Zero();
  q_true(6) = 1.0;
  q_true(7 + 2) = q_true(7 + 8) = -0.3;
  q_true(7 + 3) = q_true(7 + 9) = 0.6;
  q_true(7 + 4) = q_true(7 + 10) = -0.3;
  auto data = std::make_unique<wbc::model::Data<Model, double>>();
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  wbc::model::ForwardKinematics(*data, q_true);
  wbc::model::FramePose(*data, Model::kFrame_l_sole, R, p);
  q_true(0) = 0.4;
  q_true(1) = -0.2;
  q_true(2) = -p.z();

  Estimator::Options eo;
  eo.dt = kDt;
  eo.imu_frame = Model::kFrame_imu;
  auto est = std::make_unique<Estimator>(eo);
  est->AddContactFrame(Model::kFrame_l_sole);
  est->AddContactFrame(Model::kFrame_r_sole);
  wbc::estimation::ImuMeasurement imu;
  imu.valid = true;
  imu.specific_force_I = Eigen::Vector3d(0, 0, wbc::model::kStandardGravity);
  const Estimator::JointVector q_joints = q_true.tail<Model::kNumJoints>();
  ASSERT_TRUE(est->Initialize(q_true.head<3>(), imu, q_joints));
  Estimator::ContactInput contacts;
  contacts.in_contact[0] = contacts.in_contact[1] = true;

  // The IK believes the robot stands 4 cm behind and 2 cm right of where it is.
  Ik::Options io;
  io.dt = kDt;
  auto ik = std::make_unique<Ik>(io);
  Ik::Config q_ik0 = q_true;
  q_ik0(0) -= 0.04;
  q_ik0(1) -= 0.02;
  ASSERT_TRUE(ik->Initialize(q_ik0));
  const int l = ik->AddContact(Model::kFrame_l_sole, 100.0, 20.0, 0.1);
  const int r = ik->AddContact(Model::kFrame_r_sole, 100.0, 20.0, 0.1);
  ik->SetContactActive(l, true);
  ik->SetContactActive(r, true);
  ik->SetPostureTask(1e-3, 2.0, q_joints);

  output::JointOutputConfig gains;
  gains.stiffness_Nm_per_rad = 50.0;
  gains.damping_Nms_per_rad = 2.0;
  output::JointSetpointStage<Model> stage(output::MakeJointOutputTable<Model>(gains), kDt);
  output::JointSetpointStage<Model>::Commands commands{};

  for (int k = 0; k < 750; ++k) {  // 1.5 s = 15 leak time constants
    ASSERT_EQ(est->Update(imu, q_joints, Estimator::JointVector::Zero(), contacts),
              wbc::estimation::EstimatorStatus::kOk);
    wbc::model::ForwardKinematics(*data, est->q());
    wbc::model::FramePose(*data, Model::kFrame_l_sole, R, p);
    ik->SetMeasuredContact(l, p, R);
    wbc::model::FramePose(*data, Model::kFrame_r_sole, R, p);
    ik->SetMeasuredContact(r, p, R);
    ASSERT_EQ(ik->Tick(), IkStatus::kOk);
    stage.Update(ik->q_d().tail<Model::kNumJoints>(), Estimator::JointVector::Zero(),
                 Estimator::JointVector::Zero(), est->v().tail<Model::kNumJoints>(), commands);
  }
  EXPECT_LT((est->p_WB() - q_true.head<3>()).norm(), 1e-9);        // the estimator holds still
  EXPECT_LT((ik->q_d().head<3>() - est->p_WB()).norm(), 1e-3);     // the IK root followed it
  for (int j = 0; j < Model::kNumJoints; ++j) {
    EXPECT_NEAR(commands[static_cast<std::size_t>(j)].position_rad, ik->q_d()(7 + j), 1e-6);
    EXPECT_EQ(commands[static_cast<std::size_t>(j)].mode, hal::JointMode::kImpedance);
  }
}

}  // namespace
}  // namespace wbc::ik
