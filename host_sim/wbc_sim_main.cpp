// wbc-sim: the robot, its joint boards and the central firmware on one
// simulated clock (docs/simulator.md).
//   wbc-sim --robot default --scenario stand --duration 10 --out DIR
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/protocol/can_config_yaml.hpp"
#ifdef WBC_SIM_HAS_WHOLE_BODY
#include "host_sim/teleop_hook.hpp"
#include "host_sim/whole_body_factory.hpp"
#endif
#include "host_sim/simulation.hpp"

#ifndef WBC_SOURCE_DIR
#define WBC_SOURCE_DIR "."
#endif

namespace {

void Usage() {
  std::printf(
      "usage: wbc-sim [--robot default] [--config robot.yaml] [--urdf robot.urdf]\n"
      "               [--scenario NAME|PATH] [--duration S] [--out DIR] [--seed N] [--log-rate HZ]\n"
      "               [--push-force N] [--push-direction X,Y,Z] [--push-time S] [--push-duration S]\n"
      "               [--push-body LINK] [--cheater] [--no-capture]\n"
      "               [--walk straight|sideways|turn|plan] [--footsteps PLAN.yaml] [--steps N]\n"
      "               [--step-length M] [--step-duration S] [--apex M] [--turn-angle DEG] [--walk-start S]\n"
      "               [--controller posture_hold|whole_body] [--controller-config controller.yaml]\n"
      "               [--motion FILE | --teleop-listen PORT] [--teleop-key KEY] [--teleop-config teleop.yaml]\n"
      "               [--zmp-correction on|off] [--teleop-bad-input] [--teleop-stop T:D] [--teleop-start S]\n"
      "               [--qp-report T[,T...]]   (whole_body: the QP of the tick at T s, out/qp_report_T.txt)\n"
      "Scenarios: host_sim/scenarios/*.yaml. Options override the scenario's values.\n");
}

void Progress(double fraction) {
  const int width = 40, filled = static_cast<int>(fraction * width + 0.5);
  std::printf("\r[");
  for (int i = 0; i < width; ++i) std::putchar(i < filled ? '#' : '.');
  std::printf("] %3.0f%%", 100.0 * fraction);
  if (fraction >= 1.0) std::printf("\n");
  std::fflush(stdout);
}

Eigen::Vector3d ParseVector(const std::string& text) {
  Eigen::Vector3d v;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf", &v.x(), &v.y(), &v.z()) != 3) {
    throw std::runtime_error("expected X,Y,Z, got '" + text + "'");
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wbc;
  std::string robot = "default", config, urdf, scenario_name = "stand", out_dir;
  double duration = -1, push_force = -1, push_time = -1, push_duration = -1, step_duration = -1;
  double step_length = std::numeric_limits<double>::quiet_NaN(), turn_angle = std::numeric_limits<double>::quiet_NaN();
  double apex = -1, walk_start = -1, log_rate = -1;
  int steps = -1;
  std::string walk_type, footsteps;
  long long seed = -1;
  std::string push_direction, push_body, controller = "whole_body", controller_config;
  bool cheater = false, capture = true;
  std::string teleop_motion, teleop_key, teleop_config, zmp_correction, teleop_stop;
  int teleop_port = 0;
  bool teleop_bad_input = false;
  double teleop_start = -1;
  std::vector<double> qp_report_times;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
        return argv[++i];
      };
      if (a == "--robot") robot = next();
      else if (a == "--config") config = next();
      else if (a == "--urdf") urdf = next();
      else if (a == "--scenario") scenario_name = next();
      else if (a == "--duration") duration = std::stod(next());
      else if (a == "--out") out_dir = next();
      else if (a == "--seed") seed = std::stoll(next());
      else if (a == "--log-rate") {
        log_rate = std::stod(next());
        if (!(log_rate > 0.0)) throw std::runtime_error("--log-rate needs a rate above 0 Hz");
      }
      else if (a == "--push-force") push_force = std::stod(next());
      else if (a == "--push-direction") push_direction = next();
      else if (a == "--push-time") push_time = std::stod(next());
      else if (a == "--push-duration") push_duration = std::stod(next());
      else if (a == "--push-body") push_body = next();
      else if (a == "--step-length") step_length = std::stod(next());
      else if (a == "--walk") walk_type = next();
      else if (a == "--footsteps") footsteps = next();
      else if (a == "--steps") steps = std::stoi(next());
      else if (a == "--apex") apex = std::stod(next());
      else if (a == "--turn-angle") turn_angle = std::stod(next());
      else if (a == "--walk-start") walk_start = std::stod(next());
      else if (a == "--step-duration") step_duration = std::stod(next());
      else if (a == "--cheater") cheater = true;
      else if (a == "--no-capture") capture = false;
      else if (a == "--controller") controller = next();
      else if (a == "--controller-config") controller_config = next();
      else if (a == "--motion") teleop_motion = next();
      else if (a == "--teleop-listen") teleop_port = std::stoi(next());
      else if (a == "--teleop-key") teleop_key = next();
      else if (a == "--teleop-config") teleop_config = next();
      else if (a == "--zmp-correction") zmp_correction = next();
      else if (a == "--teleop-bad-input") teleop_bad_input = true;
      else if (a == "--teleop-stop") teleop_stop = next();
      else if (a == "--teleop-start") teleop_start = std::stod(next());
      else if (a == "--qp-report") {
        const std::string list = next();
        std::size_t begin = 0;
        while (begin <= list.size()) {
          const std::size_t comma = std::min(list.find(',', begin), list.size());
          const std::string item = list.substr(begin, comma - begin);
          char* end = nullptr;
          const double t = std::strtod(item.c_str(), &end);
          if (item.empty() || end != item.c_str() + item.size() || !(t >= 0.0) || !std::isfinite(t)) {
            throw std::runtime_error("--qp-report: times in s, T[,T...], not '" + list + "'");
          }
          qp_report_times.push_back(t);
          begin = comma + 1;
        }
        std::sort(qp_report_times.begin(), qp_report_times.end());
      }
      else if (a == "--help" || a == "-h") {
        Usage();
        return 0;
      } else {
        throw std::runtime_error("unknown option " + a);
      }
    }
    const std::string source = WBC_SOURCE_DIR;
    if (config.empty()) {
      if (robot != "default" && robot != "default_robot") {
        throw std::runtime_error("--robot: only 'default' is known; give --config and --urdf for another robot");
      }
      config = source + "/boards/default_robot/robot.yaml";
    }
    if (urdf.empty()) {
      const std::filesystem::path dir = std::filesystem::path(config).parent_path();
      const std::string name = dir.filename().string();
      urdf = (dir / (name + ".urdf")).string();
    }
    const codegen::RobotModel model = sim::LoadRobotModel(urdf, config);
    protocol::CanConfig can;
    std::string error;
    if (!protocol::LoadCanConfig(config, can, error)) throw std::runtime_error(error);
    const sim::SimSettings settings = sim::LoadSimSettings(config);
    sim::Scenario scenario = sim::LoadScenario(sim::ResolveScenarioPath(scenario_name, source + "/host_sim/scenarios"));
    if (duration > 0) scenario.duration_s = duration;
    if (seed >= 0) scenario.seed = static_cast<uint64_t>(seed);
    if (cheater) scenario.cheater = true;
    // Walking: any walk option makes the run walk (whole-body pipeline).
    if (!walk_type.empty() || !footsteps.empty() || steps >= 0 || std::isfinite(step_length) ||
        std::isfinite(turn_angle)) {
      scenario.walk = true;
    }
    if (!footsteps.empty()) {
      scenario.walk_type = "plan";
      scenario.footsteps_file = footsteps;
    }
    if (!walk_type.empty()) {
      if (walk_type != "straight" && walk_type != "sideways" && walk_type != "turn" && walk_type != "plan") {
        throw std::runtime_error("--walk: straight, sideways, turn or plan, not '" + walk_type + "'");
      }
      if (walk_type == "plan" && scenario.footsteps_file.empty()) throw std::runtime_error("--walk plan needs --footsteps FILE");
      scenario.walk_type = walk_type;
    }
    if (steps >= 0) scenario.steps = steps;
    if (std::isfinite(step_length)) scenario.step_length_m = step_length;
    if (step_duration >= 0) scenario.step_duration_s = step_duration;
    if (apex >= 0) scenario.swing_apex_m = apex;
    if (std::isfinite(turn_angle)) scenario.turn_angle_rad = turn_angle * M_PI / 180.0;
    if (walk_start >= 0) scenario.walk_start_s = walk_start;
    if (push_force >= 0 || !push_direction.empty() || push_time >= 0 || push_duration >= 0 || !push_body.empty()) {
      if (scenario.pushes.empty()) scenario.pushes.push_back(sim::Push{"pelvis", 2.0, 0.1, Eigen::Vector3d(1, 0, 0)});
      sim::Push& p = scenario.pushes.front();
      const double magnitude = push_force >= 0 ? push_force : p.force_N.norm();
      Eigen::Vector3d dir = push_direction.empty() ? p.force_N : ParseVector(push_direction);
      if (dir.norm() == 0) dir = Eigen::Vector3d::UnitX();
      p.force_N = dir.normalized() * magnitude;
      if (push_time >= 0) p.time_s = push_time;
      if (push_duration >= 0) p.duration_s = push_duration;
      if (!push_body.empty()) p.body = push_body;
    }
    if (out_dir.empty()) out_dir = "wbc-sim-" + scenario.name;
    sim::SimulationOptions options;
    options.out_dir = out_dir;
    options.capture = capture;
    if (log_rate > 0) options.log_rate_hz = log_rate;
    if (!qp_report_times.empty() && controller != "whole_body") {
      throw std::runtime_error("--qp-report needs --controller whole_body (the posture hold solves no QP)");
    }
    options.qp_report_times_s = qp_report_times;
    if (controller == "whole_body") {
#ifdef WBC_SIM_HAS_WHOLE_BODY
      // The whole-body pipeline (firmware/central/whole_body) in the seam; the
      // scenario's keyframes move its posture reference and weight split.
      if (controller_config.empty()) {
        controller_config = (std::filesystem::path(config).parent_path() / "controller.yaml").string();
      }
      sim::UseWholeBodyController(options, controller_config);
      // Teleoperation (docs/teleoperation.md): a recorded or live operator stream in front of the pipeline.
      if (!teleop_motion.empty() || teleop_port > 0 || scenario.name.rfind("teleop", 0) == 0) {
        if (teleop_motion.empty() && teleop_port <= 0) {
          throw std::runtime_error("scenario " + scenario.name + " needs --motion FILE or --teleop-listen PORT");
        }
        sim::TeleopRunOptions teleop;
        teleop.motion_file = teleop_motion;
        teleop.listen_port = teleop_port;
        if (!teleop_key.empty()) teleop.key = teleop_key;
        teleop.config_file = teleop_config.empty()
                                 ? (std::filesystem::path(config).parent_path() / "teleop_controller.yaml").string()
                                 : teleop_config;
        if (!zmp_correction.empty()) {
          if (zmp_correction != "on" && zmp_correction != "off") throw std::runtime_error("--zmp-correction: on or off");
          teleop.zmp_correction = zmp_correction == "on" ? 1 : 0;
        }
        teleop.inject_bad_input = teleop_bad_input;
        if (!teleop_stop.empty() && std::sscanf(teleop_stop.c_str(), "%lf:%lf", &teleop.stop_at_s, &teleop.stop_for_s) != 2) {
          throw std::runtime_error("--teleop-stop: T:D (seconds), not '" + teleop_stop + "'");
        }
        if (teleop_start >= 0) teleop.start_delay_s = teleop_start;
        sim::UseTeleop(options, teleop);
      }
#else
      throw std::runtime_error("--controller whole_body: this wbc-sim was built without the whole-body pipeline");
#endif
    } else if (controller != "posture_hold") {
      throw std::runtime_error("--controller: posture_hold or whole_body, not '" + controller + "'");
    }
    sim::Simulation simulation(model, can, settings, scenario, options);
    const bool tty = isatty(STDOUT_FILENO) != 0;
    const auto wall_start = std::chrono::steady_clock::now();
    simulation.Run(tty ? &Progress : nullptr);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const sim::SimulationSummary& summary = simulation.Finish();
    sim::PrintSummary(stdout, summary);
    std::printf("  speed: %.2f simulated s per wall s (this run, this machine; not in summary.json)\n",
                summary.simulated_s / wall);
    std::printf("  wrote %s/{summary.json, log.csv, com_cop.svg, footprint.svg%s}\n", out_dir.c_str(),
                capture ? ", can/*.pcap, can/*.log" : "");
    return summary.fell && !scenario.placeholder ? 2 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-sim: %s\n", e.what());
    return 1;
  }
}
