// Simulated seconds per wall-clock second: the default robot standing, every
// joint board (real joint firmware, 10 kHz) and the central firmware (1 kHz,
// interim posture-hold controller) in the loop, the virtual CAN buses, ODE
// at the configured step; one thread. No files written (the captures' I/O
// is not the simulator's speed). Reference: real time (1x) and the issue's
// aim (5x), printed beside the measured figure, per solver.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <map>
#include <string>

#include "firmware/protocol/can_config_yaml.hpp"
#include "host_sim/simulation.hpp"

namespace {

using namespace wbc;

struct Inputs {
  Inputs() {
    const std::string dir = std::string(WBC_SOURCE_DIR) + "/boards/default_robot/";
    model = sim::LoadRobotModel(dir + "default_robot.urdf", dir + "robot.yaml");
    std::string error;
    if (!protocol::LoadCanConfig(dir + "robot.yaml", can, error)) std::fprintf(stderr, "%s\n", error.c_str());
    settings = sim::LoadSimSettings(dir + "robot.yaml");
    scenario = sim::LoadScenario(std::string(WBC_SOURCE_DIR) + "/host_sim/scenarios/stand.yaml");
  }
  codegen::RobotModel model;
  protocol::CanConfig can;
  sim::SimSettings settings;
  sim::Scenario scenario;
};

std::map<std::string, std::pair<double, double>>& Measured() {
  static std::map<std::string, std::pair<double, double>> m;
  return m;
}

void Stand(benchmark::State& state, bool exact) {
  static const Inputs in;
  sim::SimSettings settings = in.settings;
  settings.exact_solver = exact;
  sim::Scenario scenario = in.scenario;
  scenario.duration_s = 2.0;
  double simulated = 0.0, wall = 0.0, cpu = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::Simulation simulation(in.model, in.can, settings, scenario, sim::SimulationOptions{});
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    simulation.Run();
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simulated += simulation.TimeS();
    benchmark::DoNotOptimize(simulation.World().CenterOfMass());
  }
  const double ratio = simulated / wall;
  state.counters["sim_s_per_wall_s"] = ratio;
  state.counters["sim_s_per_cpu_s"] = simulated / cpu;
  // On a shared machine wall time includes waiting for a core; CPU time of
  // this (single-threaded) process is what one free core would take.
  Measured()[exact ? "dWorldStep (exact)" : "dWorldQuickStep (configured default)"] = {ratio, simulated / cpu};
}

void BM_StandQuick(benchmark::State& state) { Stand(state, false); }
void BM_StandExact(benchmark::State& state) { Stand(state, true); }
BENCHMARK(BM_StandQuick)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_StandExact)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  std::printf("\nstanding, all firmware in the loop, one thread (physics at rates.physics_hz of robot.yaml):\n");
  std::printf("  %-38s %12s %12s %10s %12s\n", "solver", "sim/wall s", "sim/CPU s", "real time", "aim (issue)");
  for (const auto& [name, r] : Measured()) {
    std::printf("  %-38s %11.2fx %11.2fx %9.1fx %11.1fx %s\n", name.c_str(), r.first, r.second, 1.0, 5.0,
                r.first >= 5.0 ? "met (wall)" : (r.second >= 5.0 ? "met on CPU time only" : "NOT met"));
  }
  benchmark::Shutdown();
  return 0;
}
