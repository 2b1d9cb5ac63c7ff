// Speed of the DCM planner and the step behaviour, each printed beside the
// control period it has to fit in (counter tick_fraction = time / 2 ms, the
// 500 Hz loop of the tests; THOR ran its locomotion controller at 150 Hz,
// 6.7 ms). A replan happens once per step onset and runs two Plan() calls
// (the second after the initial-condition shift), so twice BM_Plan* is the
// worst tick.
//   build/host/bench/behaviour_walking_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "control/behaviour/walking_controller.hpp"
#include "control/dcm/dcm_tracker.hpp"
#include "control/dcm/time_varying_dcm_planner.hpp"

namespace {

using namespace wbc;

constexpr double kTick_s = 0.002;

// Wall time per iteration over the 2 ms tick (the QP benchmark's habit:
// ratios from wall time), set from a clock started before the loop.
struct TickFraction {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  void Report(benchmark::State& state) const {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.counters["tick_fraction"] = s / static_cast<double>(state.iterations()) / kTick_s;
  }
};

// The request a walking replan builds: `steps` steps of (transfer, swing) plus
// the final transfer and the rest segment.
dcm::DcmPlanRequest Horizon(int steps, double transfer, double swing) {
  dcm::DcmPlanRequest req;
  Eigen::Vector3d prev(0, 0, 0);
  int n = 0;
  for (int j = 0; j < steps; ++j) {
    const Eigen::Vector3d foot(0.2 * (j + 1), j % 2 == 0 ? -0.1 : 0.1, 0.0);
    req.segments[static_cast<std::size_t>(n++)] = {transfer, prev, foot, 0.85};
    req.segments[static_cast<std::size_t>(n++)] = {swing, foot, foot, 0.85};
    prev = foot;
  }
  req.segments[static_cast<std::size_t>(n++)] = {1.5, prev, Eigen::Vector3d(prev.x(), 0, 0), 0.85};
  req.segments[static_cast<std::size_t>(n++)] = {2.0, Eigen::Vector3d(prev.x(), 0, 0), Eigen::Vector3d(prev.x(), 0, 0), 0.85};
  req.num_segments = n;
  req.p_WComStart = Eigen::Vector3d(0, 0, 0.85);
  return req;
}


void BM_PlanThorHorizon(benchmark::State& state) {
  auto planner = std::make_unique<dcm::TimeVaryingDcmPlanner>();
  const dcm::DcmPlanRequest req = Horizon(3, 0.7, 2.8);  // 14 s, 1400 knots at 10 ms
  const TickFraction clock;
  for (auto _ : state) benchmark::DoNotOptimize(planner->Plan(req));
  state.counters["knots"] = planner->NumKnots();
  clock.Report(state);
}
BENCHMARK(BM_PlanThorHorizon)->Unit(benchmark::kMicrosecond);

void BM_PlanFastHorizon(benchmark::State& state) {
  auto planner = std::make_unique<dcm::TimeVaryingDcmPlanner>();
  const dcm::DcmPlanRequest req = Horizon(3, 0.2, 0.8);  // 6.5 s
  const TickFraction clock;
  for (auto _ : state) benchmark::DoNotOptimize(planner->Plan(req));
  state.counters["knots"] = planner->NumKnots();
  clock.Report(state);
}
BENCHMARK(BM_PlanFastHorizon)->Unit(benchmark::kMicrosecond);

void BM_EvaluateAndTrack(benchmark::State& state) {
  auto planner = std::make_unique<dcm::TimeVaryingDcmPlanner>();
  planner->Plan(Horizon(3, 0.7, 2.8));
  dcm::DcmTracker tracker;
  dcm::DcmTrackerInput in;
  in.mass_kg = 61.0;
  in.p_WCom = Eigen::Vector3d(0.01, 0.0, 0.85);
  dcm::DcmTrackerOutput out;
  double t = 0.0;
  const TickFraction clock;
  for (auto _ : state) {
    planner->Evaluate(t, in.reference);
    tracker.Update(in, kTick_s, out);
    benchmark::DoNotOptimize(out.l_dot_W.data());
    t = t > 13.0 ? 0.0 : t + kTick_s;
  }
  clock.Report(state);
}
BENCHMARK(BM_EvaluateAndTrack)->Unit(benchmark::kMicrosecond);

// A whole step behaviour tick, averaged over a 10-step THOR walk on a
// kinematic stand-in (the CoM and feet follow the references), replans included.
void BM_WalkingTickThorGait(benchmark::State& state) {
  behaviour::StanceFeet start;
  start.sole[0].p_W = Eigen::Vector3d(0, 0.1, 0);
  start.sole[1].p_W = Eigen::Vector3d(0, -0.1, 0);
  behaviour::GaitTiming timing;
  behaviour::FootstepPlan plan;
  behaviour::WalkStraight(start, 10, 0.175, timing, plan);
  auto controller = std::make_unique<behaviour::WalkingController>();
  behaviour::WalkingMeasurement m;
  behaviour::WalkingReferences ref;
  long ticks = 0;
  const TickFraction clock;
  for (auto _ : state) {
    if (ticks == 0 || ref.phase == behaviour::StepPhase::kDone) {
      m = behaviour::WalkingMeasurement{};
      m.sole = start.sole;
      m.p_WCom = Eigen::Vector3d(0, 0, 0.85);
      controller->Start(plan, m, behaviour::WalkingConfig{});
    }
    controller->Tick(m, kTick_s, ref);
    m.p_WCom = ref.p_WCom;
    m.v_WCom = ref.v_WCom;
    if (ref.swing_active) {
      auto& s = m.sole[static_cast<std::size_t>(behaviour::Index(ref.swing_foot))];
      s.p_W = ref.swing.p_W;
      m.sole_force_z_N[static_cast<std::size_t>(behaviour::Index(ref.swing_foot))] = s.p_W.z() <= 1e-4 ? 400.0 : 0.0;
    }
    ++ticks;
  }
  state.counters["replans"] = controller->Replans();
  clock.Report(state);
}
BENCHMARK(BM_WalkingTickThorGait)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
