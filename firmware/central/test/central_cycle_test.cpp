// The central cycle on the virtual robot (simulated time, no sleeping): every
// joint answers, the placeholder holds them, foreign and corrupt state frames
// are counted, a silent joint goes stale and gets damping commands.
#include <gtest/gtest.h>

#include <limits>

#include "firmware/central/central_cycle.hpp"
#include "firmware/central/virtual_robot.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::central {
namespace {

protocol::CanConfig TwoBuses() {
  protocol::CanConfig config;
  protocol::CanBusConfig a{"a", {}, 1000.0, 20e-6, {{"j0", 0x101, 0x181, {}}, {"j1", 0x102, 0x182, {}}}, {}};
  protocol::CanBusConfig b{"b", {}, 500.0, 20e-6,
                           {{"j2", 0x101, 0x181, {}}, {"j3", 0x102, 0x182, {}}, {"j4", 0x103, 0x183, {}}}, {}};
  config.buses = {a, b};
  return config;
}

struct Rig {
  Rig() : config(TwoBuses()), robot(config), controller(200.0f, 5.0f), cycle(config, robot.CentralBuses(), controller) {}
  void Run(int cycles) {
    for (int c = 0; c < cycles; ++c) {
      t_ns += 1000000;
      robot.AdvanceTo(t_ns);
      cycle.RunCycle();
    }
  }
  protocol::CanConfig config;
  VirtualRobot robot;
  PlaceholderHoldController controller;
  CentralCycle cycle;
  uint64_t t_ns = 0;
};

TEST(CentralCycle, AllJointsAnswerAndAreHeld) {
  Rig rig;
  rig.Run(200);
  const auto& s = rig.cycle.Statistics();
  EXPECT_EQ(s.cycles, 200u);
  // Bus a at 1 kHz: 2 joints every cycle; bus b at 500 Hz: 3 joints every other cycle.
  EXPECT_EQ(s.commands_sent, 200u * 2u + 100u * 3u);
  EXPECT_EQ(s.send_failures, 0u);
  // Each command is answered; the first cycle has nothing to read yet.
  EXPECT_GE(s.states_accepted, 199u * 2u + 99u * 3u);
  EXPECT_EQ(s.states_rejected.Rejected(), 0u);
  for (size_t j = 0; j < 5; ++j) {
    EXPECT_TRUE(rig.cycle.Joints()[j].fresh) << j;
    EXPECT_EQ(rig.cycle.Commands()[j].mode, hal::JointMode::kImpedance);
    EXPECT_EQ(rig.robot.Board(j).Mode(), hal::JointMode::kImpedance);
    EXPECT_EQ(rig.robot.Board(j).Counters().rejected.Rejected(), 0u);
  }
  // Same identifiers on two buses do not mix: joint j2 (bus b, 0x101) is a different board from j0.
  EXPECT_EQ(rig.cycle.JointIndex("j2"), 2);
}

TEST(CentralCycle, ForeignAndCorruptStatesAreCounted) {
  Rig rig;
  rig.Run(10);
  auto& bus = rig.robot.Bus(0);
  auto& rogue = bus.AddNode("rogue");
  hal::JointState fake;
  hal::CanFrame frame;
  (void)protocol::EncodeJointState(fake, 0, 0x1F0, frame);  // nobody's id
  ASSERT_EQ(rogue.Send(frame), hal::CanSendResult::kQueued);
  (void)protocol::EncodeJointState(fake, 0, 0x181, frame);
  frame.data[2] ^= 0x40;  // corrupt
  ASSERT_EQ(rogue.Send(frame), hal::CanSendResult::kQueued);
  rig.Run(5);
  const auto& s = rig.cycle.Statistics();
  EXPECT_EQ(s.unknown_identifiers, 1u);
  EXPECT_EQ(s.states_rejected[protocol::DecodeResult::kWrongId], 1u);
  EXPECT_EQ(s.states_rejected[protocol::DecodeResult::kBadChecksum], 1u);
}

TEST(CentralCycle, SilentJointGoesStaleAndIsDamped) {
  Rig rig;
  rig.Run(10);
  rig.robot.Bus(1).ForceBusOff(rig.robot.BoardNode(3), /*auto_recover=*/false);
  rig.Run(10);
  EXPECT_FALSE(rig.cycle.Joints()[3].fresh);
  EXPECT_EQ(rig.cycle.Commands()[3].mode, hal::JointMode::kDamping);
  EXPECT_TRUE(rig.cycle.Joints()[4].fresh);
  EXPECT_GT(rig.cycle.Statistics().stale_joint_cycles, 0u);
}

TEST(CentralCycle, MitModeFramesBothWays) {
  // A bus of off-the-shelf MIT-mode actuators, played by a test node.
  protocol::CanConfig config;
  config.format = protocol::WireFormat::kMit;
  protocol::MitRanges ranges;
  ranges.slot[protocol::kSlotPosition] = {-4.0f, 4.0f};
  config.buses = {protocol::CanBusConfig{"m", {}, 1000.0, 20e-6, {{"a", 0x01, 0x11, ranges}, {"b", 0x02, 0x12, {}}}, {}}};
  hal::VirtualCanBus bus(hal::CanBitTiming{});
  auto& central_node = bus.AddNode("central");
  auto& motors = bus.AddNode("motors");
  PlaceholderHoldController controller(50.0f, 1.0f);
  CentralCycle cycle(config, {&central_node}, controller);
  uint64_t t = 0;
  for (int c = 0; c < 5; ++c) {
    // The motors answer with their reply frame (id byte = motor id).
    hal::CanFrame reply;
    (void)protocol::EncodeMitReply({0x01, 1.0f, 0.0f, 0.5f}, ranges, 0x11, reply);
    ASSERT_EQ(motors.Send(reply), hal::CanSendResult::kQueued);
    (void)protocol::EncodeMitReply({0x02, -0.5f, 0.0f, 0.0f}, protocol::MitRanges{}, 0x12, reply);
    ASSERT_EQ(motors.Send(reply), hal::CanSendResult::kQueued);
    t += 1000000;
    bus.AdvanceTo(t);
    cycle.RunCycle();
  }
  EXPECT_EQ(cycle.Statistics().states_rejected.Rejected(), 0u);
  EXPECT_NEAR(cycle.Joints()[0].state.position_rad, 1.0f, 8.0f / 65535.0f);
  EXPECT_NEAR(cycle.Joints()[1].state.position_rad, -0.5f, 25.0f / 65535.0f);
  // The commands on the wire are 8-byte MIT frames holding those positions.
  bus.AdvanceTo(t + 1000000);
  hal::CanFrame frame;
  int seen = 0;
  while (motors.Receive(frame)) {
    if (frame.id != 0x01) continue;
    protocol::MitCommand command;
    ASSERT_TRUE(protocol::DecodeMitCommand(frame, ranges, command));
    EXPECT_NEAR(command.position_rad, 1.0f, 2.0f * 8.0f / 65535.0f);
    EXPECT_NEAR(command.kp_Nm_per_rad, 50.0f, 500.0f / 4095.0f);
    ++seen;
  }
  EXPECT_GE(seen, 4);
}

TEST(CentralCycle, NoHeapAfterStartUp) {
  Rig rig;
  rig.Run(5);  // start-up: the placeholder sizes its tables on its first call
  wbc::testing::AllocationCounter counter;
  for (int c = 0; c < 100; ++c) {
    rig.t_ns += 1000000;
    rig.robot.AdvanceTo(rig.t_ns);
    rig.cycle.RunCycle();
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_EQ(rig.cycle.Statistics().send_failures, 0u);
}


// The sensor bus: IMU and both sole F/T boards send their frames; the cycle
// hands what passes every check to the RobotController, counts every
// rejection by reason and never applies a rejected sample.
class RecordingController final : public RobotController {
 public:
  void Compute(const RobotInput& input, std::vector<hal::JointCommand>& commands) override {
    last = input;
    for (auto& c : commands) c = hal::JointCommand{};
  }
  RobotInput last;
};

struct SensorRig {
  static protocol::CanConfig Config() {
    protocol::CanConfig config = TwoBuses();
    protocol::CanBusConfig s{"s", {}, 1000.0, 20e-6, {}, {}};
    protocol::SensorCanEntry imu;
    imu.name = "imu";
    imu.id = 0x0A0;
    protocol::SensorCanEntry lf = imu, rf = imu;
    lf.name = "left_ft", lf.kind = protocol::SensorKind::kForceTorque, lf.sole = 0, lf.id = 0x0B0;
    rf.name = "right_ft", rf.kind = protocol::SensorKind::kForceTorque, rf.sole = 1, rf.id = 0x0B1;
    s.sensors = {imu, lf, rf};
    config.buses.push_back(s);
    return config;
  }
  /// The same buses without the virtual robot's own sensor boards: the test sends the frames.
  static protocol::CanConfig WithoutBoards(protocol::CanConfig config) {
    for (auto& bus : config.buses) bus.sensors.clear();
    return config;
  }
  SensorRig()
      : config(Config()),
        robot(WithoutBoards(config)),
        clock(robot.Bus(0)),
        board(robot.Bus(2).AddNode("sensor boards")),
        cycle(config, robot.CentralBuses(), controller, CentralSensors{}, &clock) {}
  hal::ImuSample Imu(uint64_t t) const {
    hal::ImuSample s;
    s.angular_velocity_I_rad_per_s[0] = 0.01f * static_cast<float>(t % 7000) / 7000.0f;
    s.specific_force_I_m_per_s2[2] = 9.81f;
    s.timestamp_ns = t;
    return s;
  }
  hal::WrenchSample Wrench(uint64_t t, float fz) const {
    hal::WrenchSample w;
    w.force_S_N[2] = fz;
    w.timestamp_ns = t;
    return w;
  }
  /// One cycle: the boards sample 0.9 ms before it, their frames cross the bus, the cycle runs.
  void Cycle(bool send_imu = true, const hal::CanFrame* extra = nullptr) {
    t_ns += 1000000;
    robot.AdvanceTo(t_ns - 900000);
    hal::CanFrame f;
    if (send_imu) {
      protocol::EncodeImuFrame(Imu(t_ns - 900000), imu_counter++, 0x0A0, f);
      (void)board.Send(f);
    }
    protocol::EncodeWrenchFrame(Wrench(t_ns - 900000, 300.0f), ft_counter, 0x0B0, f);
    (void)board.Send(f);
    protocol::EncodeWrenchFrame(Wrench(t_ns - 900000, 310.0f), ft_counter++, 0x0B1, f);
    (void)board.Send(f);
    if (extra != nullptr) (void)board.Send(*extra);
    robot.AdvanceTo(t_ns);
    cycle.RunCycle();
  }
  protocol::CanConfig config;
  VirtualRobot robot;
  hal::VirtualBusClock clock;
  hal::VirtualCanBus::Node& board;
  RecordingController controller;
  CentralCycle cycle;
  uint64_t t_ns = 0;
  uint8_t imu_counter = 0, ft_counter = 0;
};

TEST(CentralCycle, SensorFramesFillTheRobotInput) {
  SensorRig rig;
  for (int c = 0; c < 20; ++c) rig.Cycle();
  const auto& s = rig.cycle.Statistics();
  EXPECT_EQ(s.sensor_frames_accepted, 60u);
  EXPECT_EQ(s.sensor_frames_rejected.Rejected(), 0u);
  EXPECT_EQ(s.unknown_identifiers, 0u);
  const RobotInput& in = rig.controller.last;
  ASSERT_TRUE(in.imu.valid);
  const hal::ImuSample sent = rig.Imu(rig.t_ns - 900000);
  EXPECT_EQ(in.imu.timestamp_ns, sent.timestamp_ns);
  EXPECT_EQ(in.imu.angular_velocity_I_rad_per_s[0], sent.angular_velocity_I_rad_per_s[0]);  // bit for bit
  EXPECT_EQ(in.imu.specific_force_I_m_per_s2[2], 9.81f);
  ASSERT_TRUE(in.sole_wrench[0].valid);
  ASSERT_TRUE(in.sole_wrench[1].valid);
  EXPECT_EQ(in.sole_wrench[0].force_S_N[2], 300.0f);
  EXPECT_EQ(in.sole_wrench[1].force_S_N[2], 310.0f);
  ASSERT_NE(rig.cycle.BusImuReceiver(), nullptr);
  EXPECT_EQ(rig.cycle.BusImuReceiver()->Accepted(), 20u);

  // No heap in the cycle with the sensor frames.
  {
    wbc::testing::AllocationCounter counter;
    for (int c = 0; c < 20; ++c) rig.Cycle();
    EXPECT_EQ(counter.Count(), 0u);
  }

  // Rejections: each counted under its reason, the held sample kept.
  const uint64_t held = rig.controller.last.imu.timestamp_ns;
  hal::CanFrame bad;
  protocol::EncodeImuFrame(rig.Imu(rig.t_ns), rig.imu_counter++, 0x0A0, bad);  // the board's counter goes on
  bad.data[11] ^= 0x01;
  rig.Cycle(false, &bad);
  EXPECT_EQ(s.sensor_frames_rejected[protocol::SensorDecodeResult::kBadChecksum], 1u);
  EXPECT_EQ(rig.controller.last.imu.timestamp_ns, held);
  EXPECT_TRUE(rig.controller.last.imu.valid);  // 1.9 ms old, within max_age
  hal::ImuSample nan = rig.Imu(rig.t_ns);
  nan.specific_force_I_m_per_s2[1] = std::numeric_limits<float>::quiet_NaN();
  protocol::EncodeImuFrame(nan, rig.imu_counter++, 0x0A0, bad);
  rig.Cycle(false, &bad);
  EXPECT_EQ(s.sensor_frames_rejected[protocol::SensorDecodeResult::kNonFinite], 1u);
  EXPECT_EQ(rig.controller.last.imu.timestamp_ns, held);
  hal::ImuSample old = rig.Imu(rig.t_ns - 20000000);  // 20 ms late: delayed on the way
  protocol::EncodeImuFrame(old, rig.imu_counter++, 0x0A0, bad);
  rig.Cycle(false, &bad);
  EXPECT_EQ(s.sensor_frames_rejected[protocol::SensorDecodeResult::kStale], 1u);
  // Three cycles without a good IMU frame: the held sample is past max_age (3 ms).
  EXPECT_FALSE(rig.controller.last.imu.valid);
  bool detected = false;
  for (const FaultEvent& e : rig.cycle.Monitor().Events()) detected = detected || e.kind == FaultKind::kImuInvalid;
  EXPECT_TRUE(detected);
  hal::WrenchSample heavy = rig.Wrench(rig.t_ns + 1000000 - 900000, 5000.0f);  // beyond the 4 kN range
  protocol::EncodeWrenchFrame(heavy, rig.ft_counter, 0x0B0, bad);
  rig.Cycle(true, &bad);  // the good left frame of this cycle comes first; this one repeats its counter
  EXPECT_EQ(s.sensor_frames_rejected[protocol::SensorDecodeResult::kOutOfRange], 1u);
  EXPECT_EQ(rig.controller.last.sole_wrench[0].force_S_N[2], 300.0f);
  bad.id = 0x0C0;  // nobody's
  rig.Cycle(true, &bad);
  EXPECT_EQ(s.unknown_identifiers, 1u);
  EXPECT_EQ(s.states_rejected[protocol::DecodeResult::kWrongId], 1u);
  EXPECT_TRUE(rig.controller.last.imu.valid);  // the stream resumed: in step again
  EXPECT_EQ(s.sensor_frames_rejected.Rejected(), 4u);
}


TEST(CentralCycle, VirtualRobotSensorBoardsFeedTheCycle) {
  const protocol::CanConfig config = SensorRig::Config();
  VirtualRobot robot(config);
  hal::VirtualBusClock clock(robot.Bus(0));
  RecordingController controller;
  CentralCycle cycle(config, robot.CentralBuses(), controller, CentralSensors{}, &clock);
  uint64_t t = 0;
  auto run = [&](int n) {
    for (int c = 0; c < n; ++c) {
      t += 1000000;
      robot.AdvanceTo(t);
      cycle.RunCycle();
    }
  };
  run(50);
  const auto& s = cycle.Statistics();
  EXPECT_GE(s.sensor_frames_accepted, 3u * 49u);
  EXPECT_EQ(s.sensor_frames_rejected.Rejected(), 0u);
  const RobotInput& in = controller.last;
  ASSERT_TRUE(in.imu.valid);
  EXPECT_EQ(in.imu.orientation_WI_xyzw[3], 1.0f);
  EXPECT_EQ(in.imu.specific_force_I_m_per_s2[2], 9.81f);
  EXPECT_LE(t - in.imu.timestamp_ns, 1000000u);  // sent at the period's start, read at its end
  ASSERT_TRUE(in.sole_wrench[1].valid);
  EXPECT_EQ(in.sole_wrench[1].force_S_N[2], 300.0f);
  // The IMU board's frames lost on the bus: invalid once the held sample is
  // older than max_age, detected; back (after one frame to re-synchronise)
  // when they flow again.
  hal::VirtualCanBus::Node* imu = robot.SensorNode("imu");
  ASSERT_NE(imu, nullptr);
  hal::VirtualCanFaults drop;
  drop.drop_probability = 1.0;
  robot.Bus(robot.SensorBusIndex("imu")).SetFaults(*imu, drop);
  run(10);
  EXPECT_FALSE(controller.last.imu.valid);
  EXPECT_TRUE(controller.last.sole_wrench[0].valid);
  bool detected = false;
  for (const FaultEvent& e : cycle.Monitor().Events()) detected = detected || e.kind == FaultKind::kImuInvalid;
  EXPECT_TRUE(detected);
  robot.Bus(robot.SensorBusIndex("imu")).SetFaults(*imu, hal::VirtualCanFaults{});
  run(5);
  EXPECT_TRUE(controller.last.imu.valid);
  EXPECT_EQ(s.sensor_frames_rejected[protocol::SensorDecodeResult::kCounterJump], 1u);
}

}  // namespace
}  // namespace wbc::central
