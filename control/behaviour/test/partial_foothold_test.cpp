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

// Runs n ticks of the pin rule at the same commanded / measured CoP, or of
// the pivot rule at one angular velocity (sole frame) and measured CoP;
// returns whether the box changed.
bool RunTicks(PartialFoothold& pf, const Eigen::Vector2d& cmd, const Eigen::Vector2d& meas, double fz, int n,
         const PartialFootholdConfig& config = {}) {
  bool changed = false;
  for (int i = 0; i < n; ++i) changed = pf.Update(cmd, meas, fz, kDt, config) || changed;
  return changed;
}
bool RunPivot(PartialFoothold& pf, const Eigen::Vector3d& w_S, const Eigen::Vector2d& meas, double fz, int n,
              const PartialFootholdConfig& config = {}) {
  bool changed = false;
  for (int i = 0; i < n; ++i) changed = pf.UpdatePivot(w_S, meas, fz, kDt, config) || changed;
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

TEST(BehaviourPartialFoothold, ASoleRockingBackOntoItsSupportedSideKeepsIt) {
  // walk_step_up with the 1 cm step's edge at x = 0.35 m, seed 3 (main
  // 12ba1f6, recovery step on): the right sole (origin x = 0.379 m) across
  // the edge, 29 mm behind its origin, toe on the step. 10 ms rows of
  // controller.csv / log.csv: the QP's CoP on the sole, the true CoP in the
  // sole frame, the sensor's normal force. At the end of the double support
  // the sole was measured loaded on its toe (+94 mm at 8.80 s); in the
  // single support a replan asks for the heel, the sole tips heel-down onto
  // the floor (measured -0.12 m), then the command runs to the toe while
  // the sole rolls back over the step's edge: the measured CoP lags it by
  // more than 40 mm for 0.1 s. The rule without the measured extent cut the
  // toe edge to -0.041 m here (in the run -0.044 m, behind the step's edge:
  // the QP held the CoP there, the DCM ran off forward and the walk fell at
  // 12.46 s).
  struct Row {
    double t, cmd_x, meas_x, meas_y, fz;
  };
  constexpr Row kTrace[] = {
      {8.78, 0.0421, 0.0501, -0.0334, 565},  {8.79, 0.0424, 0.0782, -0.0494, 363},
      {8.80, 0.0368, 0.0937, -0.0615, 235},  {8.81, 0.0291, 0.0811, -0.0613, 232},
      {8.82, 0.0268, 0.0586, -0.0609, 276},  {9.24, -0.1059, -0.0772, 0.0199, 483},
      {9.25, -0.1111, -0.0881, 0.0368, 648}, {9.26, -0.12, -0.0966, 0.0463, 673},
      {9.27, -0.12, -0.1094, 0.0489, 631},   {9.28, -0.12, -0.1189, 0.049, 596},
      {9.29, -0.12, -0.1191, 0.0522, 597},   {9.30, -0.12, -0.1193, 0.0536, 601},
      {9.31, -0.12, -0.1195, 0.0529, 591},   {9.32, -0.117, -0.1195, 0.0486, 586},
      {9.33, -0.1018, -0.119, 0.0409, 580},  {9.34, -0.0838, -0.1182, 0.0316, 558},
      {9.35, -0.0666, -0.1171, 0.0197, 521}, {9.36, -0.0542, -0.1161, 0.0066, 456},
      {9.37, -0.0419, -0.1151, -0.0101, 405}, {9.38, -0.0338, -0.1142, -0.028, 388},
      {9.39, -0.0191, -0.1136, -0.0441, 390}, {9.40, -0.0051, -0.1134, -0.0593, 393},
      {9.41, 0.0102, -0.0798, -0.0475, 679}, {9.42, 0.0303, -0.0519, -0.062, 687},
      {9.43, 0.056, -0.0311, -0.0613, 651},  {9.44, 0.0839, -0.0312, -0.0614, 647},
  };
  PartialFoothold pf;
  pf.Reset(kSole);
  const PartialFootholdConfig config;
  constexpr int kTicksPerRow = 10;  // the QP's 1 ms ticks
  for (const Row& r : kTrace) {
    // The lateral command is held at the measured one: only the fore-aft lag is replayed.
    for (int i = 0; i < kTicksPerRow; ++i) pf.Update({r.cmd_x, r.meas_y}, {r.meas_x, r.meas_y}, r.fz, 0.001, config);
  }
  // The toe, where the sole was measured loaded, stays in the box (at most
  // edge_margin_m inside that point); the step's edge (-0.029 m) is well inside.
  EXPECT_GE(pf.Box().x_max, 0.0937 - config.edge_margin_m - 1e-12);
  EXPECT_NEAR(pf.Seen().x_max, 0.0937, 1e-12);
  EXPECT_NEAR(pf.Seen().x_min, -0.1195, 1e-12);
  EXPECT_EQ(pf.Box().x_min, kSole.x_min);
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

TEST(BehaviourPartialFoothold, ASoleTurningAboutAStepEdgeUnderItIsCutThere) {
  // Session 13's failure: a sole landed across a 1 cm step's edge, 16 mm
  // ahead of its centre, on its heel and that edge. Tipping onto the box
  // (heel up: +y rotation) all its load passes the edge, so the F/T CoP
  // sits on it. The box keeps the heel side (with the ankle), edge_margin_m
  // behind the edge, though the toe side was loaded before (the rocking).
  PartialFoothold pf;
  pf.Reset(kSole);
  const PartialFootholdConfig config;
  RunTicks(pf, {0.09, 0.0}, {0.10, 0.0}, 500.0, 5, config);  // flat on the box for a while
  ASSERT_GT(pf.Seen().x_max, 0.09);
  const int ticks = static_cast<int>(std::ceil(config.pivot_time_s / kDt));
  const Eigen::Vector3d w_S(0.0, 1.2, 0.0);
  EXPECT_FALSE(RunPivot(pf, w_S, {0.016, -0.01}, 600.0, ticks - 1, config));
  EXPECT_TRUE(RunPivot(pf, w_S, {0.016, -0.01}, 600.0, 2, config));
  EXPECT_NEAR(pf.Box().x_max, 0.016 - config.edge_margin_m, 1e-12);
  EXPECT_EQ(pf.Box().x_min, kSole.x_min);
  EXPECT_EQ(pf.Box().y_min, kSole.y_min);
  EXPECT_EQ(pf.Box().y_max, kSole.y_max);
  // Turning back (heel down) about the same line cuts nothing more.
  EXPECT_FALSE(RunPivot(pf, -w_S, {0.016, -0.01}, 600.0, 3 * ticks, config));
  EXPECT_NEAR(pf.Box().x_max, 0.016 - config.edge_margin_m, 1e-12);

  // A line behind the centre (the heel over a drop) keeps the toe side; a
  // roll about a line across y cuts y the same way.
  pf.Reset(kSole);
  EXPECT_TRUE(RunPivot(pf, {0.0, -1.0, 0.0}, {-0.05, 0.0}, 600.0, ticks + 1, config));
  EXPECT_NEAR(pf.Box().x_min, -0.05 + config.edge_margin_m, 1e-12);
  EXPECT_EQ(pf.Box().x_max, kSole.x_max);
  EXPECT_TRUE(RunPivot(pf, {1.0, 0.0, 0.0}, {0.0, 0.02}, 600.0, ticks + 1, config));
  EXPECT_NEAR(pf.Box().y_max, 0.02 - config.edge_margin_m, 1e-12);
  EXPECT_EQ(pf.Box().y_min, kSole.y_min);
}

TEST(BehaviourPartialFoothold, TheSameEdgeFoundAgainKeepsTheSideKeptFirst) {
  // The 1 cm box's near edge under the sole's centre (x = 0.55 m, seed 1,
  // session 19): the sole turned toe down about it twice in 20 ms, the
  // measured CoP at -0.0000 and then +0.0004. The first cut keeps the toe
  // side (the line is not ahead of the centre); the second, on the other
  // side of the centre by 0.4 mm, used to cut the toe side too and leave
  // [+0.010, +0.050]. Now it keeps the toe side as the first did.
  PartialFoothold pf;
  pf.Reset(kSole);
  const PartialFootholdConfig config;
  const int ticks = static_cast<int>(std::ceil(config.pivot_time_s / kDt));
  const Eigen::Vector3d w_S(0.0, 1.55, 0.0);
  ASSERT_TRUE(RunPivot(pf, w_S, {-0.0, -0.06}, 260.0, ticks + 1, config));
  EXPECT_NEAR(pf.Box().x_min, config.edge_margin_m, 1e-12);
  EXPECT_EQ(pf.Box().x_max, kSole.x_max);
  EXPECT_TRUE(RunPivot(pf, w_S, {0.0004, -0.06}, 260.0, ticks + 1, config));
  EXPECT_NEAR(pf.Box().x_min, 0.0004 + config.edge_margin_m, 1e-12);
  EXPECT_EQ(pf.Box().x_max, kSole.x_max);
  // The first line stays the anchor: one creeping across the centre
  // (+0.009) is still that edge, and still cuts the heel side.
  EXPECT_TRUE(RunPivot(pf, w_S, {0.009, -0.06}, 260.0, ticks + 1, config));
  EXPECT_NEAR(pf.Box().x_min, 0.009 + config.edge_margin_m, 1e-12);
  EXPECT_EQ(pf.Box().x_max, kSole.x_max);
  // An edge 7 cm ahead is another one, decided by where it is: ahead of
  // the centre, so the toe side beyond it goes.
  EXPECT_TRUE(RunPivot(pf, w_S, {0.07, -0.06}, 260.0, ticks + 1, config));
  EXPECT_NEAR(pf.Box().x_max, 0.07 - config.edge_margin_m, 1e-12);
  // A new stance forgets the edge: the line at -0.0000 cut the heel side,
  // and after a Reset the one at +0.0004 is decided afresh (the toe side).
  pf.Reset(kSole);
  ASSERT_TRUE(RunPivot(pf, w_S, {-0.0, -0.06}, 260.0, ticks + 1, config));
  pf.Reset(kSole);
  EXPECT_TRUE(RunPivot(pf, w_S, {0.0004, -0.06}, 260.0, ticks + 1, config));
  EXPECT_NEAR(pf.Box().x_max, 0.0004 - config.edge_margin_m, 1e-12);
  EXPECT_EQ(pf.Box().x_min, kSole.x_min);
}

TEST(BehaviourPartialFoothold, TurningAboutTheSolesOwnEdgeOrBrieflyOrUnloadedCutsNothing) {
  const PartialFootholdConfig config;
  const int ticks = static_cast<int>(std::ceil(config.pivot_time_s / kDt));
  PartialFoothold pf;
  pf.Reset(kSole);
  // A heel landing rolling flat: the line is the heel edge itself.
  EXPECT_FALSE(RunPivot(pf, {0.0, 1.5, 0.0}, {kSole.x_min + 0.01, 0.0}, 600.0, 5 * ticks, config));
  // A toe roll at the toe edge.
  EXPECT_FALSE(RunPivot(pf, {0.0, -1.5, 0.0}, {kSole.x_max - 0.02, 0.0}, 600.0, 5 * ticks, config));
  // Slower than the rate, or too light a sole, or bad numbers.
  EXPECT_FALSE(RunPivot(pf, {0.0, 0.5 * config.pivot_rate_rad_per_s, 0.0}, {0.02, 0.0}, 600.0, 5 * ticks, config));
  EXPECT_FALSE(RunPivot(pf, {0.0, 1.5, 0.0}, {0.02, 0.0}, 0.5 * config.min_force_N, 5 * ticks, config));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(RunPivot(pf, {0.0, nan, 0.0}, {0.02, 0.0}, 600.0, 5 * ticks, config));
  EXPECT_FALSE(RunPivot(pf, {0.0, 1.5, 0.0}, {nan, 0.0}, 600.0, 5 * ticks, config));
  // A vibration: the rate flips sign every tick, never turning one way for pivot_time_s.
  for (int i = 0; i < 10 * ticks; ++i) {
    EXPECT_FALSE(pf.UpdatePivot({0.0, i % 2 == 0 ? 1.5 : -1.5, 0.0}, {0.02, 0.0}, 600.0, kDt, config));
  }
  // A pause restarts the timer.
  EXPECT_FALSE(RunPivot(pf, {0.0, 1.5, 0.0}, {0.02, 0.0}, 600.0, ticks - 1, config));
  EXPECT_FALSE(RunPivot(pf, {0.0, 0.0, 0.0}, {0.02, 0.0}, 600.0, 1, config));
  EXPECT_FALSE(RunPivot(pf, {0.0, 1.5, 0.0}, {0.02, 0.0}, 600.0, ticks - 1, config));
  // Switched off.
  PartialFootholdConfig off = config;
  off.pivot_rate_rad_per_s = 0.0;
  EXPECT_FALSE(RunPivot(pf, {0.0, 1.5, 0.0}, {0.02, 0.0}, 600.0, 5 * ticks, off));
  off = config;
  off.enabled = false;
  EXPECT_FALSE(RunPivot(pf, {0.0, 1.5, 0.0}, {0.02, 0.0}, 600.0, 5 * ticks, off));
  EXPECT_FALSE(pf.Shrunk());
  // The rule on again: a turn long enough cuts.
  EXPECT_TRUE(RunPivot(pf, {0.0, 1.5, 0.0}, {0.02, 0.0}, 600.0, ticks + 1, config));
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
