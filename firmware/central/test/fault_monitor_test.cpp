// The central cycle driving a RobotController on the virtual robot, with the
// fault monitor: a silent board goes stale and is reported once, corrupted
// state frames are rejected and reported, a NaN IMU sample reaches the
// controller flagged invalid, a bus-off controller is reported, a frozen
// reading is reported as a stuck encoder, and nothing is reported while the
// robot is healthy.
#include <gtest/gtest.h>

#include <limits>

#include "firmware/central/central_cycle.hpp"
#include "firmware/central/virtual_robot.hpp"

namespace wbc::central {
namespace {

protocol::CanConfig TwoBuses() {
  protocol::CanConfig config;
  protocol::CanBusConfig a{"a", {}, 1000.0, 20e-6, {{"j0", 0x101, 0x181, {}}, {"j1", 0x102, 0x182, {}}}, {}};
  protocol::CanBusConfig b{"b", {}, 500.0, 20e-6, {{"j2", 0x101, 0x181, {}}, {"j3", 0x102, 0x182, {}}}, {}};
  config.buses = {a, b};
  return config;
}

/// Holds every joint at zero and records what it was given.
class RecordingController final : public RobotController {
 public:
  void Compute(const RobotInput& input, std::vector<hal::JointCommand>& commands) override {
    last_imu_valid = input.imu.valid;
    last_time_ns = input.time_ns;
    health = *input.joint_health;
    for (auto& c : commands) {
      c = hal::JointCommand{};
      c.mode = hal::JointMode::kImpedance;
      c.stiffness_Nm_per_rad = 50.0f;
      c.damping_Nms_per_rad = 2.0f;
    }
  }
  bool last_imu_valid = false;
  uint64_t last_time_ns = 0;
  std::vector<uint8_t> health;
};

class FakeImu final : public hal::Imu {
 public:
  hal::ImuSample Latest() override { return sample; }
  hal::ImuSample sample;
};

struct Rig {
  Rig() : config(TwoBuses()), robot(config), cycle(config, robot.CentralBuses(), controller, Sensors(), nullptr) {}
  CentralSensors Sensors() {
    imu.sample.valid = true;
    imu.sample.specific_force_I_m_per_s2[2] = 9.81f;
    CentralSensors s;
    s.imu = &imu;
    return s;
  }
  void Run(int cycles) {
    for (int c = 0; c < cycles; ++c) {
      t_ns += 1000000;
      robot.AdvanceTo(t_ns);
      cycle.RunCycle();
    }
  }
  size_t Count(FaultKind kind, int subject) const {
    size_t n = 0;
    for (const FaultEvent& e : cycle.Monitor().Events()) n += e.kind == kind && e.subject == subject ? 1u : 0u;
    return n;
  }
  protocol::CanConfig config;
  VirtualRobot robot;
  RecordingController controller;
  FakeImu imu;
  CentralCycle cycle;
  uint64_t t_ns = 0;
};

TEST(CentralFaultMonitor, HealthyRobotRaisesNothing) {
  Rig rig;
  // Under the stuck-encoder window (50 states): the noise-free virtual plants
  // would read as frozen after it (see FrozenReadingIsAStuckEncoder).
  rig.Run(40);
  EXPECT_TRUE(rig.cycle.Monitor().Events().empty());
  EXPECT_TRUE(rig.controller.last_imu_valid);
  EXPECT_EQ(rig.controller.last_time_ns, 39u * 1000000u);  // no clock: cycles x period
  for (uint8_t h : rig.controller.health) EXPECT_EQ(h, kJointHealthy);
}

TEST(CentralFaultMonitor, SilentBoardIsStaleAndReportedOnce) {
  Rig rig;
  rig.Run(20);
  rig.robot.Bus(1).SetFaults(rig.robot.BoardNode(3), hal::VirtualCanFaults{1.0, 0.0, 0});
  rig.Run(20);
  EXPECT_EQ(rig.Count(FaultKind::kBoardSilent, 3), 1u);
  EXPECT_EQ(rig.Count(FaultKind::kFramesLost, 3), 1u);
  EXPECT_EQ(rig.Count(FaultKind::kBoardSilent, 2), 0u);
  EXPECT_NE(rig.controller.health[3] & kJointStale, 0);
  EXPECT_GT(rig.cycle.Monitor().MissedReplies(), 0u);
}

TEST(CentralFaultMonitor, CorruptStatesAreRejectedAndReported) {
  Rig rig;
  rig.Run(10);
  rig.robot.Bus(0).SetFaults(rig.robot.BoardNode(0), hal::VirtualCanFaults{0.0, 1.0, 0});
  rig.Run(5);
  EXPECT_GT(rig.cycle.Statistics().states_rejected[protocol::DecodeResult::kBadChecksum], 0u);
  EXPECT_GE(rig.Count(FaultKind::kFramesRejected, -1), 1u);
}

TEST(CentralFaultMonitor, NanImuReachesTheControllerFlaggedInvalid) {
  Rig rig;
  rig.Run(5);
  rig.imu.sample.angular_velocity_I_rad_per_s[1] = std::numeric_limits<float>::quiet_NaN();
  rig.Run(3);
  EXPECT_FALSE(rig.controller.last_imu_valid);
  EXPECT_EQ(rig.Count(FaultKind::kImuInvalid, -1), 1u);
  rig.imu.sample.angular_velocity_I_rad_per_s[1] = 0.0f;
  rig.Run(1);
  EXPECT_TRUE(rig.controller.last_imu_valid);
}

TEST(CentralFaultMonitor, BusOffIsReported) {
  Rig rig;
  rig.Run(5);
  rig.robot.Bus(0).ForceBusOff(*static_cast<hal::VirtualCanBus::Node*>(rig.robot.CentralBuses()[0]), false);
  rig.Run(2);
  EXPECT_EQ(rig.Count(FaultKind::kBusOff, 0), 1u);
  EXPECT_GT(rig.cycle.Statistics().send_failures, 0u);
}

TEST(CentralFaultMonitor, FrozenReadingIsAStuckEncoder) {
  // The virtual robot's plants have no sensor noise: at rest their readings
  // freeze, which is exactly what the detector looks for.
  Rig rig;
  rig.Run(200);
  EXPECT_EQ(rig.Count(FaultKind::kStuckEncoder, 0), 1u);
  EXPECT_NE(rig.controller.health[0] & kJointStuckEncoder, 0);
}

}  // namespace
}  // namespace wbc::central
