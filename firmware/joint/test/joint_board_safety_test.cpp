// The joint board's supervisor: command timeout → damping → disabled, limits,
// bad frames refused and counted (never applied), NaN never at the output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "firmware/joint/test/board_fixture.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::firmware {
namespace {

using testing::ClosedLoop;

JointBoardConfig Config() {
  JointBoardConfig c;
  c.loop_rate_hz = 10000.0f;
  c.command_timeout_s = 0.01f;   // 100 ticks
  c.damping_timeout_s = 0.02f;   // then 200 more ticks
  return c;
}

hal::JointCommand Hold(float q) {
  hal::JointCommand c;
  c.mode = hal::JointMode::kImpedance;
  c.position_rad = q;
  c.stiffness_Nm_per_rad = 200.0f;
  c.damping_Nms_per_rad = 5.0f;
  return c;
}

TEST(JointBoardConfig, RefusesBadConfigurationWithReason) {
  JointBoard board;
  JointBoardConfig c = Config();
  c.loop_rate_hz = 1000.0f;
  EXPECT_EQ(board.Configure(c), ConfigError::kLoopRate);
  c = Config();
  c.position_min_rad = 1.0f;
  c.position_max_rad = -1.0f;
  EXPECT_EQ(board.Configure(c), ConfigError::kLimits);
  c = Config();
  c.mechanism_jacobian = 0.0f;
  EXPECT_EQ(board.Configure(c), ConfigError::kJacobian);
  c = Config();
  c.state_id = c.command_id;
  EXPECT_EQ(board.Configure(c), ConfigError::kIds);
  EXPECT_STREQ(ConfigErrorText(ConfigError::kLoopRate), "loop rate must be within 2000..10000 Hz");
  EXPECT_EQ(board.Configure(Config()), ConfigError::kNone);
  for (float rate : {2000.0f, 5000.0f, 10000.0f}) {
    c = Config();
    c.loop_rate_hz = rate;
    EXPECT_EQ(board.Configure(c), ConfigError::kNone) << rate;
  }
}

TEST(JointBoard, DisabledUntilFirstCommandThenRepliesOncePerCommand) {
  ClosedLoop loop(Config(), {});
  ASSERT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  EXPECT_FALSE(loop.Tick().enabled);
  EXPECT_EQ(loop.board.Mode(), hal::JointMode::kDisabled);
  loop.SendCommand(Hold(0.1f));
  EXPECT_TRUE(loop.Tick().enabled);
  EXPECT_EQ(loop.board.Mode(), hal::JointMode::kImpedance);
  loop.Tick();
  EXPECT_EQ(loop.states_sent, 1);
}

TEST(JointBoard, CommandTimeoutDampsThenDisables) {
  ClosedLoop loop(Config(), {});
  ASSERT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  loop.SendCommand(Hold(0.5f));
  for (int i = 0; i < 100; ++i) loop.Tick();  // the accepting tick, then 99 without a command
  EXPECT_EQ(loop.board.Mode(), hal::JointMode::kImpedance);
  loop.Tick();
  EXPECT_EQ(loop.board.Mode(), hal::JointMode::kDamping);
  EXPECT_EQ(loop.board.Counters().timeouts, 1u);
  for (int i = 0; i < 199; ++i) EXPECT_TRUE(loop.Tick().enabled);
  EXPECT_FALSE(loop.Tick().enabled);
  EXPECT_EQ(loop.board.Mode(), hal::JointMode::kDisabled);
  // A fresh command brings it back.
  loop.SendCommand(Hold(0.0f));
  EXPECT_TRUE(loop.Tick().enabled);
  EXPECT_EQ(loop.board.Mode(), hal::JointMode::kImpedance);
}

TEST(JointBoard, BadFramesAreCountedAndNeverApplied) {
  ClosedLoop loop(Config(), {});
  ASSERT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  loop.SendCommand(Hold(0.0f));
  loop.Tick();
  hal::CanFrame frame;
  hal::JointCommand evil = Hold(1.0f);
  evil.mode = hal::JointMode::kTorque;
  evil.feedforward_torque_Nm = 100.0f;
  // Corrupted.
  (void)protocol::EncodeJointCommand(evil, loop.counter, loop.config.command_id, frame);
  frame.data[4] ^= 0x01;
  loop.board.OnCommandFrame(frame);
  // Foreign (another joint's id).
  (void)protocol::EncodeJointCommand(evil, loop.counter, loop.config.command_id + 1, frame);
  loop.board.OnCommandFrame(frame);
  // Replayed: the counter of the command already accepted.
  (void)protocol::EncodeJointCommand(evil, static_cast<uint8_t>(loop.counter - 1), loop.config.command_id, frame);
  loop.board.OnCommandFrame(frame);
  // Stale: far behind.
  (void)protocol::EncodeJointCommand(evil, static_cast<uint8_t>(loop.counter + 8), loop.config.command_id, frame);
  loop.board.OnCommandFrame(frame);
  // Wrong length.
  (void)protocol::EncodeJointCommand(evil, loop.counter, loop.config.command_id, frame);
  frame.length = 8;
  loop.board.OnCommandFrame(frame);
  // Outside this joint's position limits (inside the protocol's).
  evil.position_rad = 3.0f;
  (void)protocol::EncodeJointCommand(evil, loop.counter, loop.config.command_id, frame);
  loop.board.OnCommandFrame(frame);
  const auto& counters = loop.board.Counters();
  EXPECT_EQ(counters.rejected[protocol::DecodeResult::kBadChecksum], 1u);
  EXPECT_EQ(counters.rejected[protocol::DecodeResult::kWrongId], 1u);
  EXPECT_EQ(counters.rejected[protocol::DecodeResult::kRepeatedCounter], 1u);
  EXPECT_EQ(counters.rejected[protocol::DecodeResult::kCounterJump], 1u);
  EXPECT_EQ(counters.rejected[protocol::DecodeResult::kWrongLength], 1u);
  EXPECT_EQ(counters.rejected[protocol::DecodeResult::kOutOfRange], 1u);
  EXPECT_EQ(counters.rejected.Rejected(), 6u);
  EXPECT_EQ(counters.accepted_commands, 1u);
  loop.Tick();
  EXPECT_EQ(loop.board.Mode(), hal::JointMode::kImpedance);  // none applied
  EXPECT_LT(std::fabs(loop.board.DesiredTorqueNm()), 50.0f);
}

TEST(JointBoard, NonFiniteSensorNeverReachesOutput) {
  ClosedLoop loop(Config(), {});
  ASSERT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  loop.SendCommand(Hold(0.2f));
  loop.Tick();
  hal::JointSensorSample bad = loop.Sample();
  for (int which = 0; which < 4; ++which) {
    hal::JointSensorSample s = bad;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    if (which == 0) s.joint_position_rad = nan;
    if (which == 1) s.joint_velocity_rad_per_s = inf;
    if (which == 2) s.spring_deflection_rad = nan;
    if (which == 3) s.motor_velocity_rad_per_s = -inf;
    hal::CanFrame state;
    bool due = false;
    const hal::ActuatorCommand out = loop.board.Tick(s, state, due);
    EXPECT_FALSE(out.enabled);
    EXPECT_TRUE(std::isfinite(out.motor_torque_Nm));
  }
  EXPECT_EQ(loop.board.Counters().non_finite_events, 4u);
}

TEST(JointBoard, LimitsDampOrDisable) {
  JointBoardConfig c = Config();
  ClosedLoop loop(c, {});
  ASSERT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  loop.SendCommand(Hold(0.0f));
  hal::JointSensorSample s = loop.Sample();
  hal::CanFrame state;
  bool due = false;
  s.joint_position_rad = c.position_max_rad + 0.1f;
  (void)loop.board.Tick(s, state, due);
  EXPECT_EQ(loop.board.Mode(), hal::JointMode::kDamping);
  ASSERT_TRUE(due);
  hal::JointState decoded;
  uint8_t counter = 0;
  ASSERT_EQ(protocol::DecodeJointState(state, c.state_id, decoded, counter), protocol::DecodeResult::kOk);
  EXPECT_TRUE(decoded.fault_bits & hal::kFaultPositionLimit);
  s = loop.Sample();
  s.temperature_C = c.temperature_limit_C + 1.0f;
  EXPECT_FALSE(loop.board.Tick(s, state, due).enabled);
  // Torque limit: a huge stiffness error is clamped to the torque limit.
  loop.SendCommand(Hold(2.0f));
  s = loop.Sample();
  (void)loop.board.Tick(s, state, due);
  EXPECT_FLOAT_EQ(loop.board.DesiredTorqueNm(), c.torque_limit_Nm);
}

TEST(JointBoard, NoHeapInFramesAndTicks) {
  ClosedLoop loop(Config(), {});
  ASSERT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  hal::CanFrame frame;
  const hal::JointCommand command = Hold(0.3f);
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < 2000; ++i) {
    if (i % 10 == 0) {
      (void)protocol::EncodeJointCommand(command, loop.counter, loop.config.command_id, frame);
      loop.counter = static_cast<uint8_t>((loop.counter + 1) & 0xF);
      loop.board.OnCommandFrame(frame);
    }
    loop.Tick();
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_EQ(loop.states_sent, 200);
}

}  // namespace
}  // namespace wbc::firmware
