// The soles' measured CoP (control/behaviour/measured_cop.hpp).
#include "control/behaviour/measured_cop.hpp"

#include <gtest/gtest.h>

namespace wbc::behaviour {
namespace {

// The wrench at the sole origin of a normal force fz applied at (x, y) in the sole plane.
SoleWrenchSample ForceAt(double fz, double x, double y) {
  SoleWrenchSample w;
  w.valid = true;
  w.f_S_N = {0.0, 0.0, fz};
  w.tau_S_Nm = Eigen::Vector3d(x, y, 0.0).cross(w.f_S_N);
  return w;
}

std::array<SolePose, 2> Soles() {
  std::array<SolePose, 2> s;
  s[0].p_W = {0.03, 0.1, 0.0};
  s[1].p_W = {0.03, -0.1, 0.0};
  return s;
}

TEST(MeasuredCop, OneSoleGivesBackThePointOfApplication) {
  const Eigen::Vector2d c = SoleCop_S(ForceAt(300.0, 0.04, -0.02), 10.0);
  EXPECT_NEAR(c.x(), 0.04, 1e-12);
  EXPECT_NEAR(c.y(), -0.02, 1e-12);
}

TEST(MeasuredCop, TwoSolesAreWeightedByTheirNormalForces) {
  // 450 N at the left sole's centre, 150 N 2 cm ahead of the right one's:
  // net y = (450 * 0.1 - 150 * 0.1) / 600 = 0.05, x = 0.03 + 150 * 0.02 / 600.
  const Eigen::Vector3d c = NetMeasuredCop_W(Soles(), {ForceAt(450.0, 0.0, 0.0), ForceAt(150.0, 0.02, 0.0)}, 10.0);
  EXPECT_NEAR(c.x(), 0.035, 1e-12);
  EXPECT_NEAR(c.y(), 0.05, 1e-12);
  EXPECT_NEAR(c.z(), 0.0, 1e-12);
}

TEST(MeasuredCop, ATurnedSoleMapsItsCopIntoTheWorld) {
  std::array<SolePose, 2> s = Soles();
  s[0].q_W = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  // Sole x is world y: 3 cm ahead on the sole is 3 cm to the left in the world.
  const Eigen::Vector3d c = NetMeasuredCop_W(s, {ForceAt(300.0, 0.03, 0.0), ForceAt(0.0, 0.0, 0.0)}, 10.0);
  EXPECT_NEAR(c.x(), 0.03, 1e-12);
  EXPECT_NEAR(c.y(), 0.13, 1e-12);
}

TEST(MeasuredCop, UnloadedInvalidOrNonFiniteSolesAreLeftOut) {
  SoleWrenchSample invalid = ForceAt(300.0, 0.05, 0.0);
  invalid.valid = false;
  SoleWrenchSample nan = ForceAt(300.0, 0.05, 0.0);
  nan.tau_S_Nm.x() = std::numeric_limits<double>::quiet_NaN();
  for (const SoleWrenchSample& bad : {ForceAt(5.0, 0.05, 0.0), invalid, nan}) {
    const Eigen::Vector3d c = NetMeasuredCop_W(Soles(), {bad, ForceAt(300.0, 0.0, 0.01)}, 10.0);
    EXPECT_NEAR(c.x(), 0.03, 1e-12);
    EXPECT_NEAR(c.y(), -0.09, 1e-12);
  }
  // No sole loaded: no CoP.
  EXPECT_FALSE(NetMeasuredCop_W(Soles(), {ForceAt(5.0, 0.0, 0.0), invalid}, 10.0).allFinite());
}

}  // namespace
}  // namespace wbc::behaviour
