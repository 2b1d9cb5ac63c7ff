// Every fault the scenario files can inject (host_sim/scenarios/faults.yaml)
// is detected by the central firmware's fault monitor, no sooner than it was
// injected and within a bound that follows from the detection rule, and the
// documented safe reaction happens; nothing is detected before the first
// injection (no false alarms on a healthy robot), and the robot keeps standing.
#include <gtest/gtest.h>

#include <string>

#include "firmware/protocol/can_config_yaml.hpp"
#include "host_sim/simulation.hpp"

namespace wbc::sim {
namespace {

const std::string kSource = WBC_SOURCE_DIR;

class SimFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string dir = kSource + "/boards/default_robot/";
    model_ = new codegen::RobotModel(LoadRobotModel(dir + "default_robot.urdf", dir + "robot.yaml"));
    std::string error;
    ASSERT_TRUE(protocol::LoadCanConfig(dir + "robot.yaml", can_, error)) << error;
    const SimSettings settings = LoadSimSettings(dir + "robot.yaml");
    const Scenario scenario = LoadScenario(kSource + "/host_sim/scenarios/faults.yaml");
    sim_ = new Simulation(*model_, can_, settings, scenario, SimulationOptions{});
    sim_->Run();
    summary_ = sim_->Finish();
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete model_;
  }
  /// Time of the first detection of `what` on `subject`, or -1.
  static double Detected(const std::string& what, const std::string& subject) {
    for (const FaultRecord& r : summary_.detected) {
      if (r.what == what && r.subject == subject) return r.time_s;
    }
    return -1.0;
  }
  static double Injected(const std::string& what, const std::string& subject) {
    for (const FaultRecord& r : summary_.injected) {
      if (r.what == what && r.subject == subject) return r.time_s;
    }
    return -1.0;
  }
  static void ExpectDetectedWithin(const std::string& injected, const std::string& detected, const std::string& subject,
                                   double bound_s) {
    const double ti = Injected(injected, subject), td = Detected(detected, subject);
    ASSERT_GE(ti, 0.0) << injected << " " << subject << " was not injected";
    ASSERT_GE(td, 0.0) << detected << " " << subject << " was not detected";
    EXPECT_GE(td, ti) << detected << " " << subject << " detected before it was injected";
    EXPECT_LE(td - ti, bound_s) << detected << " " << subject;
  }
  static codegen::RobotModel* model_;
  static protocol::CanConfig can_;
  static Simulation* sim_;
  static SimulationSummary summary_;
};

codegen::RobotModel* SimFaults::model_ = nullptr;
protocol::CanConfig SimFaults::can_;
Simulation* SimFaults::sim_ = nullptr;
SimulationSummary SimFaults::summary_;

TEST_F(SimFaults, NoFalseAlarmsBeforeTheFirstInjection) {
  ASSERT_FALSE(summary_.detected.empty());
  EXPECT_GE(summary_.detected.front().time_s, 0.5);
  EXPECT_FALSE(summary_.fell) << summary_.fall_reason;
}

TEST_F(SimFaults, SilentBoardGoesStaleAndIsDamped) {
  // Stale after 3 periods of its 500 Hz bus: 6 ms, plus one cycle.
  ExpectDetectedWithin("board_silent", "board_silent", "l_wrist_roll", 0.008);
  const size_t j = sim_->FlatIndex("l_wrist_roll");
  EXPECT_FALSE(sim_->Cycle().Joints()[j].fresh);
  EXPECT_EQ(sim_->Cycle().Commands()[j].mode, hal::JointMode::kDamping);
}

TEST_F(SimFaults, DroppedFramesAreSeenAsMissingReplies) {
  ExpectDetectedWithin("drop_frames", "frames_lost", "r_elbow_pitch", 0.1);
  EXPECT_GT(summary_.reply_deadline_misses, 0u);
}

TEST_F(SimFaults, CorruptedFramesAreRejectedNeverApplied) {
  ASSERT_GE(Injected("corrupt_frames", "r_knee_pitch"), 0.0);
  EXPECT_GT(sim_->Cycle().Statistics().states_rejected[protocol::DecodeResult::kBadChecksum], 0u);
  EXPECT_GE(Detected("frames_rejected", "any"), 0.0);
}

TEST_F(SimFaults, NanSensorsAreFlaggedAndNotUsed) {
  // IMU and sole F/T come over the sensor bus: a NaN frame is rejected in the
  // cycle it arrives (never applied); the last good sample is held until it
  // is older than max_age (3 ms), then the sensor is invalid.
  const auto& sensor_rejects = sim_->Cycle().Statistics().sensor_frames_rejected;
  EXPECT_GT(sensor_rejects[protocol::SensorDecodeResult::kNonFinite], 0u);
  ExpectDetectedWithin("sensor_nan", "imu_invalid", "imu", 0.0041);
  ExpectDetectedWithin("sensor_nan", "sole_ft_invalid", "left_ft", 0.0041);
  EXPECT_GE(Detected("imu_invalid", "imu") - Injected("sensor_nan", "imu"), 0.0029);
  // A joint sensor: the board disables its output and says so (fault bits),
  // within one state period of its 500 Hz bus plus transit.
  ExpectDetectedWithin("sensor_nan", "joint_sensor", "l_shoulder_yaw", 0.005);
  const size_t j = sim_->FlatIndex("l_shoulder_yaw");
  EXPECT_EQ(sim_->JointBoardAt(j).Mode(), hal::JointMode::kDisabled);
  EXPECT_GT(sim_->JointBoardAt(j).Counters().non_finite_events, 0u);
  EXPECT_EQ(sim_->Cycle().Commands()[j].mode, hal::JointMode::kDamping);
  // After the IMU and F/T recovered, their samples are valid again.
  EXPECT_TRUE(sim_->Cycle().LastInput().imu.valid);
  EXPECT_TRUE(sim_->Cycle().LastInput().sole_wrench[0].valid);
}

TEST_F(SimFaults, StuckEncoderIsFoundAndTheJointDamped) {
  // 50 identical states at 500 Hz: 0.1 s, plus transit.
  ExpectDetectedWithin("stuck_encoder", "stuck_encoder", "r_wrist_pitch", 0.105);
  EXPECT_GE(Detected("stuck_encoder", "r_wrist_pitch") - Injected("stuck_encoder", "r_wrist_pitch"), 0.095);
  EXPECT_EQ(sim_->Cycle().Commands()[sim_->FlatIndex("r_wrist_pitch")].mode, hal::JointMode::kDamping);
}

TEST_F(SimFaults, ImuFrameFaultsAreRejectedCountedAndSafe) {
  const auto& rejects = sim_->Cycle().Statistics().sensor_frames_rejected;
  ASSERT_GE(Injected("corrupt_frames", "imu"), 0.0);
  ASSERT_GE(Injected("drop_frames", "imu"), 0.0);
  // Corrupted IMU frames fail their CRC; lost ones show as counter jumps
  // (three or more in a row at p = 0.5 happen within 0.2 s).
  EXPECT_GT(rejects[protocol::SensorDecodeResult::kBadChecksum], 0u);
  EXPECT_GT(rejects[protocol::SensorDecodeResult::kCounterJump], 0u);
  // Late frames: older than max_age, refused; the IMU goes invalid within
  // max_age of the delay starting and the monitor reports it.
  const double t_delay = Injected("delay_frames", "imu");
  ASSERT_GE(t_delay, 0.0);
  EXPECT_GT(rejects[protocol::SensorDecodeResult::kStale], 0u);
  double seen = -1.0;
  for (const FaultRecord& r : summary_.detected) {
    if (r.what == "imu_invalid" && r.subject == "imu" && r.time_s >= t_delay && seen < 0.0) seen = r.time_s;
  }
  ASSERT_GE(seen, 0.0) << "late IMU frames not detected";
  EXPECT_LE(seen - t_delay, 0.0041);
  // Safe: the robot stood through it and the IMU is valid again at the end.
  EXPECT_FALSE(summary_.fell);
  EXPECT_TRUE(sim_->Cycle().LastInput().imu.valid);
  EXPECT_EQ(summary_.sensor_frames_rejected_central, rejects.Rejected());
}

TEST_F(SimFaults, BusOffIsSeenSendsFailAndTheNodeRecovers) {
  ExpectDetectedWithin("bus_off", "bus_off", "can6", 0.0011);
  EXPECT_GT(summary_.send_failures, 0u);
  // Automatic recovery (128 x 11 recessive bits): the bus's joints answer again.
  EXPECT_TRUE(sim_->Cycle().Joints()[sim_->FlatIndex("r_elbow_pitch")].fresh);
}

}  // namespace
}  // namespace wbc::sim
