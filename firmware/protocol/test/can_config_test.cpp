// The CAN section of the robot configuration, and the bus-schedule check:
// the Davis et al. 2007 analysis on a frame set computed by hand, loads of a
// parsed configuration, refusal above the limit, and the default robot.
#include <gtest/gtest.h>

#include <cstdio>

#include "firmware/protocol/bus_schedule.hpp"
#include "firmware/protocol/can_config_yaml.hpp"

namespace wbc::protocol {
namespace {

const std::string kData = std::string(WBC_SOURCE_DIR) + "/firmware/protocol/test/data/";

TEST(CanConfigYaml, ParsesBusesJointsAndRanges) {
  CanConfig config;
  std::string error;
  ASSERT_TRUE(LoadCanConfig(kData + "two_bus_robot.yaml", config, error)) << error;
  ASSERT_EQ(config.buses.size(), 2u);
  EXPECT_DOUBLE_EQ(config.utilization_limit, 0.6);
  EXPECT_EQ(config.buses[0].timing.data_bit_rate_bps, 5000000u);
  EXPECT_DOUBLE_EQ(config.buses[1].rate_hz, 500.0);
  ASSERT_EQ(config.buses[0].joints.size(), 3u);
  EXPECT_EQ(config.buses[0].joints[1].command_id, 0x102u);
  EXPECT_EQ(config.buses[0].joints[2].mit_ranges.slot[kSlotPosition].max, 4.0f);
  EXPECT_EQ(config.buses[0].joints[2].mit_ranges.slot[kSlotKp].max, 500.0f);  // default kept
  size_t bus = 9, index = 9;
  ASSERT_TRUE(FindJoint(config, "elbow", bus, index));
  EXPECT_EQ(bus, 1u);
  EXPECT_EQ(index, 1u);
}

TEST(CanConfigYaml, RefusesWithAClearReason) {
  CanConfig config;
  std::string error;
  EXPECT_FALSE(ParseCanConfig("robot: x\n", config, error));
  EXPECT_EQ(error, "no top-level `can:` section");
  EXPECT_FALSE(ParseCanConfig("can:\n  buses:\n    - name: a\n      joints:\n        - {name: j, command_id: 0x101, state_id: 0x101}\n",
                              config, error));
  EXPECT_NE(error.find("used twice"), std::string::npos) << error;
  EXPECT_FALSE(ParseCanConfig("can:\n  buses:\n    - name: a\n      joints:\n        - {name: j, command_id: 0x901, state_id: 0x1}\n",
                              config, error));
  EXPECT_NE(error.find("exceeds 11 bits"), std::string::npos) << error;
  EXPECT_FALSE(ParseCanConfig("can:\n  buses:\n    - name: a\n      joints:\n        - {name: j, state_id: 0x1}\n", config,
                              error));
  EXPECT_NE(error.find("command_id and state_id are required"), std::string::npos) << error;
  EXPECT_FALSE(ParseCanConfig("can: [\n", config, error));
  EXPECT_NE(error.find("YAML"), std::string::npos) << error;
}

constexpr const char* kSensorBus =
    "can:\n  buses:\n    - name: s\n      sensors:\n"
    "        - {name: imu, type: imu, id: 0x0A0, rate_hz: 1000, max_age_us: 2500, gyro_range_rad_per_s: 30,"
    " accel_range_m_per_s2: 150, quaternion_norm_tolerance: 0.02}\n"
    "        - {name: lf, type: force_torque, sole: left, id: 0x0B0, rate_hz: 500, force_range_N: 2000}\n"
    "        - {name: rf, type: force_torque, sole: right, id: 0x0B1}\n";

TEST(CanConfigYaml, ParsesSensorBoards) {
  CanConfig config;
  std::string error;
  ASSERT_TRUE(ParseCanConfig(kSensorBus, config, error)) << error;
  ASSERT_EQ(config.buses.size(), 1u);
  EXPECT_TRUE(config.buses[0].joints.empty());
  ASSERT_EQ(config.buses[0].sensors.size(), 3u);
  const SensorCanEntry& imu = config.buses[0].sensors[0];
  EXPECT_EQ(imu.kind, SensorKind::kImu);
  EXPECT_EQ(imu.id, 0x0A0u);
  EXPECT_DOUBLE_EQ(imu.max_age_s, 2.5e-3);
  EXPECT_FLOAT_EQ(imu.imu_limits.gyro_range_rad_per_s, 30.0f);
  EXPECT_FLOAT_EQ(imu.imu_limits.accel_range_m_per_s2, 150.0f);
  EXPECT_FLOAT_EQ(imu.imu_limits.quaternion_norm_tolerance, 0.02f);
  const SensorCanEntry& lf = config.buses[0].sensors[1];
  EXPECT_EQ(lf.kind, SensorKind::kForceTorque);
  EXPECT_EQ(lf.sole, 0);
  EXPECT_DOUBLE_EQ(lf.rate_hz, 500.0);
  EXPECT_FLOAT_EQ(lf.wrench_limits.force_range_N, 2000.0f);
  EXPECT_FLOAT_EQ(lf.wrench_limits.torque_range_Nm, WrenchLimits{}.torque_range_Nm);  // default kept
  EXPECT_EQ(config.buses[0].sensors[2].sole, 1);
  size_t bus = 9, index = 9;
  ASSERT_TRUE(FindSensor(config, "rf", bus, index));
  EXPECT_EQ(index, 2u);
  EXPECT_FALSE(FindSensor(config, "nothing", bus, index));
  // The schedule check counts the sensor frames: 64-byte IMU at 1 kHz, 48-byte F/T at 500 Hz and 1 kHz.
  const ScheduleReport report = AnalyseSchedule(config);
  ASSERT_TRUE(report.accepted) << report.reason;
  ASSERT_EQ(report.buses[0].frames.size(), 3u);
  EXPECT_TRUE(report.buses[0].frames[0].is_sensor);
  const double c_imu = static_cast<double>(hal::WorstCaseFrameDurationNs(true, true, false, 64, config.buses[0].timing)) * 1e-9;
  const double c_ft = static_cast<double>(hal::WorstCaseFrameDurationNs(true, true, false, 48, config.buses[0].timing)) * 1e-9;
  EXPECT_NEAR(report.buses[0].utilization, c_imu / 1e-3 + c_ft / 2e-3 + c_ft / 1e-3, 1e-12);
}

TEST(CanConfigYaml, RefusesBadSensorBoards) {
  auto refused = [](const std::string& sensors) {
    CanConfig config;
    std::string error;
    const std::string text = "can:\n  buses:\n    - name: s\n      joints:\n        - {name: j, command_id: 0x101, "
                             "state_id: 0x181}\n      sensors:\n" + sensors;
    EXPECT_FALSE(ParseCanConfig(text, config, error)) << sensors;
    return error;
  };
  EXPECT_NE(refused("        - {name: i, type: imu, id: 0x181}\n").find("used twice"), std::string::npos);
  EXPECT_NE(refused("        - {name: i, type: imu}\n").find("id is required"), std::string::npos);
  EXPECT_NE(refused("        - {name: i, type: gps, id: 1}\n").find("type must be imu or force_torque"), std::string::npos);
  EXPECT_NE(refused("        - {name: i, type: imu, id: 1, gyro_range: 3}\n").find("unknown key 'gyro_range'"),
            std::string::npos);
  EXPECT_NE(refused("        - {name: i, type: imu, id: 1, force_range_N: 3}\n").find("unknown key"), std::string::npos);
  EXPECT_NE(refused("        - {name: i, type: imu, id: 1, rate_hz: 0}\n").find("rate_hz must be positive"),
            std::string::npos);
  EXPECT_NE(refused("        - {name: i, type: imu, id: 1, max_age_us: -1}\n").find("max_age_us"), std::string::npos);
  EXPECT_NE(refused("        - {name: i, type: imu, id: 1, accel_range_m_per_s2: 0}\n").find("ranges must be positive"),
            std::string::npos);
  EXPECT_NE(refused("        - {name: i, type: imu, id: 1}\n        - {name: k, type: imu, id: 2}\n").find("second IMU"),
            std::string::npos);
  EXPECT_NE(refused("        - {name: f, type: force_torque, id: 1}\n").find("sole must be left or right"),
            std::string::npos);
  EXPECT_NE(refused("        - {name: f, type: force_torque, sole: left, id: 1}\n"
                    "        - {name: g, type: force_torque, sole: left, id: 2}\n")
                .find("same sole"),
            std::string::npos);
  EXPECT_NE(refused("        - {name: f, type: force_torque, sole: left, id: 1, force_range_N: -5}\n")
                .find("ranges must be positive"),
            std::string::npos);
}

TEST(DavisAnalysis, HandComputedThreeFrameExample) {
  // C = 1 ms each, T = 2.5, 3.5, 3.5 ms, tau_bit = 8 us (125 kbit/s), no jitter.
  // By hand (the equations of bus_schedule.hpp):
  //   A: B = 1, w = 1, R = 2.
  //   B: B = 1, busy period 5 → Q = 2; q = 0: w = 2, R = 3; q = 1: w = 4, R = 4 - 3.5 + 1 = 1.5 → R = 3.
  //   C: B = 0, busy period 7 → Q = 2; q = 0: w = 2, R = 3; q = 1: w = 6, R = 6 - 3.5 + 1 = 3.5.
  // C's worst case is its second instance, which the original (refuted)
  // analysis never looked at: it would have reported 3.
  std::vector<FrameTiming> frames = {
      {"c", true, 3, 1e-3, 3.5e-3, 0.0, 0.0}, {"a", true, 1, 1e-3, 2.5e-3, 0.0, 0.0}, {"b", true, 2, 1e-3, 3.5e-3, 0.0, 0.0}};
  ASSERT_TRUE(DavisResponseTimes(frames, 8e-6));
  EXPECT_EQ(frames[0].joint, "a");
  EXPECT_NEAR(frames[0].response_s, 2e-3, 1e-12);
  EXPECT_NEAR(frames[1].response_s, 3e-3, 1e-12);
  EXPECT_NEAR(frames[2].response_s, 3.5e-3, 1e-12);
  // Full utilisation has no finite busy period.
  std::vector<FrameTiming> full = {{"x", true, 1, 1e-3, 1e-3, 0.0, 0.0}};
  EXPECT_FALSE(DavisResponseTimes(full, 1e-6));
}

TEST(BusSchedule, LoadsMatchHandComputationAndLimitRefuses) {
  CanConfig config;
  std::string error;
  ASSERT_TRUE(LoadCanConfig(kData + "two_bus_robot.yaml", config, error)) << error;
  ScheduleReport report = AnalyseSchedule(config);
  ASSERT_EQ(report.buses.size(), 2u);
  // leg: 6 FD 12-byte frames of 64.6 us per 1 ms = 38.76 %.
  EXPECT_NEAR(report.buses[0].utilization, 6 * 64.6e-6 / 1e-3, 1e-9);
  // arm at 2 Mbit/s data: 34 us + 153 bits * 0.5 us = 110.5 us; 4 per 2 ms = 22.1 %.
  EXPECT_NEAR(report.buses[1].utilization, 4 * 110.5e-6 / 2e-3, 1e-9);
  EXPECT_TRUE(report.accepted) << report.reason;
  // The lowest-priority frame on leg (0x183) waits for all five others and
  // its own command's jitter chain: R = J + w + C bounded by the busy period.
  const FrameTiming& last = report.buses[0].frames.back();
  EXPECT_EQ(last.id, 0x183u);
  EXPECT_GT(last.response_s, 5 * 64.6e-6);
  EXPECT_LT(last.response_s, 1e-3);
  std::printf("%s", FormatSchedule(report, config.utilization_limit).c_str());
  // Two more joints on leg → 10 frames, 64.6 % > 60 %: refused.
  config.buses[0].joints.push_back({"toe", 0x104, 0x184, {}});
  config.buses[0].joints.push_back({"heel", 0x105, 0x185, {}});
  report = AnalyseSchedule(config);
  EXPECT_FALSE(report.accepted);
  EXPECT_NE(report.reason.find("bus leg: utilisation 64.6 % above the limit of 60.0 %"), std::string::npos)
      << report.reason;
}

TEST(BusSchedule, DefaultRobot) {
  const std::string path = std::string(WBC_SOURCE_DIR) + "/boards/default_robot/robot.yaml";
  CanConfig config;
  std::string error;
  if (!LoadCanConfig(path, config, error)) {
    if (error.find("no top-level `can:` section") != std::string::npos || error.find("cannot open") != std::string::npos) {
      GTEST_SKIP() << "default robot configuration has no can: section yet (" << error << ")";
    }
    FAIL() << error;
  }
  const ScheduleReport report = AnalyseSchedule(config);
  std::printf("[figure] default robot bus schedule:\n%s", FormatSchedule(report, config.utilization_limit).c_str());
  EXPECT_TRUE(report.accepted) << report.reason;
  size_t joints = 0, sensors = 0;
  for (const auto& bus : config.buses) joints += bus.joints.size(), sensors += bus.sensors.size();
  EXPECT_EQ(joints, 30u);
  EXPECT_EQ(sensors, 3u);  // the pelvis IMU and the two sole F/T boards
  // The layout the configuration avoids: one bus per leg (6 joints at 1 kHz),
  // even with an 8 Mbit/s data phase, is refused on deadlines (load 63.7 %
  // is under the limit, but the last reply's worst case exceeds 1 ms).
  ASSERT_GE(config.buses.size(), 2u);
  CanConfig merged = config;
  for (const auto& joint : merged.buses[1].joints) merged.buses[0].joints.push_back(joint);
  merged.buses.erase(merged.buses.begin() + 1);
  merged.buses[0].timing.data_bit_rate_bps = 8000000;
  for (size_t i = 0; i < merged.buses[0].joints.size(); ++i) {
    merged.buses[0].joints[i].command_id = 0x101 + static_cast<uint32_t>(i);
    merged.buses[0].joints[i].state_id = 0x181 + static_cast<uint32_t>(i);
  }
  const ScheduleReport refused = AnalyseSchedule(merged);
  EXPECT_FALSE(refused.accepted);
  EXPECT_NEAR(refused.buses[0].utilization, 12 * 53.1e-6 / 1e-3, 1e-3);
  EXPECT_NE(refused.reason.find("exceeds its period"), std::string::npos) << refused.reason;
}

}  // namespace
}  // namespace wbc::protocol
