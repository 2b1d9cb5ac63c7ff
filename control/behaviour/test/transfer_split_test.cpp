// The double support's weight split from the CMP (transfer_split.hpp): the
// share from the CMP's place between the soles, and when it applies.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/behaviour/transfer_split.hpp"

namespace wbc::behaviour {
namespace {

const Eigen::Vector2d kLeft(0.175, 0.1), kRight(0.0, -0.1);

std::array<FootContact, 2> Contacts(double ramp_left, double ramp_right) {
  std::array<FootContact, 2> c{};
  c[0].ramp = ramp_left;
  c[1].ramp = ramp_right;
  return c;
}

TEST(BehaviourTransferSplit, TheShareIsTheCmpsPlaceAlongTheLineBetweenTheSoles) {
  EXPECT_NEAR(LeftShareAt(kLeft, kLeft, kRight), 1.0, 1e-12);
  EXPECT_NEAR(LeftShareAt(kRight, kLeft, kRight), 0.0, 1e-12);
  EXPECT_NEAR(LeftShareAt(0.5 * (kLeft + kRight), kLeft, kRight), 0.5, 1e-12);
  EXPECT_NEAR(LeftShareAt(kRight + 0.25 * (kLeft - kRight), kLeft, kRight), 0.25, 1e-12);
  // Off the line: only its projection counts.
  const Eigen::Vector2d d = kLeft - kRight, normal(-d.y(), d.x());
  EXPECT_NEAR(LeftShareAt(kRight + 0.3 * d + 0.5 * normal, kLeft, kRight), 0.3, 1e-12);
  // Beyond a sole: that sole carries it all.
  EXPECT_EQ(LeftShareAt(kLeft + d, kLeft, kRight), 1.0);
  EXPECT_EQ(LeftShareAt(kRight - d, kLeft, kRight), 0.0);
  // Coincident soles, or a point that is not a number: half each.
  EXPECT_EQ(LeftShareAt(kLeft, kLeft, kLeft), 0.5);
  EXPECT_EQ(LeftShareAt(Eigen::Vector2d(std::nan(""), 0.0), kLeft, kRight), 0.5);
}

TEST(BehaviourTransferSplit, ALandingSoleIsLeftToItsRampUntilTheRampIsFull) {
  TransferSplit s;
  const Eigen::Vector2d cmp = kRight + 0.2 * (kLeft - kRight);
  // Standing start: both full, on at once.
  TransferSplitOutput o = s.Update(StepPhase::kDoubleSupport, kStepStart, Contacts(1.0, 1.0), cmp, kLeft, kRight);
  EXPECT_TRUE(o.enabled);
  EXPECT_NEAR(o.share_left, 0.2, 1e-12);
  // The trailing sole's unloading ramp keeps it on.
  o = s.Update(StepPhase::kDoubleSupport, 0, Contacts(0.4, 1.0), cmp, kLeft, kRight);
  EXPECT_TRUE(o.enabled);
  // Single support: off.
  std::array<FootContact, 2> swing = Contacts(0.0, 1.0);
  swing[0].mode = ContactMode::kSwing;
  EXPECT_FALSE(s.Update(StepPhase::kSingleSupport, kLiftOff, swing, cmp, kLeft, kRight).enabled);
  // The heel strike: off while the landing ramp fills, also past the event's tick.
  EXPECT_FALSE(s.Update(StepPhase::kDoubleSupport, kHeelStrikeOnTime, Contacts(0.0, 1.0), cmp, kLeft, kRight).enabled);
  EXPECT_FALSE(s.Armed());
  EXPECT_FALSE(s.Update(StepPhase::kDoubleSupport, 0, Contacts(0.5, 1.0), cmp, kLeft, kRight).enabled);
  EXPECT_FALSE(s.Update(StepPhase::kDoubleSupport, 0, Contacts(0.998, 1.0), cmp, kLeft, kRight).enabled);
  // Full: on, and it stays on while the other sole unloads.
  EXPECT_TRUE(s.Update(StepPhase::kDoubleSupport, 0, Contacts(1.0, 1.0), cmp, kLeft, kRight).enabled);
  EXPECT_TRUE(s.Update(StepPhase::kDoubleSupport, 0, Contacts(1.0, 0.3), cmp, kLeft, kRight).enabled);
  // Early and late heel strikes disarm it as well.
  for (std::uint32_t strike : {static_cast<std::uint32_t>(kHeelStrikeEarly), static_cast<std::uint32_t>(kHeelStrikeLate)}) {
    TransferSplit t;
    EXPECT_FALSE(t.Update(StepPhase::kDoubleSupport, strike, Contacts(1.0, 0.0), cmp, kLeft, kRight).enabled);
  }
  // A non-finite CMP asks for nothing.
  TransferSplit u;
  EXPECT_FALSE(u.Update(StepPhase::kDoubleSupport, 0, Contacts(1.0, 1.0),
                        Eigen::Vector2d(std::numeric_limits<double>::infinity(), 0.0), kLeft, kRight)
                   .enabled);
  // Reset: a standing start again.
  s.Update(StepPhase::kDoubleSupport, kHeelStrikeOnTime, Contacts(0.0, 1.0), cmp, kLeft, kRight);
  s.Reset();
  EXPECT_TRUE(s.Armed());
}

}  // namespace
}  // namespace wbc::behaviour
