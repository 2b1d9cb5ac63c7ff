// The torque lead against the force loops' lag (torque_lead.hpp): what it
// does to a constant, a ramp and a NaN, and the arguments it refuses.
#include "control/output/torque_lead.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace wbc::output {
namespace {

constexpr double kDt = 0.001;

TEST(TorqueLead, LeavesAConstantAsItIs) {
  TorqueLead<2> lead;
  ASSERT_TRUE(lead.Configure({0.014, 0.0}, 0.005, kDt));
  for (int i = 0; i < 50; ++i) {
    Eigen::Vector2d tau(12.5, -3.0);
    lead.Apply(tau);
    EXPECT_DOUBLE_EQ(tau(0), 12.5) << i;  // seeded by its first input: no step at the start either
    EXPECT_DOUBLE_EQ(tau(1), -3.0) << i;
  }
}

TEST(TorqueLead, AdvancesARampByItsLead) {
  // The backward-Euler low-pass trails a ramp of slope a by exactly a T_f,
  // so the lead's output is x + T a: the ramp T seconds ahead.
  const double T = 0.014, a = 300.0;  // N m/s, a stance ankle at 1.0 s/step
  TorqueLead<2> lead;
  ASSERT_TRUE(lead.Configure({T, 0.0}, 0.005, kDt));
  double out = 0.0;
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector2d tau(a * i * kDt, a * i * kDt);
    lead.Apply(tau);
    out = tau(0);
    EXPECT_DOUBLE_EQ(tau(1), a * i * kDt);  // a joint without a lead
  }
  EXPECT_NEAR(out, a * 199 * kDt + T * a, 1e-6);
}

TEST(TorqueLead, ANonFiniteTorquePassesAndReseedsItsJoint) {
  TorqueLead<1> lead;
  ASSERT_TRUE(lead.Configure({0.014}, 0.005, kDt));
  Eigen::Matrix<double, 1, 1> tau;
  for (int i = 0; i < 20; ++i) {
    tau(0) = 10.0 * i;
    lead.Apply(tau);
  }
  tau(0) = std::numeric_limits<double>::quiet_NaN();
  lead.Apply(tau);
  EXPECT_TRUE(std::isnan(tau(0)));  // the output stage's NaN guard takes it
  tau(0) = 4.0;
  lead.Apply(tau);
  EXPECT_DOUBLE_EQ(tau(0), 4.0);  // a fresh start, no history of the ramp or the NaN
  lead.Reset();
  tau(0) = 7.0;
  lead.Apply(tau);
  EXPECT_DOUBLE_EQ(tau(0), 7.0);
  // A value the lead would take past the double range passes as it is.
  tau(0) = 1e308;
  lead.Apply(tau);
  EXPECT_EQ(tau(0), 1e308);
  tau(0) = 3.0;
  lead.Apply(tau);
  EXPECT_DOUBLE_EQ(tau(0), 3.0);
}

TEST(TorqueLead, RefusesBadArgumentsAndIsOffWithoutALead) {
  TorqueLead<2> lead;
  EXPECT_FALSE(lead.Configure({-0.01, 0.0}, 0.005, kDt));
  EXPECT_FALSE(lead.Configure({std::nan(""), 0.0}, 0.005, kDt));
  EXPECT_FALSE(lead.Configure({0.01, 0.0}, 0.0, kDt));
  EXPECT_FALSE(lead.Configure({0.01, 0.0}, 0.005, 0.0));
  EXPECT_FALSE(lead.Active());
  ASSERT_TRUE(lead.Configure({0.0, 0.0}, 0.005, kDt));
  EXPECT_FALSE(lead.Active());
  Eigen::Vector2d tau(1.0, 2.0);
  for (int i = 0; i < 3; ++i) {
    tau = Eigen::Vector2d(1.0 + i, 2.0 - i);
    lead.Apply(tau);
  }
  EXPECT_DOUBLE_EQ(tau(0), 3.0);
  EXPECT_DOUBLE_EQ(tau(1), 0.0);
}

}  // namespace
}  // namespace wbc::output
