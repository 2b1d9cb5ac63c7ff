// Real-time properties of one full tick (model update + QP build + solve) on
// the default robot: no heap after warm-up (counting allocator), bit-identical
// outputs across two runs, and the measured memory: the controller object's
// static footprint and the tick's worst-case stack depth (a painted thread
// stack, read back after the tick).
#include <gtest/gtest.h>
#include <pthread.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/default_robot_controller.hpp"
#include "control/wbc/test/standing_setup.hpp"
#include "tests/harness/allocation_counter.hpp"
#include "tests/harness/sanitizer.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::default_robot::Model;
using Controller = WholeBodyController<Model, 2>;

ControllerConfig Config(ContactModel cm, Formulation f, Priorities p) {
  ControllerConfig cfg = testing::DefaultRobotStandingConfig<Model>(cm, f);
  cfg.priorities = p;
  cfg.tasks[4].enabled = true;  // l_hand
  cfg.tasks[5].enabled = true;  // r_hand
  cfg.tasks[5].level = 0;
  for (int i = 0; i < cfg.num_tasks; ++i) {
    if (i != 5) cfg.tasks[static_cast<std::size_t>(i)].level = 1;
  }
  cfg.tasks[9].enabled = true;  // torque change
  return cfg;
}

model::ConfigVector<Model, double> Q() {
  return testing::StandingConfiguration<Model>(
      Model::kFrame_l_sole, Model::kFrame_r_sole,
      {{{2, -0.2}, {3, 0.4}, {4, -0.2}, {8, -0.2}, {9, 0.4}, {10, -0.2}, {19, -0.3}, {26, -0.3}}});
}

/// A moving tick sequence: hand targets that change, a state that is integrated.
struct TickTrace {
  std::vector<double> trace;
  std::size_t allocations = 0;
};

TickTrace Ticks(Controller& ctrl, int warmup, int counted, bool switch_contact) {
  TickTrace r;
  auto q = Q();
  model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
  const int hand = ctrl.FindTask("r_hand");
  for (int i = 0; i < warmup + counted; ++i) {
    if (i >= warmup) {
      // Counting from here: everything a tick does.
      wbc::testing::AllocationCounter tick_counter;
      ctrl.SetState(q, v);
      ctrl.SetFrameReference(hand, Eigen::Matrix3d::Identity(),
                             Eigen::Vector3d(0.3 + 0.1 * std::sin(0.01 * i), -0.25, 0.9));
      if (switch_contact && i == warmup + 2) ctrl.SetContactActive(0, false);
      const auto& o = ctrl.Solve();
      r.allocations += tick_counter.Count();
      for (int j = 0; j < Model::kNumJoints; ++j) r.trace.push_back(o.tau(j));
      for (int j = 0; j < Model::kNv; ++j) r.trace.push_back(o.qdd(j));
      r.trace.push_back(o.wrench_W[0](2));
      r.trace.push_back(static_cast<double>(o.iterations));
      EXPECT_EQ(o.status, SolveStatus::kOk) << i;
      testing::Integrate<Model>(q, v, o.qdd, 0.001);
    } else {
      ctrl.SetState(q, v);
      ctrl.Solve();
    }
  }
  return r;
}

TEST(wbc_realtime, FullTickAllocatesNothingAndRepeatsBitForBit) {
  for (Priorities p : {Priorities::kWeighted, Priorities::kStrict}) {
    for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
      for (ContactModel cm : {ContactModel::kSurface, ContactModel::kPoints, ContactModel::kPyramid}) {
        const ControllerConfig cfg = Config(cm, f, p);
        auto a = std::make_unique<Controller>(cfg);
        auto b = std::make_unique<Controller>(cfg);
        const TickTrace ra = Ticks(*a, 3, 30, /*switch_contact=*/true);
        const TickTrace rb = Ticks(*b, 3, 30, true);
        EXPECT_EQ(ra.allocations, 0u) << "priorities " << int(p) << " formulation " << int(f) << " model " << int(cm);
        ASSERT_EQ(ra.trace.size(), rb.trace.size());
        EXPECT_EQ(std::memcmp(ra.trace.data(), rb.trace.data(), ra.trace.size() * sizeof(double)), 0);
      }
    }
  }
  if (!wbc::testing::AllocationCounter::CountsMalloc()) {
    std::printf("note: malloc is not hooked in this build (sanitizer); operator new only\n");
  }
}

TEST(wbc_realtime, RelaxedJointLimitTickAllocatesNothing) {
  // A knee heading into its limit with both soles held: the tick's first QP
  // is infeasible and the relaxed re-solve (the knee's bound a soft row, the
  // other joint bounds hard) runs inside the counted tick.
  for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
    ControllerConfig cfg = Config(ContactModel::kSurface, f, Priorities::kWeighted);
    cfg.relax_joint_limits = true;
    auto ctrl = std::make_unique<Controller>(cfg);
    auto q = Q();
    q(Model::kNq - Model::kNumJoints + 3) = 0.05;  // l_knee_pitch, lower limit 0
    model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
    v(Model::kNv - Model::kNumJoints + 3) = -7.0;
    v(Model::kNv - Model::kNumJoints + 9) = 7.0;
    ctrl->SetState(q, v);
    ctrl->Solve();  // warm-up
    wbc::testing::AllocationCounter tick_counter;
    ctrl->SetState(q, v);
    const auto& o = ctrl->Solve();
    EXPECT_EQ(tick_counter.Count(), 0u);
    EXPECT_EQ(o.status, SolveStatus::kOk);
    EXPECT_TRUE(o.joint_limits_relaxed);
    EXPECT_GE(o.joint_limit_relaxation_level, 1);
  }
}

// Stack depth: the tick on a thread whose stack we own, painted beforehand.
struct StackJob {
  Controller* ctrl;
  model::ConfigVector<Model, double> q;
};

void* TickOnThread(void* arg) {
  auto* job = static_cast<StackJob*>(arg);
  for (int i = 0; i < 5; ++i) {
    job->ctrl->SetState(job->q, model::TangentVector<Model, double>::Zero());
    job->ctrl->Solve();
  }
  return nullptr;
}

std::size_t MeasureStack(Controller& ctrl) {
  constexpr std::size_t kStackSize = 1u << 20;  // 1 MiB
  std::vector<unsigned char> stack(kStackSize, 0xA5);
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstack(&attr, stack.data(), kStackSize);
  StackJob job{&ctrl, Q()};
  pthread_t thread;
  EXPECT_EQ(pthread_create(&thread, &attr, TickOnThread, &job), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
  // The stack grows down: the first byte from the bottom that is not paint.
  std::size_t untouched = 0;
  while (untouched < kStackSize && stack[untouched] == 0xA5) ++untouched;
  return kStackSize - untouched;
}

TEST(wbc_realtime, MeasuredFootprintAndStackDepth) {
  const auto fp = Controller::MeasureFootprint();
  std::printf("controller footprint (default robot, 2 contacts): total %zu B; qp problem %zu, workspace %zu, "
              "solution %zu, model data %zu, model terms %zu, row scratch %zu\n",
              fp.total, fp.problem, fp.workspace, fp.solution, fp.model_data, fp.model_terms, fp.scratch);
  EXPECT_EQ(fp.total, sizeof(Controller));
  std::size_t worst = 0;
  for (Priorities p : {Priorities::kWeighted, Priorities::kStrict}) {
    for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
      for (ContactModel cm : {ContactModel::kSurface, ContactModel::kPoints, ContactModel::kPyramid}) {
        auto ctrl = std::make_unique<Controller>(Config(cm, f, p));
        const std::size_t used = MeasureStack(*ctrl);
        worst = std::max(worst, used);
        EXPECT_EQ(ctrl->outputs().status, SolveStatus::kOk);
      }
    }
  }
  std::printf("tick stack depth, worst over formulations/contact models/priorities: %zu B "
              "(thread start-up included)\n", worst);
  // Nothing big on the stack: no matrix-sized temporaries (one 98 x 98 matrix
  // is 75 KiB). Sanitizer builds (-O1, redzones) have larger frames (42 KiB
  // measured): the bound there only catches such a temporary.
#if WBC_ADDRESS_SANITIZER
  EXPECT_LT(worst, 64u * 1024u);
#else
  EXPECT_LT(worst, 16u * 1024u);
#endif
}

}  // namespace
}  // namespace wbc::whole_body
