#include "tools/wbc-tune/tuner.hpp"

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/default_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>

#include "tools/wbc-tune/controller_template.hpp"

namespace wbc::tune {
namespace {

/// The pagmo problem: bounds and objective count; fitness goes through the
/// same batch path as the batch evaluator (one vector).
struct TuneProblem {
  std::shared_ptr<const BatchObjectives> batch;
  std::vector<double> lb, ub;
  size_t nobj = 2, nix = 0;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return (*batch)(x); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lb, ub}; }
  pagmo::vector_double::size_type get_nobj() const { return nobj; }
  pagmo::vector_double::size_type get_nix() const { return nix; }
  std::string get_name() const { return "wbc-tune controller rollouts"; }
};

/// pagmo user-defined batch evaluator: the whole offspring at once, to the
/// forked workers / MPI ranks behind BatchObjectives.
struct TuneBfe {
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
    return (*p.extract<TuneProblem>()->batch)(dvs);
  }
  std::string get_name() const { return "wbc-tune fork/MPI batch evaluator"; }
};

std::string Hex(double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%a", v);
  return buf;
}

}  // namespace

std::vector<size_t> ParetoFront(const std::vector<Individual>& population) {
  std::vector<size_t> front;
  for (size_t i = 0; i < population.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < population.size() && !dominated; ++j) {
      if (j != i && pagmo::pareto_dominance(population[j].f, population[i].f)) dominated = true;
    }
    // Identical fitness twice: keep the first only.
    for (size_t j = 0; j < i && !dominated; ++j) {
      if (population[j].f == population[i].f) dominated = true;
    }
    if (!dominated) front.push_back(i);
  }
  std::stable_sort(front.begin(), front.end(),
                   [&](size_t a, size_t b) { return population[a].f < population[b].f; });
  return front;
}

TuningState InitialState(const TuningSpec& spec, const ControllerTemplate& controller, const BatchObjectives& batch) {
  TuningState state;
  state.seed = spec.optimizer.seed;
  state.controller_fingerprint = controller.BaseFingerprint();
  const std::vector<double> lb = controller.Lower(), ub = controller.Upper();
  const size_t dim = controller.Dimension(), nix = controller.IntegerDimension();
  std::mt19937_64 rng(spec.optimizer.seed);
  std::vector<std::vector<double>> xs;
  if (spec.optimizer.include_default) xs.push_back(controller.DefaultDecision());
  while (xs.size() < static_cast<size_t>(spec.optimizer.population)) {
    std::vector<double> x(dim);
    for (size_t i = 0; i < dim; ++i) {
      // Integer components: uniform over the integers in [lb, ub].
      if (i >= dim - nix) {
        x[i] = lb[i] + static_cast<double>(rng() % static_cast<uint64_t>(ub[i] - lb[i] + 1.0));
      } else {
        x[i] = lb[i] + (ub[i] - lb[i]) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
      }
    }
    xs.push_back(x);
  }
  std::vector<double> flat;
  for (const auto& x : xs) flat.insert(flat.end(), x.begin(), x.end());
  const std::vector<double> f = batch(flat);
  const size_t nobj = spec.objectives.size();
  for (size_t k = 0; k < xs.size(); ++k) {
    state.population.push_back({xs[k], std::vector<double>(f.begin() + static_cast<long>(k * nobj),
                                                          f.begin() + static_cast<long>((k + 1) * nobj))});
  }
  if (spec.optimizer.include_default) state.default_f = state.population.front().f;
  state.evaluations = xs.size();
  return state;
}

bool Evolve(const TuningSpec& spec, const ControllerTemplate& controller, const BatchObjectives& batch,
            const TunerSettings& settings, TuningState& state) {
  TuneProblem udp;
  udp.batch = std::make_shared<const BatchObjectives>(batch);
  udp.lb = controller.Lower();
  udp.ub = controller.Upper();
  udp.nobj = spec.objectives.size();
  udp.nix = controller.IntegerDimension();
  const pagmo::problem problem(udp);
  const double mutation =
      spec.optimizer.mutation >= 0 ? spec.optimizer.mutation : 1.0 / static_cast<double>(controller.Dimension());
  const auto start = std::chrono::steady_clock::now();
  const uint64_t evaluations_at_start = state.evaluations;
  while (state.generation < settings.generations) {
    if ((settings.stop != nullptr && settings.stop->load()) ||
        (!settings.stop_file.empty() && std::filesystem::exists(settings.stop_file))) {
      return false;
    }
    pagmo::population pop(problem, 0u, static_cast<unsigned>(state.seed));
    for (const Individual& ind : state.population) pop.push_back(ind.x, ind.f);
    // Generation g draws from its own stream: a resumed run is the same run.
    const unsigned seed_g = static_cast<unsigned>((state.seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(state.generation) + 1) >> 32);
    pagmo::nsga2 nsga2(1u, spec.optimizer.crossover, spec.optimizer.eta_c, mutation, spec.optimizer.eta_m, seed_g);
    nsga2.set_bfe(pagmo::bfe{TuneBfe{}});
    pop = nsga2.evolve(pop);
    const auto xs = pop.get_x();
    const auto fs = pop.get_f();
    for (size_t k = 0; k < state.population.size(); ++k) state.population[k] = {xs[k], fs[k]};
    state.evaluations += state.population.size();
    ++state.generation;
    WriteCheckpoint(settings.checkpoint_path, spec, state);
    if (!settings.quiet) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::vector<size_t> front = ParetoFront(state.population);
      std::printf("generation %d/%d: %llu evaluations, %.2f evaluations/s, front %zu, best", state.generation,
                  settings.generations, static_cast<unsigned long long>(state.evaluations),
                  static_cast<double>(state.evaluations - evaluations_at_start) / std::max(wall, 1e-9), front.size());
      for (size_t o = 0; o < spec.objectives.size(); ++o) {
        double best = state.population.front().f[o];
        for (const auto& ind : state.population) best = std::min(best, ind.f[o]);
        std::printf(" %s %.6g", spec.objectives[o].name.c_str(), best);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  return true;
}

void WriteCheckpoint(const std::string& path, const TuningSpec& spec, const TuningState& state) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(tmp + ": cannot write");
    out << "# wbc-tune checkpoint (docs/tuning.md): resume with wbc-tune --resume; values are hex floats\n";
    out << "format 1\n";
    out << "tuning_file " << spec.file << "\n";
    out << "controller " << spec.controller_yaml << " " << state.controller_fingerprint << "\n";
    out << "parameters";
    for (const Parameter& p : spec.parameters) out << " " << p.path;
    out << "\nobjectives";
    for (const Objective& o : spec.objectives) out << " " << o.name;
    out << "\nseed " << state.seed << "\ngeneration " << state.generation << "\nevaluations " << state.evaluations
        << "\npopulation " << state.population.size() << "\ndefault";
    for (double v : state.default_f) out << " " << Hex(v);
    out << "\n";
    for (const Individual& ind : state.population) {
      out << "x";
      for (double v : ind.x) out << " " << Hex(v);
      out << " f";
      for (double v : ind.f) out << " " << Hex(v);
      out << "\n";
    }
  }
  std::filesystem::rename(tmp, path);  // never a half-written checkpoint
}

TuningState ReadCheckpoint(const std::string& path, const TuningSpec& spec, size_t dimension) {
  std::ifstream in(path);
  if (!in) throw TuningError(path + ": cannot open (nothing to resume)");
  TuningState state;
  std::string line;
  int line_no = 0;
  size_t expected = 0;
  auto fail = [&](const std::string& what) { throw TuningError(path + ":" + std::to_string(line_no) + ": " + what); };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "format") {
      int v = 0;
      ls >> v;
      if (v != 1) fail("unknown checkpoint format");
    } else if (key == "parameters") {
      std::string p, all;
      std::vector<std::string> got;
      while (ls >> p) got.push_back(p);
      std::vector<std::string> want;
      for (const Parameter& q : spec.parameters) want.push_back(q.path);
      if (got != want) fail("the checkpoint's parameters are not " + spec.file + "'s");
    } else if (key == "objectives") {
      std::string o;
      std::vector<std::string> got, want;
      while (ls >> o) got.push_back(o);
      for (const Objective& q : spec.objectives) want.push_back(q.name);
      if (got != want) fail("the checkpoint's objectives are not " + spec.file + "'s");
    } else if (key == "seed") {
      ls >> state.seed;
      if (state.seed != spec.optimizer.seed) fail("seed " + std::to_string(state.seed) + " is not the tuning file's");
    } else if (key == "generation") {
      ls >> state.generation;
    } else if (key == "evaluations") {
      ls >> state.evaluations;
    } else if (key == "population") {
      ls >> expected;
    } else if (key == "default") {
      std::string v;
      while (ls >> v) state.default_f.push_back(std::strtod(v.c_str(), nullptr));
    } else if (key == "x") {
      Individual ind;
      std::string v;
      bool in_f = false;
      while (ls >> v) {
        if (v == "f") {
          in_f = true;
          continue;
        }
        (in_f ? ind.f : ind.x).push_back(std::strtod(v.c_str(), nullptr));
      }
      if (ind.x.size() != dimension || ind.f.size() != spec.objectives.size()) fail("individual of the wrong size");
      state.population.push_back(std::move(ind));
    } else if (key == "controller") {
      std::string file;
      ls >> file >> state.controller_fingerprint;
    } else if (key != "tuning_file") {
      fail("unknown line '" + key + "'");
    }
  }
  if (state.population.size() != expected || expected == 0) throw TuningError(path + ": truncated (population)");
  if (static_cast<int>(expected) != spec.optimizer.population) {
    throw TuningError(path + ": population " + std::to_string(expected) + " is not the tuning file's");
  }
  return state;
}

}  // namespace wbc::tune
