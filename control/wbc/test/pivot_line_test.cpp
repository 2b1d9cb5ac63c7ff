// A contact pivoting about a line of its sole (pivot_line.hpp): the line
// frame and wrench transform by hand, the acceleration rows against finite
// differences of the model, and the controller with a sole pivoting about
// its toe edge: the line stays put, the sole pitches, the CoP is on the line.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/default_robot_controller.hpp"
#include "control/wbc/test/standing_setup.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::default_robot::Model;
using Controller = WholeBodyController<Model, 2>;
using Q = model::ConfigVector<Model, double>;
using V = model::TangentVector<Model, double>;

TEST(wbc_pivot_line, FrameAndWrenchTransformByHand) {
  // A toe line along the sole's y axis at x = 0.1.
  PivotLine line;
  line.a_S = {0.1, -0.05};
  line.b_S = {0.1, 0.05};
  PivotFrame p;
  ASSERT_TRUE(MakePivotFrame(line, p));
  EXPECT_TRUE(p.R_SL.isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  EXPECT_TRUE(p.p_SL.isApprox(Eigen::Vector3d(0.1, 0.0, 0.0), 1e-15));
  EXPECT_DOUBLE_EQ(p.half_length_m, 0.05);
  // A 100 N normal force at (0.1, 0.03) of the sole: at the sole origin
  // m = p x f = (3, -10, 0) N m; at the line's middle (3, 0, 0): no moment
  // about the line.
  Eigen::Matrix<double, 6, 1> w_S;
  w_S << 0, 0, 100, 3, -10, 0;
  const Eigen::Matrix<double, 6, 1> w_L = SoleToLineWrench(p) * w_S;
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0, 0, 100, 3, 0, 0;
  EXPECT_LT((w_L - expected).norm(), 1e-12);
  // A diagonal line: y_L along (1, 1)/√2, x_L = y_L x z = (1, -1)/√2.
  line.a_S = {0.0, 0.0};
  line.b_S = {0.02, 0.02};
  ASSERT_TRUE(MakePivotFrame(line, p));
  EXPECT_TRUE(p.R_SL.col(0).isApprox(Eigen::Vector3d(1, -1, 0) / std::sqrt(2.0), 1e-12));
  EXPECT_NEAR(p.half_length_m, 0.01 * std::sqrt(2.0), 1e-15);
  // Refused: a point, NaN, a negative damping.
  PivotFrame untouched = p;
  line.b_S = line.a_S;
  EXPECT_FALSE(MakePivotFrame(line, untouched));
  line.b_S = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  EXPECT_FALSE(MakePivotFrame(line, untouched));
  line.b_S = {0.1, 0.0};
  line.hold_damping_per_s = -1.0;
  EXPECT_FALSE(MakePivotFrame(line, untouched));
}

// The line's middle c (its velocity from the model) and the sole's angular
// velocity, world axes.
struct LineMotion {
  Eigen::Vector3d v_c, w;
  Eigen::Matrix3d R_WS;
};

LineMotion MotionOf(const Q& q, const V& v, const PivotFrame& p, ModelTerms<Model, 1>& t) {
  static model::Data<Model, double> d;
  t.frames[0].frame = Model::kFrame_l_sole;
  t.num_frames = 1;
  UpdateModelTerms(d, q, v, t);
  const FrameTerms<Model>& f = t.frames[0];
  LineMotion m;
  m.R_WS = f.R_WF;
  m.w = f.velocity.tail<3>();
  m.v_c = f.velocity.head<3>() + m.w.cross(f.R_WF * p.p_SL);
  return m;
}

// A ⋅ q̈ - b of the 5 (6) rows is the acceleration of the line's middle and
// the sole's angular acceleration about x_L, z_L (y_L): checked against
// central differences of the model's velocities along q̈ at a moving state.
TEST(wbc_pivot_line, AccelerationRowsMatchFiniteDifferences) {
  Q q = testing::DefaultRobotStandingQ<Model>();
  V v, qdd;
  for (int i = 0; i < Model::kNv; ++i) {
    v(i) = 0.3 * std::sin(1.7 * i + 0.3);
    qdd(i) = 2.0 * std::cos(0.9 * i + 0.1);
  }
  PivotLine line;
  line.a_S = {0.11, -0.04};
  line.b_S = {0.12, 0.05};  // slanted: the general case
  line.hold_rotation = true;
  line.hold_damping_per_s = 7.0;
  PivotFrame p;
  ASSERT_TRUE(MakePivotFrame(line, p));
  static ModelTerms<Model, 1> t;
  const LineMotion m0 = MotionOf(q, v, p, t);
  const FrameTerms<Model> f = t.frames[0];  // a copy: MotionOf below writes t again
  Eigen::Matrix<double, 6, Model::kNv> A = Eigen::Matrix<double, 6, Model::kNv>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  ASSERT_EQ(WritePivotAccelerationRows(f.R_WF, f.J, f.velocity, f.bias, p, line, 0, A, b), 6);
  const Eigen::Matrix<double, 6, 1> predicted = A * qdd - b;

  const double h = 1e-6;
  Q q_plus = q, q_minus = q;
  V v_plus = v, v_minus = v;
  const V zero = V::Zero();
  testing::Integrate<Model>(q_plus, v_plus, zero, h);
  V v_back = -v;
  testing::Integrate<Model>(q_minus, v_back, zero, h);
  v_plus = v + h * qdd;
  v_minus = v - h * qdd;
  const LineMotion mp = MotionOf(q_plus, v_plus, p, t);
  const LineMotion mm = MotionOf(q_minus, v_minus, p, t);
  const Eigen::Vector3d a_c = (mp.v_c - mm.v_c) / (2 * h);
  const Eigen::Vector3d alpha = (mp.w - mm.w) / (2 * h);
  const Eigen::Matrix3d R_WL = m0.R_WS * p.R_SL;
  EXPECT_LT((predicted.head<3>() - a_c).norm(), 1e-5 * std::max(1.0, a_c.norm()));
  EXPECT_NEAR(predicted(3), R_WL.col(0).dot(alpha), 1e-5 * std::max(1.0, alpha.norm()));
  EXPECT_NEAR(predicted(4), R_WL.col(2).dot(alpha), 1e-5 * std::max(1.0, alpha.norm()));
  // The hold row: α·y_L + d ω·y_L.
  EXPECT_NEAR(predicted(5), R_WL.col(1).dot(alpha) + 7.0 * R_WL.col(1).dot(m0.w), 1e-5 * std::max(1.0, alpha.norm()));
  // A hold acceleration (a landing sole's spring to flat, edge_contact.hpp)
  // is the hold row's target: α·y_L + d ω·y_L = a, only that row changes.
  PivotLine sprung = line;
  sprung.hold_acceleration_rad_per_s2 = -3.5;
  Eigen::Matrix<double, 6, Model::kNv> As = Eigen::Matrix<double, 6, Model::kNv>::Zero();
  Eigen::Matrix<double, 6, 1> bs = Eigen::Matrix<double, 6, 1>::Zero();
  ASSERT_EQ(WritePivotAccelerationRows(f.R_WF, f.J, f.velocity, f.bias, p, sprung, 0, As, bs), 6);
  EXPECT_TRUE(As.isApprox(A));
  EXPECT_TRUE(bs.head<5>().isApprox(b.head<5>()));
  EXPECT_NEAR(bs(5), b(5) - 3.5, 1e-12);
  sprung.hold_acceleration_rad_per_s2 = std::nan("");
  EXPECT_FALSE(MakePivotFrame(sprung, p));
  // Free rotation: 5 rows, the same first five.
  line.hold_rotation = false;
  Eigen::Matrix<double, 6, Model::kNv> A5 = Eigen::Matrix<double, 6, Model::kNv>::Zero();
  Eigen::Matrix<double, 6, 1> b5 = Eigen::Matrix<double, 6, 1>::Zero();
  ASSERT_EQ(WritePivotAccelerationRows(f.R_WF, f.J, f.velocity, f.bias, p, line, 0, A5, b5), 5);
  EXPECT_TRUE(A5.topRows<5>().isApprox(A.topRows<5>()));
  EXPECT_TRUE(b5.head<5>().isApprox(b.head<5>()));
}

// The left sole's toe edge as the pivot line; a frame task on the sole
// asks it to pitch heel up (as the trailing foot of a toe-off). Flat, the
// sole cannot turn; pivoting, it turns about the toe edge, which stays put,
// and the solved CoP of that sole is on the edge.
struct PivotRun {
  double pitch_rad = 0.0;        // the sole's rotation about its y axis
  double line_moved_m = 0.0;     // the most any point of the toe line moved
  double heel_moved_m = 0.0;     // how far the heel's middle moved
  double cop_x_error_m = 0.0;    // the most the solved CoP was off the line (x)
  double cop_y_outside_m = 0.0;  // ... beyond the line's ends (y)
  double min_fz_N = 1e9;
  bool all_ok = true;
  bool pivoting = false;
};

PivotRun RunPivot(bool pivot, bool hold) {
  ControllerConfig cfg = testing::DefaultRobotStandingConfig<Model>(ContactModel::kSurface, Formulation::kFull);
  TaskConfig foot = testing::MakeTask("l_foot", TaskType::kFrameOrientation, 10.0, 100.0, 20.0);
  foot.frame = Model::kFrame_l_sole;
  cfg.tasks[static_cast<std::size_t>(cfg.num_tasks++)] = foot;
  auto ctrl = std::make_unique<Controller>(cfg);
  const int foot_task = ctrl->FindTask("l_foot");
  const int split = ctrl->FindTask("split");
  const SoleRectangle sole = SoleRectangleOf(cfg.contacts[0]);
  PivotLine line;
  line.a_S = {sole.x_max, sole.y_min};
  line.b_S = {sole.x_max, sole.y_max};
  line.hold_rotation = hold;
  if (pivot) {
    EXPECT_TRUE(ctrl->SetContactPivotLine(0, line));
    // Refused: off the sole, a point, a contact that does not exist.
    PivotLine off = line;
    off.a_S.x() += 0.01;
    EXPECT_FALSE(ctrl->SetContactPivotLine(0, off));
    off = line;
    off.b_S = off.a_S;
    EXPECT_FALSE(ctrl->SetContactPivotLine(0, off));
    EXPECT_FALSE(ctrl->SetContactPivotLine(5, line));
    EXPECT_TRUE(ctrl->ContactPivoting(0));
  }
  Q q = testing::DefaultRobotStandingQ<Model>();
  V v = V::Zero();
  static model::Data<Model, double> d;
  auto pose = [&](Eigen::Matrix3d& R, Eigen::Vector3d& p_) {
    model::ForwardKinematics(d, q);
    model::FramePose(d, Model::kFrame_l_sole, R, p_);
  };
  Eigen::Matrix3d R0;
  Eigen::Vector3d p0;
  pose(R0, p0);
  // Heel up by 0.2 rad: a rotation about the sole's y axis.
  const Eigen::Matrix3d R_target = R0 * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(ctrl->SetFrameReference(foot_task, R_target, p0));
  EXPECT_TRUE(ctrl->SetWeightDistribution(split, 0.3));  // most of the weight on the right foot
  PivotRun run;
  const double dt = 0.001;
  for (int i = 0; i < 300; ++i) {
    ctrl->SetState(q, v);
    const auto& o = ctrl->Solve();
    if (o.status != SolveStatus::kOk) {
      run.all_ok = false;
      break;
    }
    run.pivoting = o.pivoting[0];
    run.min_fz_N = std::min(run.min_fz_N, o.wrench_local[0](2));
    run.cop_x_error_m = std::max(run.cop_x_error_m, std::abs(o.cop[0].x() - sole.x_max));
    run.cop_y_outside_m =
        std::max(run.cop_y_outside_m, std::max(o.cop[0].y() - sole.y_max, sole.y_min - o.cop[0].y()));
    testing::Integrate<Model>(q, v, o.qdd, dt);
    Eigen::Matrix3d R;
    Eigen::Vector3d p_;
    pose(R, p_);
    for (const Eigen::Vector2d& e : {line.a_S, line.b_S}) {
      const Eigen::Vector3d e_S(e.x(), e.y(), 0.0);
      run.line_moved_m = std::max(run.line_moved_m, (p_ + R * e_S - (p0 + R0 * e_S)).norm());
    }
    const Eigen::Vector3d heel_S(sole.x_min, 0.0, 0.0);
    run.heel_moved_m = (p_ + R * heel_S - (p0 + R0 * heel_S)).norm();
    const Eigen::Matrix3d R_rel = R0.transpose() * R;
    run.pitch_rad = std::atan2(R_rel(0, 2), R_rel(0, 0));
  }
  return run;
}

TEST(wbc_pivot_line, PivotingSoleTurnsAboutItsToeLineWithItsCopOnTheLine) {
  const PivotRun flat = RunPivot(false, false);
  ASSERT_TRUE(flat.all_ok);
  EXPECT_FALSE(flat.pivoting);
  EXPECT_LT(std::abs(flat.pitch_rad), 1e-6);  // the flat contact holds the sole
  const PivotRun pivot = RunPivot(true, false);
  ASSERT_TRUE(pivot.all_ok);
  EXPECT_TRUE(pivot.pivoting);
  EXPECT_GT(pivot.pitch_rad, 0.05);     // heel up: it turns about the toe line
  EXPECT_GT(pivot.heel_moved_m, 0.01);  // the heel rises ...
  EXPECT_LT(pivot.line_moved_m, 2e-4);  // ... the toe line stays (23 um: the semi-implicit Euler of the test)
  EXPECT_GT(pivot.min_fz_N, 1.0);       // loaded all along
  EXPECT_LT(pivot.cop_x_error_m, 1e-6);  // the CoP on the line
  EXPECT_LT(pivot.cop_y_outside_m, 1e-6);
  // Held: the rotation the task asks for is damped away instead (from rest: none).
  const PivotRun held = RunPivot(true, true);
  ASSERT_TRUE(held.all_ok);
  EXPECT_LT(std::abs(held.pitch_rad), 1e-6);
  EXPECT_LT(held.cop_x_error_m, 1e-6);
}

// Back to flat: ClearContactPivotLine restores the whole sole's rows.
TEST(wbc_pivot_line, ClearedPivotIsAFlatContactAgain) {
  ControllerConfig cfg = testing::DefaultRobotStandingConfig<Model>(ContactModel::kSurface, Formulation::kFull);
  auto ctrl = std::make_unique<Controller>(cfg);
  const auto q = testing::DefaultRobotStandingQ<Model>();
  ctrl->SetState(q, V::Zero());
  const auto flat = ctrl->Solve();
  ASSERT_EQ(flat.status, SolveStatus::kOk);
  const SoleRectangle sole = SoleRectangleOf(cfg.contacts[0]);
  PivotLine line;
  line.a_S = {sole.x_max, sole.y_min};
  line.b_S = {sole.x_max, sole.y_max};
  ASSERT_TRUE(ctrl->SetContactPivotLine(0, line));
  ctrl->SetState(q, V::Zero());
  ASSERT_EQ(ctrl->Solve().status, SolveStatus::kOk);
  EXPECT_NEAR(ctrl->outputs().cop[0].x(), sole.x_max, 1e-6);
  ASSERT_TRUE(ctrl->ClearContactPivotLine(0));
  EXPECT_FALSE(ctrl->ContactPivoting(0));
  ctrl->SetState(q, V::Zero());
  const auto& again = ctrl->Solve();
  ASSERT_EQ(again.status, SolveStatus::kOk);
  EXPECT_FALSE(again.pivoting[0]);
  EXPECT_LT((again.tau - flat.tau).norm(), 1e-6 * std::max(1.0, flat.tau.norm()));
}

}  // namespace
}  // namespace wbc::whole_body
