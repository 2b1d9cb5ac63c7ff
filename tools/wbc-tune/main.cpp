// wbc-tune: learns the whole-body controller's task weights, gains and
// priority levels by NSGA-II over headless simulator rollouts (docs/tuning.md).
//   wbc-tune boards/default_robot/tuning/stand_push.yaml --out tune-out [--jobs N] [--resume]
//   mpirun -np 4 wbc-tune FILE --out DIR        (rank 0 optimises, all ranks evaluate)
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "tools/wbc-tune/controller_template.hpp"
#include "tools/wbc-tune/distributed.hpp"
#include "tools/wbc-tune/evaluator.hpp"
#include "tools/wbc-tune/report.hpp"
#include "tools/wbc-tune/scenario_run.hpp"
#include "tools/wbc-tune/tuner.hpp"
#include "tools/wbc-tune/tuning_file.hpp"

#ifndef WBC_SOURCE_DIR
#define WBC_SOURCE_DIR "."
#endif

namespace {

using namespace wbc::tune;
std::atomic<bool> g_stop{false};

void OnSigint(int) { g_stop.store(true); }

void Usage() {
  std::printf(
      "usage: wbc-tune TUNING.yaml [--out DIR] [--jobs N] [--resume] [--generations N] [--seed N]\n"
      "                [--check] [--no-report] [--quiet]\n"
      "  --out DIR        output folder (default wbc-tune-out): front.csv, front.svg, best.yaml,\n"
      "                   best_<k>.yaml, checkpoint.txt, report.md\n"
      "  --jobs N         evaluations at once on this machine/rank (default: its cores)\n"
      "  --resume         continue from DIR/checkpoint.txt (same tuning file and seed)\n"
      "  --generations N  total generations (overrides optimizer.generations)\n"
      "  --check          check the tuning file (paths, ranges, scenarios, loader) and stop\n"
      "  Ctrl-C or a file DIR/STOP: finish the generation, write the checkpoint, exit 130.\n"
      "  Under mpirun -np N, rank 0 runs NSGA-II and every rank evaluates (docs/tuning.md).\n");
}

std::string ObjectivesLine(const TuningSpec& spec, const std::vector<double>& f) {
  std::string s;
  char buf[96];
  for (size_t o = 0; o < f.size(); ++o) {
    std::snprintf(buf, sizeof(buf), "%s%s %.6g", o ? ", " : "", spec.objectives[o].name.c_str(), f[o]);
    s += buf;
  }
  return s;
}

/// Default vs tuned on one scenario set: per run and overall, into report.md.
void ReportSet(std::ostream& md, const TuningSpec& spec, const Evaluator& evaluator, Distributed& dist,
               const std::vector<double>& x_default, const std::vector<double>& x_tuned, ScenarioSet set,
               const char* title, std::vector<double>& f_default, std::vector<double>& f_tuned) {
  const auto& runs = evaluator.Runs(set);
  if (runs.empty()) return;
  std::vector<double> flat = x_default;
  flat.insert(flat.end(), x_tuned.begin(), x_tuned.end());
  const std::vector<double> m = dist.BatchMetrics(evaluator, flat, set);
  const size_t per_x = runs.size() * kNumMetrics;
  f_default = evaluator.Objectives(m.data(), set);
  f_tuned = evaluator.Objectives(m.data() + per_x, set);
  md << "\n## " << title << "\n\n| scenario | configuration |";
  for (const Objective& o : spec.objectives) md << " " << o.name << " |";
  for (const char* name : kMetricNames) md << " " << name << " |";
  md << "\n|---|---|";
  for (size_t k = 0; k < spec.objectives.size() + kNumMetrics; ++k) md << "---|";
  md << "\n";
  char buf[64];
  for (size_t r = 0; r < runs.size(); ++r) {
    for (int c = 0; c < 2; ++c) {
      const double* rm = m.data() + static_cast<size_t>(c) * per_x + r * kNumMetrics;
      md << "| " << runs[r].Label() << " | " << (c == 0 ? "default" : "tuned") << " |";
      for (size_t o = 0; o < spec.objectives.size(); ++o) {
        std::snprintf(buf, sizeof(buf), " %.5g |", evaluator.ObjectiveOfRun(o, rm));
        md << buf;
      }
      for (int k = 0; k < kNumMetrics; ++k) {
        std::snprintf(buf, sizeof(buf), " %.4g |", rm[k]);
        md << buf;
      }
      md << "\n";
    }
  }
  md << "\nMean over the set: default " << ObjectivesLine(spec, f_default) << "; tuned "
     << ObjectivesLine(spec, f_tuned) << ". The tuned configuration " << VerdictAgainstDefault(f_tuned, f_default)
     << ".\n";
}

}  // namespace

int main(int argc, char** argv) {
  Distributed dist(&argc, &argv);
  const bool root = dist.Rank() == 0;
  std::string tuning_path, out_dir = "wbc-tune-out";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int generations = -1;
  long long seed = -1;
  bool resume = false, check_only = false, report = true, quiet = false;
  TuningSpec spec;
  std::unique_ptr<ControllerTemplate> controller;
  std::unique_ptr<RobotContext> robot;
  std::unique_ptr<Evaluator> evaluator;
  bool ok = true;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
        return argv[++i];
      };
      if (a == "--out") out_dir = next();
      else if (a == "--jobs") jobs = std::stoi(next());
      else if (a == "--resume") resume = true;
      else if (a == "--generations") generations = std::stoi(next());
      else if (a == "--seed") seed = std::stoll(next());
      else if (a == "--check") check_only = true;
      else if (a == "--no-report") report = false;
      else if (a == "--quiet") quiet = true;
      else if (a == "--help" || a == "-h") {
        if (root) Usage();
        return dist.AgreeSetup(false) ? 0 : 0;
      } else if (!a.empty() && a[0] == '-') {
        throw std::runtime_error("unknown option " + a);
      } else if (tuning_path.empty()) {
        tuning_path = a;
      } else {
        throw std::runtime_error("one tuning file, not '" + tuning_path + "' and '" + a + "'");
      }
    }
    if (tuning_path.empty()) throw std::runtime_error("no tuning file (wbc-tune --help)");
    if (jobs < 1) throw std::runtime_error("--jobs must be >= 1");
    spec = LoadTuningFile(tuning_path, WBC_SOURCE_DIR);
    if (generations >= 0) spec.optimizer.generations = generations;
    if (seed >= 0) spec.optimizer.seed = static_cast<uint64_t>(seed);
    controller = std::make_unique<ControllerTemplate>(spec);
    const std::string scratch = out_dir + "/scratch/rank" + std::to_string(dist.Rank());
    controller->CheckAgainstLoader(scratch);
    for (const auto& run : spec.training) CheckScenario(spec, run);
    for (const auto& run : spec.held_out) CheckScenario(spec, run);
    robot = std::make_unique<RobotContext>(spec.robot_yaml);
    evaluator = std::make_unique<Evaluator>(spec, *controller, *robot, scratch, jobs);
  } catch (const std::exception& e) {
    if (root || dist.UsesMpi()) std::fprintf(stderr, "wbc-tune: %s%s\n", dist.Rank() > 0 ? ("rank " + std::to_string(dist.Rank()) + ": ").c_str() : "", e.what());
    ok = false;
  }
  if (!dist.AgreeSetup(ok)) return 1;
  if (check_only) {
    if (root) {
      std::printf("wbc-tune: %s: %zu parameters (%zu integer), %zu training and %zu held-out scenarios, %zu objectives: ok\n",
                  spec.file.c_str(), controller->Dimension(), controller->IntegerDimension(), spec.training.size(),
                  spec.held_out.size(), spec.objectives.size());
    }
    return 0;
  }
  if (!root) {
    dist.Serve(*evaluator);
    return 0;
  }
  try {
    std::filesystem::create_directories(out_dir);
    std::filesystem::remove(out_dir + "/STOP");
    struct sigaction sa {};
    sa.sa_handler = OnSigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, nullptr);
    const size_t nobj = spec.objectives.size();
    const BatchObjectives batch = [&](const std::vector<double>& flat_x) {
      const size_t n = flat_x.size() / controller->Dimension();
      const std::vector<double> m = dist.BatchMetrics(*evaluator, flat_x, ScenarioSet::kTraining);
      const size_t per_x = spec.training.size() * kNumMetrics;
      std::vector<double> f;
      f.reserve(n * nobj);
      for (size_t i = 0; i < n; ++i) {
        const std::vector<double> fi = evaluator->Objectives(m.data() + i * per_x, ScenarioSet::kTraining);
        f.insert(f.end(), fi.begin(), fi.end());
      }
      return f;
    };
    const std::string checkpoint = out_dir + "/checkpoint.txt";
    if (!quiet) {
      std::printf("wbc-tune: %s: %zu parameters, %zu training scenarios, population %d, generations %d, seed %llu, "
                  "%d rank(s) x %d job(s)\n",
                  spec.file.c_str(), controller->Dimension(), spec.training.size(), spec.optimizer.population,
                  spec.optimizer.generations, static_cast<unsigned long long>(spec.optimizer.seed), dist.Size(), jobs);
    }
    TuningState state;
    if (resume) {
      state = ReadCheckpoint(checkpoint, spec, controller->Dimension());
      if (state.controller_fingerprint != controller->BaseFingerprint()) {
        std::fprintf(stderr,
                     "wbc-tune: warning: %s changed since the checkpoint was written (fingerprint %s, now %s): the "
                     "population's values now apply to the edited file\n",
                     spec.controller_yaml.c_str(), state.controller_fingerprint.c_str(), controller->BaseFingerprint().c_str());
        state.controller_fingerprint = controller->BaseFingerprint();
      }
      if (!quiet) std::printf("resuming at generation %d (%llu evaluations so far)\n", state.generation,
                              static_cast<unsigned long long>(state.evaluations));
    } else {
      state = InitialState(spec, *controller, batch);
      WriteCheckpoint(checkpoint, spec, state);
      if (!quiet) {
        std::printf("generation 0: %llu evaluations", static_cast<unsigned long long>(state.evaluations));
        if (!state.default_f.empty()) std::printf(", starting configuration: %s", ObjectivesLine(spec, state.default_f).c_str());
        std::printf("\n");
      }
    }
    TunerSettings settings;
    settings.generations = spec.optimizer.generations;
    settings.checkpoint_path = checkpoint;
    settings.quiet = quiet;
    settings.stop = &g_stop;
    settings.stop_file = out_dir + "/STOP";
    const bool finished = Evolve(spec, *controller, batch, settings, state);

    const std::vector<size_t> front = ParetoFront(state.population);
    WriteFrontCsv(out_dir + "/front.csv", spec, *controller, state, front);
    WriteFrontSvg(out_dir + "/front.svg", spec, state, front);
    for (const auto& e : std::filesystem::directory_iterator(out_dir)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("best_", 0) == 0 && e.path().extension() == ".yaml") std::filesystem::remove(e.path());
    }
    for (size_t k = 0; k < front.size() && k < 10; ++k) {
      std::ofstream(out_dir + "/best_" + std::to_string(k) + ".yaml") << controller->Emit(state.population[front[k]].x);
    }
    const size_t chosen = ChooseCompromise(state, front);
    std::ofstream(out_dir + "/best.yaml") << controller->Emit(state.population[chosen].x);
    if (!quiet) {
      std::printf("front: %zu configurations (front.csv, front.svg, best_<k>.yaml); best.yaml: %s\n", front.size(),
                  ObjectivesLine(spec, state.population[chosen].f).c_str());
    }
    if (!finished) {
      std::printf("wbc-tune: interrupted after generation %d; checkpoint %s; continue with --resume\n",
                  state.generation, checkpoint.c_str());
      dist.Stop();
      return 130;
    }
    if (report) {
      std::ofstream md(out_dir + "/report.md");
      md << "# wbc-tune report\n\nTuning file `" << spec.file << "`, seed " << spec.optimizer.seed << ", population "
         << spec.optimizer.population << ", " << state.generation << " generations, " << state.evaluations
         << " evaluations, " << dist.Size() << " rank(s). Chosen: `best.yaml` (front member "
         << (std::find(front.begin(), front.end(), chosen) - front.begin())
         << ", smallest sum of objectives relative to the default). Default: `" << spec.controller_yaml << "`.\n";
      std::vector<double> dt, tt, dh, th;
      const std::vector<double> x_default = controller->DefaultDecision();
      ReportSet(md, spec, *evaluator, dist, x_default, state.population[chosen].x, ScenarioSet::kTraining,
                "Training scenarios", dt, tt);
      ReportSet(md, spec, *evaluator, dist, x_default, state.population[chosen].x, ScenarioSet::kHeldOut,
                "Held-out scenarios (not seen by the optimiser)", dh, th);
      if (!quiet) {
        std::printf("training: default %s | tuned %s\n", ObjectivesLine(spec, dt).c_str(), ObjectivesLine(spec, tt).c_str());
        if (!dh.empty()) {
          std::printf("held-out: default %s | tuned %s\n", ObjectivesLine(spec, dh).c_str(), ObjectivesLine(spec, th).c_str());
        }
        std::printf("wrote %s/{front.csv, front.svg, best.yaml, best_<k>.yaml, checkpoint.txt, report.md}\n", out_dir.c_str());
      }
    }
    dist.Stop();
    std::filesystem::remove_all(out_dir + "/scratch");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-tune: %s\n", e.what());
    dist.Stop();
    return 1;
  }
}
