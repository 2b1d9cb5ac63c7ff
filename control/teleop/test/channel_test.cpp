// SHA-256 against FIPS 180-4's examples, HMAC-SHA256 against RFC 4231, the
// message round trip, and every way TeleopChannel drops a datagram (each
// counted), the stream stopping, and no allocation in Receive.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "control/teleop/channel.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::teleop {
namespace {

std::string Hex(const uint8_t* d, std::size_t n) {
  std::string s;
  char buf[3];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", d[i]);
    s += buf;
  }
  return s;
}
std::string Sha(const std::string& m) {
  const Sha256Digest d = Sha256::Hash(reinterpret_cast<const uint8_t*>(m.data()), m.size());
  return Hex(d.data(), d.size());
}
std::string Hmac(const std::vector<uint8_t>& key, const std::string& m) {
  HmacSha256 h(key.data(), key.size());
  const Sha256Digest d = h.Compute(reinterpret_cast<const uint8_t*>(m.data()), m.size());
  return Hex(d.data(), d.size());
}

TEST(TeleopSha256, Fips180Examples) {
  EXPECT_EQ(Sha("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // One million 'a', fed in uneven pieces (the streaming path across blocks).
  Sha256 h;
  const std::string piece(997, 'a');
  std::size_t left = 1000000;
  while (left > 0) {
    const std::size_t n = left < piece.size() ? left : piece.size();
    h.Update(reinterpret_cast<const uint8_t*>(piece.data()), n);
    left -= n;
  }
  Sha256Digest d;
  h.Final(d);
  EXPECT_EQ(Hex(d.data(), d.size()), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(TeleopHmac, Rfc4231TestCases) {
  EXPECT_EQ(Hmac(std::vector<uint8_t>(20, 0x0b), "Hi There"),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
  EXPECT_EQ(Hmac({'J', 'e', 'f', 'e'}, "what do ya want for nothing?"),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
  EXPECT_EQ(Hmac(std::vector<uint8_t>(20, 0xaa), std::string(50, '\xdd')),
            "773ea91e36800e46854db8ebd09181a72959098b3ef8c122d9635514ced565fe");
  std::vector<uint8_t> key4;
  for (int i = 1; i <= 25; ++i) key4.push_back(static_cast<uint8_t>(i));
  EXPECT_EQ(Hmac(key4, std::string(50, '\xcd')),
            "82558a389a443c0ea4cc819899f2083a85f0faa3e578f8077a2e3ff46729665b");
  // Test case 5: the tag truncated to 128 bits.
  EXPECT_EQ(Hmac(std::vector<uint8_t>(20, 0x0c), "Test With Truncation").substr(0, 32),
            "a3b6167473100ee06e0c796c2955552b");
  const std::vector<uint8_t> long_key(131, 0xaa);  // longer than the block: hashed first
  EXPECT_EQ(Hmac(long_key, "Test Using Larger Than Block-Size Key - Hash Key First"),
            "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");
  EXPECT_EQ(Hmac(long_key,
                 "This is a test using a larger than block-size key and a larger than block-size data. "
                 "The key needs to be hashed before being used by the HMAC algorithm."),
            "9b09ffa71b942fcb27635fbcd5b0e944bfdc63644f0713938a7f51535c3a35e2");
}

const uint8_t kKey[] = "teleop test key, 32 bytes long!";

HumanMotionFrame StandingFrame(double t) {
  HumanMotionFrame f;
  f.time_s = t;
  f.p_W_pelvis = {0.0, 0.0, 0.95};
  f.p_W_left_foot = {0.0, 0.1, 0.08};
  f.p_W_right_foot = {0.0, -0.1, 0.08};
  f.p_W_com = {0.0, 0.0, 0.9};
  f.q_parent_child[Index(HumanJoint::kLeftElbow)] = QuaternionFromEulerYxz(-0.7, 0.0, 0.0);
  f.q_parent_child[Index(HumanJoint::kRightShoulder)] = QuaternionFromEulerYxz(-0.3, -0.4, 0.2);
  return f;
}

struct Fixture {
  ChannelConfig config;
  HmacSha256 mac{kKey, sizeof kKey - 1};
  TeleopChannel channel{config, kKey, sizeof kKey - 1};
  MessageBuffer buffer{};
  uint64_t sequence = 1;
  Verdict Send(const HumanMotionFrame& f, double now) {
    EncodeMessage(f, sequence++, mac, buffer);
    return channel.Receive(buffer.data(), buffer.size(), now);
  }
};

TEST(TeleopMessage, RoundTripKeepsEveryFieldToFloatPrecision) {
  Fixture fx;
  const HumanMotionFrame sent = StandingFrame(1.25);
  ASSERT_EQ(fx.Send(sent, 0.0), Verdict::kAccepted);
  const HumanMotionFrame& got = fx.channel.Latest();
  EXPECT_NEAR(got.time_s, 1.25, 1e-6);
  for (int j = 0; j < kNumHumanJoints; ++j) {
    EXPECT_LT(got.q_parent_child[j].angularDistance(sent.q_parent_child[j]), 1e-6) << kHumanJointNames[j];
  }
  EXPECT_LT((got.p_W_left_foot - sent.p_W_left_foot).norm(), 1e-6);
  EXPECT_LT((got.p_W_com - sent.p_W_com).norm(), 1e-6);
  EXPECT_NEAR(EulerYxz(got.q_parent_child[Index(HumanJoint::kRightShoulder)]).y(), -0.4, 1e-6);
  EXPECT_EQ(fx.channel.LatestSequence(), 1u);
}

TEST(TeleopChannel, WrongKeyIsDroppedAndCounted) {
  Fixture fx;
  const uint8_t other[] = "not the key";
  HmacSha256 wrong(other, sizeof other - 1);
  EncodeMessage(StandingFrame(0.1), 1, wrong, fx.buffer);
  EXPECT_EQ(fx.channel.Receive(fx.buffer.data(), fx.buffer.size(), 0.0), Verdict::kBadTag);
  EXPECT_FALSE(fx.channel.HasFrame());
  // A bit flipped after signing, and a flipped tag bit, are forgeries too.
  EncodeMessage(StandingFrame(0.2), 2, fx.mac, fx.buffer);
  fx.buffer[100] ^= 0x10;
  EXPECT_EQ(fx.channel.Receive(fx.buffer.data(), fx.buffer.size(), 0.0), Verdict::kBadTag);
  EncodeMessage(StandingFrame(0.3), 3, fx.mac, fx.buffer);
  fx.buffer[kMessageBytes - 1] ^= 0x01;
  EXPECT_EQ(fx.channel.Receive(fx.buffer.data(), fx.buffer.size(), 0.0), Verdict::kBadTag);
  EXPECT_EQ(fx.channel.Counters().bad_tag, 3u);
  // The forged sequence numbers did not advance the window: 1 is still new.
  EncodeMessage(StandingFrame(0.4), 1, fx.mac, fx.buffer);
  EXPECT_EQ(fx.channel.Receive(fx.buffer.data(), fx.buffer.size(), 0.0), Verdict::kAccepted);
}

TEST(TeleopChannel, ReplayedAndTooOldSequencesAreDropped) {
  Fixture fx;
  EncodeMessage(StandingFrame(0.01), 10, fx.mac, fx.buffer);
  const MessageBuffer first = fx.buffer;
  EXPECT_EQ(fx.channel.Receive(first.data(), first.size(), 0.0), Verdict::kAccepted);
  EXPECT_EQ(fx.channel.Receive(first.data(), first.size(), 0.1), Verdict::kReplayed);
  EncodeMessage(StandingFrame(0.02), 200, fx.mac, fx.buffer);
  EXPECT_EQ(fx.channel.Receive(fx.buffer.data(), fx.buffer.size(), 0.2), Verdict::kAccepted);
  EncodeMessage(StandingFrame(0.03), 100, fx.mac, fx.buffer);  // 100 behind: outside the window
  EXPECT_EQ(fx.channel.Receive(fx.buffer.data(), fx.buffer.size(), 0.3), Verdict::kReplayed);
  EXPECT_EQ(fx.channel.Counters().replayed, 2u);
  // Inside the window but with an older sample time: out of order.
  EncodeMessage(StandingFrame(0.015), 199, fx.mac, fx.buffer);
  EXPECT_EQ(fx.channel.Receive(fx.buffer.data(), fx.buffer.size(), 0.4), Verdict::kOutOfOrder);
  EXPECT_EQ(fx.channel.Counters().out_of_order, 1u);
  EXPECT_NEAR(fx.channel.Latest().time_s, 0.02, 1e-9);
}

TEST(TeleopChannel, OutOfRangeAndNonFiniteAreDropped) {
  Fixture fx;
  ASSERT_EQ(fx.Send(StandingFrame(0.01), 0.0), Verdict::kAccepted);
  HumanMotionFrame bent = StandingFrame(0.02);
  bent.q_parent_child[Index(HumanJoint::kLeftKnee)] = QuaternionFromEulerYxz(3.0, 0.0, 0.0);  // > 2.8
  EXPECT_EQ(fx.Send(bent, 0.1), Verdict::kOutOfRange);
  HumanMotionFrame spine = StandingFrame(0.03);
  spine.q_parent_child[Index(HumanJoint::kT9T8)] = QuaternionFromEulerYxz(0.0, 1.0, 0.0);
  EXPECT_EQ(fx.Send(spine, 0.2), Verdict::kOutOfRange);
  HumanMotionFrame scaled = StandingFrame(0.04);
  scaled.q_parent_child[0].coeffs() *= 1.2;  // not a unit quaternion
  EXPECT_EQ(fx.Send(scaled, 0.3), Verdict::kOutOfRange);
  HumanMotionFrame flying = StandingFrame(0.05);
  flying.p_W_left_foot.z() = 2.0;
  EXPECT_EQ(fx.Send(flying, 0.4), Verdict::kOutOfRange);
  HumanMotionFrame nan = StandingFrame(0.06);
  nan.q_parent_child[Index(HumanJoint::kRightElbow)].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fx.Send(nan, 0.5), Verdict::kNonFinite);
  HumanMotionFrame inf = StandingFrame(0.07);
  inf.p_W_com.y() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fx.Send(inf, 0.6), Verdict::kNonFinite);
  EXPECT_EQ(fx.channel.Counters().out_of_range, 4u);
  EXPECT_EQ(fx.channel.Counters().non_finite, 2u);
  EXPECT_EQ(fx.channel.Counters().accepted, 1u);
  EXPECT_NEAR(fx.channel.Latest().time_s, 0.01, 1e-9);  // the bad ones changed nothing
}

TEST(TeleopChannel, MalformedDatagramsAreDropped) {
  Fixture fx;
  EncodeMessage(StandingFrame(0.01), 1, fx.mac, fx.buffer);
  EXPECT_EQ(fx.channel.Receive(fx.buffer.data(), 100, 0.0), Verdict::kWrongSize);
  EXPECT_EQ(fx.channel.Receive(nullptr, kMessageBytes, 0.0), Verdict::kWrongSize);
  MessageBuffer bad = fx.buffer;
  bad[0] = 'X';
  EXPECT_EQ(fx.channel.Receive(bad.data(), bad.size(), 0.0), Verdict::kBadHeader);
  bad = fx.buffer;
  bad[4] = 7;  // version
  EXPECT_EQ(fx.channel.Receive(bad.data(), bad.size(), 0.0), Verdict::kBadHeader);
  EXPECT_EQ(fx.channel.Counters().wrong_size, 2u);
  EXPECT_EQ(fx.channel.Counters().bad_header, 2u);
  EXPECT_EQ(fx.channel.Counters().Dropped(), 4u);
}

TEST(TeleopChannel, RateLimitDropsTheExcess) {
  Fixture fx;
  // 40 messages within 10 ms: the burst (5) plus 250 Hz * 10 ms = 2.5 tokens pass.
  int accepted = 0;
  for (int i = 0; i < 40; ++i) {
    if (fx.Send(StandingFrame(0.001 * (i + 1)), 0.00025 * i) == Verdict::kAccepted) ++accepted;
  }
  EXPECT_EQ(accepted, 7);
  EXPECT_EQ(fx.channel.Counters().rate_limited, 33u);
  // At the configured rate, nothing is dropped.
  Fixture paced;
  for (int i = 0; i < 500; ++i) {
    EXPECT_EQ(paced.Send(StandingFrame(0.004 * (i + 1)), 0.004 * i), Verdict::kAccepted) << i;
  }
}

TEST(TeleopChannel, StreamStoppingMakesItStaleUntilTheNextMessage) {
  Fixture fx;
  EXPECT_FALSE(fx.channel.Fresh());
  ASSERT_EQ(fx.Send(StandingFrame(0.01), 1.0), Verdict::kAccepted);
  fx.channel.Update(1.2);
  EXPECT_TRUE(fx.channel.Fresh());
  fx.channel.Update(1.3);  // 0.3 s > 0.25 s
  EXPECT_FALSE(fx.channel.Fresh());
  fx.channel.Update(2.0);
  EXPECT_EQ(fx.channel.Counters().stream_timeouts, 1u);  // one outage, counted once
  ASSERT_EQ(fx.Send(StandingFrame(0.02), 2.1), Verdict::kAccepted);
  EXPECT_TRUE(fx.channel.Fresh());
}

TEST(TeleopChannel, ReceiveAllocatesNothing) {
  Fixture fx;
  std::vector<MessageBuffer> messages(50);
  for (int i = 0; i < 50; ++i) EncodeMessage(StandingFrame(0.004 * (i + 1)), i + 1, fx.mac, messages[i]);
  wbc::testing::AllocationCounter counter;
  int accepted = 0;
  for (int i = 0; i < 50; ++i) {
    accepted += fx.channel.Receive(messages[i].data(), messages[i].size(), 0.004 * i) == Verdict::kAccepted;
    fx.channel.Update(0.004 * i);
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_EQ(accepted, 50);
}

}  // namespace
}  // namespace wbc::teleop
