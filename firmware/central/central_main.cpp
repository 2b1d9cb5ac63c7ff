// wbc-central: the central controller's real-time loop. On the host (and on
// an aarch64 board without its CAN hardware) it runs against the virtual
// robot: virtual CAN buses with the real joint firmware on simulated
// series-elastic joints and the configured sensor boards, advanced by one
// period per cycle; with --bus socketcan on the robot's SocketCAN interfaces
// (named as the configuration's buses).
//   wbc-central [--cycles N] [--period-us P] [--fifo PRIO] [--cpu C] [--no-mlock]
//               [--config robot.yaml --controller-config controller.yaml | --config-image FILE | --bench]
//               [--controller whole_body|placeholder] [--bus virtual|socketcan]
// Each cycle: wait for the absolute deadline, advance the virtual robot by one
// period, then CentralCycle::RunCycle (order documented in central_cycle.hpp).
// The configuration: without files, the default robot's built-in one (the
// configuration image generated from boards/default_robot/robot.yaml and
// controller.yaml, default_robot_config.hpp: the only one a cross build
// has), or an image file (--config-image, written by wbc-config-gen
// --binary: a gain changed without rebuilding); host builds can read the files instead (--config for the CAN layout
// and the standing posture, --controller-config for the whole-body setup).
// --bench: two buses of three joints, placeholder controller only.
// The controller: whole_body (the default, except with --bench or with
// --config alone, which run the placeholder) is the simulator's
// WholeBodyRobotController for the default robot, IMU and sole F/T from the
// sensor boards' frames; placeholder holds the joints (interim, kept for
// bring-up).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "firmware/central/central_cycle.hpp"
#include "firmware/central/default_robot_config.hpp"
#include "firmware/central/rt_loop.hpp"
#include "firmware/central/virtual_robot.hpp"
#include "hal/socketcan/socketcan_bus.hpp"
#if defined(WBC_CENTRAL_HAS_YAML)
#include "firmware/central/default_robot_config_yaml.hpp"
#include "firmware/protocol/can_config_yaml.hpp"
#endif

namespace {

/// Without a configuration file: two buses of three joints (a bench set-up).
wbc::protocol::CanConfig BenchConfig() {
  wbc::protocol::CanConfig config;
  for (int b = 0; b < 2; ++b) {
    wbc::protocol::CanBusConfig bus;
    bus.name = "can" + std::to_string(b);
    for (uint32_t j = 0; j < 3; ++j) {
      const uint32_t base = 0x100u * static_cast<uint32_t>(b + 1);
      bus.joints.push_back({"joint" + std::to_string(b) + std::to_string(j), base + 1 + j, base + 0x81 + j, {}});
    }
    config.buses.push_back(bus);
  }
  return config;
}

int Usage() {
  std::fprintf(stderr, "usage: wbc-central [--cycles N] [--period-us P] [--fifo PRIO] [--cpu C] [--no-mlock]\n"
                       "                   [--config robot.yaml --controller-config controller.yaml | --config-image FILE | --bench]\n"
                       "                   [--controller whole_body|placeholder] [--bus virtual|socketcan]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  long cycles = 1000;
  long period_us = 1000;
  wbc::central::RealTimeOptions rt;
  std::string config_path, controller_name, controller_config, image_path, bus_kind = "virtual";
  bool bench = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](long& out) {
      if (i + 1 >= argc) return false;
      char* end = nullptr;
      out = std::strtol(argv[++i], &end, 10);
      return end != nullptr && *end == '\0';
    };
    long v = 0;
    if (arg == "--cycles" && value(v) && v > 0) {
      cycles = v;
    } else if (arg == "--period-us" && value(v) && v >= 100) {
      period_us = v;
    } else if (arg == "--fifo" && value(v) && v >= 1 && v <= 99) {
      rt.fifo_priority = static_cast<int>(v);
    } else if (arg == "--cpu" && value(v) && v >= 0) {
      rt.cpu = static_cast<int>(v);
    } else if (arg == "--no-mlock") {
      rt.lock_memory = false;
    } else if (arg == "--bench") {
      bench = true;
    } else if (arg == "--config" && i + 1 < argc) {
      config_path = argv[++i];
    } else if (arg == "--controller" && i + 1 < argc) {
      controller_name = argv[++i];
    } else if (arg == "--config-image" && i + 1 < argc) {
      image_path = argv[++i];
    } else if (arg == "--controller-config" && i + 1 < argc) {
      controller_config = argv[++i];
    } else if (arg == "--bus" && i + 1 < argc) {
      bus_kind = argv[++i];
    } else {
      return Usage();
    }
  }
  // The default controller: the whole-body pipeline wherever its configuration
  // is there (built in, or both files); the CAN layout alone (--config) or
  // the bench layout run the placeholder, as before.
  if (controller_name.empty()) {
    controller_name = bench || (!config_path.empty() && controller_config.empty()) ? "placeholder" : "whole_body";
  }
  if (controller_name != "placeholder" && controller_name != "whole_body") return Usage();
  if (bus_kind != "virtual" && bus_kind != "socketcan") return Usage();
  if (bench && (!config_path.empty() || !controller_config.empty() || !image_path.empty() ||
                controller_name != "placeholder")) {
    std::fprintf(stderr, "wbc-central: --bench is the placeholder controller's six-joint layout, without files\n");
    return 1;
  }
  if (!image_path.empty() && (!config_path.empty() || !controller_config.empty())) {
    std::fprintf(stderr, "wbc-central: --config-image is the whole configuration: no --config/--controller-config with it\n");
    return 1;
  }

  // The configuration: the bench layout, the files, or the built-in image.
  // Everything is allocated before the loop starts (and then locked).
  auto robot_config = std::make_unique<wbc::central::DefaultRobotConfig>();
  std::string config_source;
  if (bench) {
    robot_config->can = BenchConfig();
    config_source = "bench layout (2 buses x 3 joints)";
  } else if (!image_path.empty()) {
    std::string error;
    if (!wbc::central::LoadConfigImageFile(image_path, *robot_config, error)) {
      std::fprintf(stderr, "wbc-central: %s\n", error.c_str());
      return 1;
    }
    config_source = "configuration image " + image_path;
  } else if (config_path.empty() && controller_config.empty()) {
    const char* image_error = nullptr;
    if (!wbc::central::LoadBuiltInConfig(*robot_config, image_error)) {
      std::fprintf(stderr, "wbc-central: built-in configuration: %s\n", image_error);
      return 1;
    }
    config_source = "built-in configuration (boards/default_robot/generated/default_robot_config_image.cpp)";
  } else {
#if defined(WBC_CENTRAL_HAS_YAML)
    std::string error;
    if (controller_config.empty()) {
      // The CAN layout alone (the placeholder controller needs no more).
      if (controller_name == "whole_body") {
        std::fprintf(stderr, "wbc-central: --controller whole_body from files needs --config and "
                             "--controller-config (or neither: the built-in configuration)\n");
        return 1;
      }
      if (!wbc::protocol::LoadCanConfig(config_path, robot_config->can, error)) {
        std::fprintf(stderr, "wbc-central: %s\n", error.c_str());
        return 1;
      }
    } else if (config_path.empty() ||
               !wbc::central::LoadDefaultRobotConfig(config_path, controller_config, *robot_config, error)) {
      std::fprintf(stderr, "wbc-central: %s\n",
                   config_path.empty() ? "--controller-config needs --config robot.yaml too" : error.c_str());
      return 1;
    }
    config_source = config_path + (controller_config.empty() ? "" : " + " + controller_config);
#else
    std::fprintf(stderr, "wbc-central: this build has no YAML reader: --config and --controller-config are host-build "
                         "options; without them the built-in configuration is used\n");
    return 1;
#endif
  }
  const wbc::protocol::CanConfig& config = robot_config->can;
  const std::string invalid = wbc::protocol::ValidateCanConfig(config);
  if (!invalid.empty()) {
    std::fprintf(stderr, "wbc-central: invalid CAN configuration: %s\n", invalid.c_str());
    return 1;
  }

  wbc::central::VirtualRobot robot(config);
  std::vector<wbc::hal::CanBus*> buses = robot.CentralBuses();
  wbc::hal::LinuxSocketCanOs socket_os;
  std::vector<std::unique_ptr<wbc::hal::SocketCanBus>> sockets;
  if (bus_kind == "socketcan") {
    buses.clear();
    for (const wbc::protocol::CanBusConfig& bus : config.buses) {
      sockets.push_back(std::make_unique<wbc::hal::SocketCanBus>(socket_os));
      std::string error;
      if (!sockets.back()->Open(bus.name, wbc::hal::SocketCanOptions{}, error)) {
        std::fprintf(stderr, "wbc-central: bus %s: %s\n", bus.name.c_str(), error.c_str());
        return 1;
      }
      buses.push_back(sockets.back().get());
    }
  }
  // The bus time on the virtual robot (its sensor boards stamp with it); the
  // monotonic clock on the robot (the boards must be synchronised to it).
  wbc::hal::VirtualBusClock virtual_clock(robot.Bus(0));
  wbc::central::LinuxMonotonicClock linux_clock;
  const wbc::hal::MonotonicClock* clock = bus_kind == "virtual" ? static_cast<const wbc::hal::MonotonicClock*>(&virtual_clock)
                                                                 : &linux_clock;
  const double rate_hz = 1e6 / static_cast<double>(period_us);
  wbc::central::PlaceholderHoldController placeholder(200.0f, 5.0f);
  std::unique_ptr<wbc::central::WholeBodyRobotController<wbc::central::DefaultRobotConfig::Model>> whole_body;
  std::unique_ptr<wbc::central::CentralCycle> cycle_owner;
  if (controller_name == "whole_body") {
    std::string error;
    whole_body = wbc::central::MakeWholeBodyController(*robot_config, error);
    if (!whole_body) {
      std::fprintf(stderr, "wbc-central: %s: %s\n", config_source.c_str(), error.c_str());
      return 1;
    }
    cycle_owner = std::make_unique<wbc::central::CentralCycle>(config, buses, *whole_body, wbc::central::CentralSensors{},
                                                               clock, rate_hz);
  } else {
    cycle_owner = std::make_unique<wbc::central::CentralCycle>(config, buses, placeholder, rate_hz);
  }
  wbc::central::CentralCycle& cycle = *cycle_owner;
  const wbc::central::RealTimeReport report = wbc::central::ApplyRealTimeOptions(rt);
  std::fputs(report.messages.c_str(), stdout);
  if (whole_body) {
    std::printf("controller: WholeBodyRobotController (whole-body QP, %s), IMU %s\n", config_source.c_str(),
                cycle.BusImuReceiver() != nullptr ? "over CAN" : "MISSING (no sensor board configured)");
  } else {
    std::printf("controller: PLACEHOLDER hold controller (joint hold; --controller whole_body for the pipeline), %s\n",
                config_source.c_str());
  }

  const uint64_t period_ns = static_cast<uint64_t>(period_us) * 1000u;
  wbc::central::LinuxPeriodicTimer timer(period_ns);
  uint64_t virtual_time_ns = 0;
  for (long c = 0; c < cycles; ++c) {
    (void)timer.WaitNextPeriod();  // misses are counted by the timer
    // The virtual robot advances one period per cycle, missed or not: on a
    // slow host (or under an emulator) simulating the missed time would make
    // every following cycle slower still.
    virtual_time_ns += period_ns;
    if (sockets.empty()) robot.AdvanceTo(virtual_time_ns);
    cycle.RunCycle();
  }
  const auto& s = cycle.Statistics();
  const auto& d = timer.Statistics();
  size_t fresh = 0;
  for (const auto& joint : cycle.Joints()) fresh += joint.fresh ? 1u : 0u;
  std::printf("cycles %llu, missed deadlines %llu, late wake-ups %llu, worst lateness %.1f us\n",
              static_cast<unsigned long long>(s.cycles), static_cast<unsigned long long>(d.missed_deadlines),
              static_cast<unsigned long long>(d.late_wakeups), static_cast<double>(d.worst_lateness_ns) * 1e-3);
  std::printf("states accepted %llu, rejected %u, commands sent %llu, send failures %llu, joints fresh %zu of %zu\n",
              static_cast<unsigned long long>(s.states_accepted), s.states_rejected.Rejected(),
              static_cast<unsigned long long>(s.commands_sent), static_cast<unsigned long long>(s.send_failures), fresh,
              cycle.Joints().size());
  std::printf("sensor frames accepted %llu, rejected %u; IMU %s\n",
              static_cast<unsigned long long>(s.sensor_frames_accepted), s.sensor_frames_rejected.Rejected(),
              cycle.LastInput().imu.valid ? "valid" : "not valid");
  if (whole_body) {
    const wbc::central::WholeBodyRobotStatistics& w = whole_body->Statistics();
    std::printf("whole-body ticks %llu, waiting %llu, QP failures %llu, faulted joint-ticks %llu, max QP iterations %d\n",
                static_cast<unsigned long long>(w.ticks), static_cast<unsigned long long>(w.waiting_ticks),
                static_cast<unsigned long long>(w.qp_failures), static_cast<unsigned long long>(w.faulted_joint_ticks),
                w.max_iterations);
  }
  return fresh == cycle.Joints().size() ? 0 : 1;
}
