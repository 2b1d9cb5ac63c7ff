// Partial footholds (partial_foothold.hpp): a sole whose measured CoP stays
// pinned while the commanded one sits beyond it gets a smaller CoP box on
// that side; a followed command leaves the box whole. And the estimator's
// contact rule (estimator_contacts.hpp) that skips a sole loaded on its edge.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/behaviour/estimator_contacts.hpp"
#include "control/behaviour/partial_foothold.hpp"

namespace wbc::behaviour {
namespace {

constexpr double kDt = 0.002;
const CopBox kSole{-0.12, 0.12, -0.06, 0.06};

// Runs n ticks of the same commanded / measured CoP; returns whether the box changed.
bool RunTicks(PartialFoothold& pf, const Eigen::Vector2d& cmd, const Eigen::Vector2d& meas, double fz, int n,
         const PartialFootholdConfig& config = {}) {
  bool changed = false;
  for (int i = 0; i < n; ++i) changed = pf.Update(cmd, meas, fz, kDt, config) || changed;
  return changed;
}

TEST(BehaviourPartialFoothold, HeelCommandPinnedOnAStepEdgeMovesTheHeelEdgeIn) {
  // The sole across a step's edge 90 mm ahead of its heel: the QP asks for
  // the CoP at -0.10 m, the F/T measures -0.03 m (the edge): after
  // pin_time_s the heel edge moves to -0.03 + margin, the other edges stay.
  PartialFoothold pf;
  pf.Reset(kSole);
  const PartialFootholdConfig config;
  const int ticks_to_pin = static_cast<int>(std::ceil(config.pin_time_s / kDt));
  EXPECT_FALSE(RunTicks(pf, {-0.10, 0.0}, {-0.03, 0.0}, 500.0, ticks_to_pin - 5));
  EXPECT_FALSE(pf.Shrunk());
  EXPECT_TRUE(RunTicks(pf, {-0.10, 0.0}, {-0.03, 0.0}, 500.0, 10));
  EXPECT_TRUE(pf.Shrunk());
  EXPECT_NEAR(pf.Box().x_min, -0.03 + config.edge_margin_m, 1e-12);
  EXPECT_EQ(pf.Box().x_max, kSole.x_max);
  EXPECT_EQ(pf.Box().y_min, kSole.y_min);
  EXPECT_EQ(pf.Box().y_max, kSole.y_max);
  // A new stance: whole again.
  pf.Reset(kSole);
  EXPECT_FALSE(pf.Shrunk());
  EXPECT_EQ(pf.Box().x_min, kSole.x_min);
}

TEST(BehaviourPartialFoothold, LateralPinMovesTheInnerEdgeAndTheBoxKeepsItsMinimumWidth) {
  PartialFoothold pf;
  pf.Reset(kSole);
  PartialFootholdConfig config;
  // Commanded at the left (+y) edge, measured at the right edge: y_max comes
  // in as far as y_min + min_box_m, not past it.
  EXPECT_TRUE(RunTicks(pf, {0.0, 0.06}, {0.0, -0.055}, 500.0, 200, config));
  EXPECT_NEAR(pf.Box().y_max, kSole.y_min + config.min_box_m, 1e-12);
  EXPECT_EQ(pf.Box().y_min, kSole.y_min);
  // Never outwards: a later pin further out leaves the edge where it is.
  EXPECT_FALSE(RunTicks(pf, {0.0, 0.0}, {0.0, 0.05}, 500.0, 200, config));
  EXPECT_NEAR(pf.Box().y_max, kSole.y_min + config.min_box_m, 1e-12);
}

TEST(BehaviourPartialFoothold, AFollowedCommandAnUnloadedSoleOrBadInputLeaveTheBoxWhole) {
  PartialFoothold pf;
  pf.Reset(kSole);
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  // Flat ground: the measured CoP follows within the pin error.
  EXPECT_FALSE(RunTicks(pf, {-0.11, 0.05}, {-0.08, 0.02}, 500.0, 500));
  // Pinned, but the sole carries less than min_force_N: says nothing.
  EXPECT_FALSE(RunTicks(pf, {-0.10, 0.0}, {0.0, 0.0}, 100.0, 500));
  // Non-finite samples, and a pin interrupted by them, never shrink it.
  EXPECT_FALSE(RunTicks(pf, {-0.10, 0.0}, {kNaN, 0.0}, 500.0, 500));
  EXPECT_FALSE(RunTicks(pf, {-0.10, 0.0}, {0.0, 0.0}, kNaN, 500));
  for (int i = 0; i < 100; ++i) {
    EXPECT_FALSE(pf.Update({-0.10, 0.0}, {0.0, 0.0}, 500.0, kDt, {}));
    EXPECT_FALSE(pf.Update({-0.10, 0.0}, {0.0, 0.0}, 500.0, std::numeric_limits<double>::infinity(), {}));
  }
  // Disabled.
  PartialFootholdConfig off;
  off.enabled = false;
  EXPECT_FALSE(RunTicks(pf, {-0.10, 0.0}, {0.0, 0.0}, 500.0, 500, off));
  EXPECT_FALSE(pf.Shrunk());
  EXPECT_EQ(pf.Box().x_min, kSole.x_min);
}

TEST(BehaviourEstimatorContacts, ASoleLoadedOnItsEdgeIsNoFixedPoint) {
  using B = std::array<bool, 2>;
  using F = std::array<double, 2>;
  using C = std::array<Eigen::Vector2d, 2>;
  const std::array<CopBox, 2> soles{kSole, kSole};
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kMin = 200.0, kMargin = 0.01;
  const Eigen::Vector2d centre(0.0, 0.0), heel_edge(-0.115, 0.0), side_edge(0.02, 0.056);
  // Both loaded and standing on their soles: both.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{300.0, 300.0}, C{centre, centre}, soles, kMin, kMargin), (B{true, true}));
  // The trailing sole tipping back on its heel edge (loaded, CoP at the edge): only the other.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{450.0, 250.0}, C{heel_edge, centre}, soles, kMin, kMargin),
            (B{false, true}));
  EXPECT_EQ(LoadedContacts(B{true, true}, F{450.0, 250.0}, C{centre, side_edge}, soles, kMin, kMargin),
            (B{true, false}));
  // A non-finite CoP counts as on the edge.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{450.0, 250.0}, C{Eigen::Vector2d(kNaN, 0.0), centre}, soles, kMin, kMargin),
            (B{false, true}));
  // The load rule still applies first.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{20.0, 580.0}, C{centre, centre}, soles, kMin, kMargin), (B{false, true}));
  // Nobody qualifies (the only loaded sole on its edge): the loaded ones stay.
  EXPECT_EQ(LoadedContacts(B{false, true}, F{0.0, 600.0}, C{centre, heel_edge}, soles, kMin, kMargin), (B{false, true}));
  // margin 0 or NaN: the CoP is not looked at.
  EXPECT_EQ(LoadedContacts(B{true, true}, F{450.0, 250.0}, C{heel_edge, centre}, soles, kMin, 0.0), (B{true, true}));
  EXPECT_EQ(LoadedContacts(B{true, true}, F{450.0, 250.0}, C{heel_edge, centre}, soles, kMin, kNaN), (B{true, true}));
}

}  // namespace
}  // namespace wbc::behaviour
