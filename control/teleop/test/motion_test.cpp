// The synthetic motion (shape of each segment, steps counted, every sample
// passes the channel's validation) and the motion file (round trip, errors
// with line numbers).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "control/teleop/channel.hpp"
#include "control/teleop/motion_file.hpp"
#include "control/teleop/synthetic_motion.hpp"

namespace wbc::teleop {
namespace {

SyntheticMotion SlidesMotion() {
  SyntheticMotion m;
  EXPECT_TRUE(m.Add({MotionSegmentKind::kStill, 1.0, 1, 0.0}));
  EXPECT_TRUE(m.Add({MotionSegmentKind::kWave, 4.0, 3, 0.0}));
  EXPECT_TRUE(m.Add({MotionSegmentKind::kSquat, 6.0, 2, 0.25}));
  EXPECT_TRUE(m.Add({MotionSegmentKind::kArmsUp, 4.0, 1, 0.0}));
  EXPECT_TRUE(m.Add({MotionSegmentKind::kSteps, 4.8, 4, 0.25}));
  EXPECT_TRUE(m.Add({MotionSegmentKind::kStill, 1.0, 1, 0.0}));
  return m;
}

double Angle(const HumanMotionFrame& f, HumanJoint j, int axis) {
  return EulerYxz(f.q_parent_child[static_cast<std::size_t>(Index(j))])[axis];
}

TEST(TeleopSyntheticMotion, SegmentsHaveTheirShape) {
  const SyntheticMotion m = SlidesMotion();
  EXPECT_NEAR(m.Duration(), 20.8, 1e-12);
  // Waving: the right arm is up to the side mid-segment.
  EXPECT_LT(Angle(m.Frame(3.0), HumanJoint::kRightShoulder, 1), -1.2);
  EXPECT_NEAR(Angle(m.Frame(0.5), HumanJoint::kRightShoulder, 1), -0.1, 1e-9);
  // Squats: the pelvis is 0.25 m lower at the bottom of each.
  EXPECT_NEAR(m.Frame(5.0 + 1.5).p_W_pelvis.z(), 0.95 - 0.25, 1e-9);
  EXPECT_NEAR(m.Frame(5.0 + 4.5).p_W_pelvis.z(), 0.95 - 0.25, 1e-9);
  EXPECT_NEAR(m.Frame(5.0 + 3.0).p_W_pelvis.z(), 0.95, 1e-9);
  // Arms up.
  EXPECT_NEAR(Angle(m.Frame(11.0 + 2.0), HumanJoint::kLeftShoulder, 0), -2.6, 1e-9);
  // Four steps of 0.25 m: the feet end side by side 0.75 m ahead.
  const HumanMotionFrame end = m.Frame(m.Duration());
  EXPECT_NEAR(end.p_W_left_foot.x(), 0.75, 1e-9);
  EXPECT_NEAR(end.p_W_right_foot.x(), 0.75, 1e-9);
  EXPECT_EQ(m.StepsCompletedBy(m.Duration()), 4);
  EXPECT_EQ(m.StepsCompletedBy(15.0 + 1.3), 1);
  // Mid first step: the left foot is up, the CoM over the right foot's side.
  const HumanMotionFrame mid = m.Frame(15.0 + 0.6);
  EXPECT_GT(mid.p_W_left_foot.z(), 0.08 + 0.04);
  EXPECT_LT(mid.p_W_com.y(), -0.05);
}

TEST(TeleopSyntheticMotion, EverySamplePassesTheChannel) {
  SyntheticMotion m = SlidesMotion();
  EXPECT_TRUE(m.Add({MotionSegmentKind::kReachForward, 4.0, 1, 0.15}));
  const uint8_t key[] = "k";
  HmacSha256 mac(key, 1);
  ChannelConfig config;
  TeleopChannel channel(config, key, 1);
  MessageBuffer buffer{};
  const int n = static_cast<int>(m.Duration() * 100.0);
  for (int k = 1; k <= n; ++k) {
    HumanMotionFrame f = m.Frame(k / 100.0);
    EncodeMessage(f, static_cast<uint64_t>(k), mac, buffer);
    ASSERT_EQ(channel.Receive(buffer.data(), buffer.size(), k / 100.0), Verdict::kAccepted) << "t " << k / 100.0;
  }
  // The reach takes the CoM 0.15 m ahead of the ankles.
  EXPECT_NEAR(m.Frame(20.8 + 2.0).p_W_com.x() - m.Frame(20.8 + 2.0).p_W_left_foot.x(), 0.15, 1e-9);
}

TEST(TeleopMotionFile, RoundTripKeepsTheSamples) {
  const SyntheticMotion m = SlidesMotion();
  std::vector<HumanMotionFrame> frames;
  for (int k = 0; k < 50; ++k) frames.push_back(m.Frame(2.0 + 0.37 * k));
  std::vector<HumanMotionFrame> read;
  std::string error;
  ASSERT_TRUE(ParseMotionText(MotionText(frames, "test"), read, error)) << error;
  ASSERT_EQ(read.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_NEAR(read[k].time_s, frames[k].time_s, 1e-6);
    for (int j = 0; j < kNumHumanJoints; ++j) {
      EXPECT_LT(read[k].q_parent_child[j].angularDistance(frames[k].q_parent_child[j]), 1e-7);
    }
    EXPECT_LT((read[k].p_W_com - frames[k].p_W_com).norm(), 1e-8);
    EXPECT_LT((read[k].p_W_right_foot - frames[k].p_W_right_foot).norm(), 1e-8);
  }
}

TEST(TeleopMotionFile, ErrorsNameTheLine) {
  std::vector<HumanMotionFrame> frames{HumanMotionFrame{}};
  frames[0].time_s = 0.5;
  const std::string good = MotionText(frames);
  std::vector<HumanMotionFrame> read;
  std::string error;
  EXPECT_FALSE(ParseMotionText("", read, error));
  EXPECT_NE(error.find("header"), std::string::npos) << error;
  EXPECT_FALSE(ParseMotionText("wbc-teleop-motion 2\n", read, error));
  EXPECT_NE(error.find("line 1"), std::string::npos) << error;
  const std::string line = good.substr(good.rfind("0.500000"));
  EXPECT_FALSE(ParseMotionText(good + line, read, error));  // same time twice
  EXPECT_NE(error.find("line 4: time"), std::string::npos) << error;
  EXPECT_FALSE(ParseMotionText(good + "1.0 2.0 3.0\n", read, error));
  EXPECT_NE(error.find("line 4: expected 105 numbers, found 3"), std::string::npos) << error;
  std::string with_nan = line;
  with_nan.replace(0, 8, "0.600000");
  with_nan.replace(with_nan.find(" 1"), 2, " nan");
  EXPECT_FALSE(ParseMotionText(good + with_nan, read, error));
  EXPECT_NE(error.find("line 4: column 2 is not finite"), std::string::npos) << error;
  EXPECT_FALSE(ParseMotionText(good + "0.7 abc\n", read, error));
  EXPECT_NE(error.find("not a number"), std::string::npos) << error;
  EXPECT_FALSE(LoadMotionFile("/nonexistent/motion.txt", read, error));
  EXPECT_NE(error.find("/nonexistent/motion.txt: cannot open"), std::string::npos) << error;
  ASSERT_TRUE(ParseMotionText(good, read, error)) << error;
  EXPECT_EQ(read.size(), 1u);
}

}  // namespace
}  // namespace wbc::teleop
