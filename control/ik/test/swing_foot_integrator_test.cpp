// Feng et al. 2014 eq. (4): the swing-foot integrator removes a steady
// tracking offset, stays bounded, and refuses non-finite input.
#include <gtest/gtest.h>

#include <limits>

#include "control/ik/swing_foot_integrator.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::ik {
namespace {

TEST(ik_swing_foot, RemovesSteadyTrackingOffset) {
  // A leg that lands 2 cm short in x and 1 cm low: measured = target - bias.
  const Eigen::Vector3d bias(0.02, 0.0, 0.01);
  const Eigen::Vector3d planned(0.3, 0.1, 0.05);
  SwingFootIntegrator integrator(0.05, 0.1);
  Eigen::Vector3d measured = planned - bias;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d target = integrator.Update(planned, measured);
    measured = target - bias;  // the leg follows the IK target with the offset
  }
  EXPECT_LT((measured - planned).norm(), 1e-9);
  EXPECT_LT((integrator.integral() - bias).norm(), 1e-9);
}

TEST(ik_swing_foot, IntegralIsBoundedAndResets) {
  SwingFootIntegrator integrator(0.1, 0.03);
  // A blocked foot: the measurement never moves.
  for (int k = 0; k < 1000; ++k) integrator.Update(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(integrator.integral().x(), 0.03);
  integrator.Reset();
  EXPECT_EQ(integrator.integral().norm(), 0.0);
}

TEST(ik_swing_foot, RefusesNonFiniteInput) {
  SwingFootIntegrator integrator(0.1, 0.05);
  const Eigen::Vector3d planned(0.2, 0.0, 0.1);
  integrator.Update(planned, planned - Eigen::Vector3d(0.01, 0, 0));
  const Eigen::Vector3d before = integrator.integral();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d out = integrator.Update(planned, Eigen::Vector3d(nan, 0, 0));
  EXPECT_EQ(integrator.integral(), before);
  EXPECT_TRUE(out.allFinite());
  EXPECT_EQ(integrator.rejected_inputs(), 1u);
  EXPECT_TRUE(integrator.Update(Eigen::Vector3d(nan, 0, 0), planned).allFinite());
  EXPECT_EQ(integrator.rejected_inputs(), 2u);
}

TEST(ik_swing_foot, UpdateAllocatesNothing) {
  SwingFootIntegrator integrator(0.05, 0.1);
  wbc::testing::AllocationCounter counter;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 100; ++k) sum += integrator.Update(Eigen::Vector3d(0.1 * k, 0, 0), Eigen::Vector3d::Zero());
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_TRUE(sum.allFinite());
}

}  // namespace
}  // namespace wbc::ik
