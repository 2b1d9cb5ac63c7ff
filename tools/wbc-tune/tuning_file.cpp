#include "tools/wbc-tune/tuning_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "control/config/text_file.hpp"

namespace wbc::tune {
namespace {

namespace fs = std::filesystem;

struct Context {
  std::string file;
  std::string Where(const YAML::Node& n) const {
    return file + ":" + std::to_string(n.Mark().line + 1) + ": ";
  }
  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key, const std::string& problem) const {
    throw TuningError(Where(n) + key + ": " + problem);
  }
  void CheckKeys(const YAML::Node& n, const std::string& key, const std::set<std::string>& known) const {
    if (!n.IsMap()) Fail(n, key, "expected a mapping");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (known.count(k) == 0) {
        std::string list;
        for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
        Fail(kv.first, key + "." + k, "unknown key (known: " + list + ")");
      }
    }
  }
  double Number(const YAML::Node& n, const std::string& key) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) Fail(n, key, "expected a finite number");
    return v;
  }
  long long Integer(const YAML::Node& n, const std::string& key) const {
    const double v = Number(n, key);
    if (v != std::floor(v) || std::fabs(v) > 1e15) Fail(n, key, "expected an integer");
    return static_cast<long long>(v);
  }
  std::string Text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty()) Fail(n, key, "expected a non-empty string");
    return n.Scalar();
  }
};

std::string Resolve(const std::string& p, const std::string& file_dir, const std::string& source_dir) {
  if (fs::path(p).is_absolute()) return p;
  const fs::path near = fs::path(file_dir) / p;
  if (fs::exists(near)) return near.lexically_normal().string();
  return (fs::path(source_dir) / p).lexically_normal().string();
}

Parameter ParseParameter(const Context& c, const YAML::Node& n, const std::string& key) {
  c.CheckKeys(n, key, {"path", "min", "max", "scale", "type", "levels"});
  Parameter p;
  p.line = n.Mark().line + 1;
  if (!n["path"]) c.Fail(n, key, "needs a path (e.g. controller.tasks.com.kp)");
  p.path = c.Text(n["path"], key + ".path");
  if (n["levels"]) {
    if (n["min"] || n["max"] || n["scale"]) c.Fail(n, key, "levels excludes min, max and scale");
    if (n["type"] && c.Text(n["type"], key + ".type") != "level") c.Fail(n["type"], key + ".type", "levels needs type level");
    const YAML::Node& l = n["levels"];
    if (!l.IsSequence() || l.size() == 0) c.Fail(l, key + ".levels", "empty range: expected a list like [off, 0, 1]");
    for (size_t i = 0; i < l.size(); ++i) {
      const std::string k = key + ".levels[" + std::to_string(i) + "]";
      if (l[i].IsScalar() && l[i].Scalar() == "off") {
        p.levels.push_back(-1);
      } else {
        const long long v = c.Integer(l[i], k);
        if (v < 0 || v > 3) c.Fail(l[i], k, "a priority level is 0..3 (kMaxLevels = 4) or off");
        p.levels.push_back(static_cast<int>(v));
      }
    }
    p.kind = ParameterKind::kLevel;
    p.min = 0;
    p.max = static_cast<double>(p.levels.size() - 1);
    if (p.levels.size() < 2) c.Fail(l, key + ".levels", "empty range: one choice only, nothing to learn");
    return p;
  }
  if (!n["min"] || !n["max"]) c.Fail(n, key, "needs min and max (or levels)");
  p.min = c.Number(n["min"], key + ".min");
  p.max = c.Number(n["max"], key + ".max");
  std::string type = n["type"] ? c.Text(n["type"], key + ".type") : "real";
  if (type == "integer") {
    p.kind = ParameterKind::kInteger;
    if (p.min != std::floor(p.min) || p.max != std::floor(p.max)) c.Fail(n, key, "integer bounds must be integers");
  } else if (type != "real") {
    c.Fail(n["type"], key + ".type", "real, integer or level, not '" + type + "'");
  }
  if (!(p.min < p.max)) {
    c.Fail(n, key, "empty range: min (" + std::to_string(p.min) + ") must be below max (" + std::to_string(p.max) + ")");
  }
  if (n["scale"]) {
    const std::string s = c.Text(n["scale"], key + ".scale");
    if (s == "log") {
      if (p.kind != ParameterKind::kReal) c.Fail(n["scale"], key + ".scale", "log needs a real parameter");
      if (p.min <= 0) c.Fail(n["min"], key + ".min", "log scale needs min > 0");
      p.log_scale = true;
    } else if (s != "linear") {
      c.Fail(n["scale"], key + ".scale", "linear or log, not '" + s + "'");
    }
  }
  return p;
}

ScenarioRun ParseScenario(const Context& c, const YAML::Node& n, const std::string& key, const std::string& file_dir,
                          const std::string& source_dir) {
  ScenarioRun s;
  s.line = n.Mark().line + 1;
  YAML::Node body = n;
  if (n.IsScalar()) {
    s.name = n.Scalar();
  } else {
    c.CheckKeys(n, key, {"scenario", "duration", "seed", "push_force", "push_time", "step_length", "step_duration", "steps",
                         "motion"});
    if (!n["scenario"]) c.Fail(n, key, "needs scenario: NAME|PATH");
    s.name = c.Text(n["scenario"], key + ".scenario");
    if (n["duration"]) s.duration_s = c.Number(n["duration"], key + ".duration");
    if (n["seed"]) s.seed = c.Integer(n["seed"], key + ".seed");
    if (n["push_force"]) s.push_force_N = c.Number(n["push_force"], key + ".push_force");
    if (n["push_time"]) s.push_time_s = c.Number(n["push_time"], key + ".push_time");
    if (n["step_length"]) s.step_length_m = c.Number(n["step_length"], key + ".step_length");
    if (n["step_duration"]) s.step_duration_s = c.Number(n["step_duration"], key + ".step_duration");
    if (n["steps"]) s.steps = static_cast<int>(c.Integer(n["steps"], key + ".steps"));
    if (n["steps"] && s.steps < 1) c.Fail(n["steps"], key + ".steps", "must be >= 1");
    if (n["duration"] && s.duration_s <= 0) c.Fail(n["duration"], key + ".duration", "must be > 0");
    if (n["seed"] && s.seed < 0) c.Fail(n["seed"], key + ".seed", "must be >= 0");
    if (n["push_force"] && s.push_force_N < 0) c.Fail(n["push_force"], key + ".push_force", "must be >= 0");
    if (n["motion"]) {
      const std::string m = c.Text(n["motion"], key + ".motion");
      const fs::path mp = fs::path(m).is_absolute() ? fs::path(m) : fs::path(file_dir) / m;
      if (!fs::exists(mp) || fs::is_directory(mp)) {
        c.Fail(n["motion"], key + ".motion", "missing motion file " + mp.string() + " (make one with wbc-teleop-motion)");
      }
      s.motion = mp.lexically_normal().string();
    }
  }
  const fs::path scenario_dir = fs::path(source_dir) / "host_sim" / "scenarios";
  const fs::path as_name = scenario_dir / (s.name + ".yaml");
  const fs::path as_path = fs::path(s.name).is_absolute() ? fs::path(s.name) : fs::path(file_dir) / s.name;
  if (s.name.find('/') == std::string::npos && s.name.find(".yaml") == std::string::npos && fs::exists(as_name)) {
    s.path = as_name.string();
  } else if (fs::exists(as_path) && !fs::is_directory(as_path)) {
    s.path = as_path.lexically_normal().string();
  } else {
    std::string known;
    if (fs::is_directory(scenario_dir)) {
      std::set<std::string> names;
      for (const auto& e : fs::directory_iterator(scenario_dir)) {
        if (e.path().extension() == ".yaml") names.insert(e.path().stem().string());
      }
      for (const auto& name : names) known += (known.empty() ? "" : ", ") + name;
    }
    c.Fail(n, key, "missing scenario '" + s.name + "': neither " + as_name.string() + " nor a file " +
                       as_path.string() + " (known: " + known + ")");
  }
  return s;
}

std::vector<ScenarioRun> ParseScenarioList(const Context& c, const YAML::Node& n, const std::string& key,
                                           const std::string& file_dir, const std::string& source_dir) {
  if (!n.IsSequence() || n.size() == 0) c.Fail(n, key, "expected a non-empty list of scenarios");
  std::vector<ScenarioRun> out;
  for (size_t i = 0; i < n.size(); ++i) {
    out.push_back(ParseScenario(c, n[i], key + "[" + std::to_string(i) + "]", file_dir, source_dir));
  }
  return out;
}

}  // namespace

std::string ScenarioRun::Label() const {
  std::string label = fs::path(name).stem().string();
  char buf[64];
  auto add = [&](const char* what, double v) {
    std::snprintf(buf, sizeof(buf), " %s=%g", what, v);
    label += buf;
  };
  if (duration_s > 0) add("duration", duration_s);
  if (seed >= 0) add("seed", static_cast<double>(seed));
  if (push_force_N >= 0) add("push_force", push_force_N);
  if (push_time_s >= 0) add("push_time", push_time_s);
  if (step_length_m >= 0) add("step_length", step_length_m);
  if (step_duration_s >= 0) add("step_duration", step_duration_s);
  if (steps >= 0) add("steps", steps);
  if (!motion.empty()) label += " motion=" + fs::path(motion).filename().string();
  return label;
}

int MetricIndex(const std::string& name) {
  for (int i = 0; i < kNumMetrics; ++i) {
    if (name == kMetricNames[i]) return i;
  }
  return -1;
}

TuningSpec LoadTuningFile(const std::string& path, const std::string& source_dir) {
  std::string text, error;
  if (!config::ReadTextFile(path, text, error)) throw TuningError(error);
  Context c{path};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw TuningError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw TuningError(path + ":1: expected a mapping (controller, parameters, scenarios, objectives)");
  c.CheckKeys(root, "tuning", {"controller", "robot", "parameters", "scenarios", "objectives", "optimizer"});
  const std::string file_dir = fs::path(path).parent_path().string();
  TuningSpec spec;
  spec.file = path;
  spec.controller_yaml = Resolve(root["controller"] ? c.Text(root["controller"], "controller")
                                                    : "boards/default_robot/controller.yaml",
                                 file_dir, source_dir);
  spec.robot_yaml = Resolve(root["robot"] ? c.Text(root["robot"], "robot") : "boards/default_robot/robot.yaml",
                            file_dir, source_dir);
  if (!fs::exists(spec.controller_yaml)) {
    c.Fail(root["controller"] ? root["controller"] : root, "controller", "no file " + spec.controller_yaml);
  }
  if (!fs::exists(spec.robot_yaml)) c.Fail(root["robot"] ? root["robot"] : root, "robot", "no file " + spec.robot_yaml);

  const YAML::Node params = root["parameters"];
  if (!params) c.Fail(root, "parameters", "missing: the list of entries to learn");
  if (!params.IsSequence() || params.size() == 0) c.Fail(params, "parameters", "expected a non-empty list");
  std::set<std::string> seen;
  for (size_t i = 0; i < params.size(); ++i) {
    Parameter p = ParseParameter(c, params[i], "parameters[" + std::to_string(i) + "]");
    if (!seen.insert(p.path).second) c.Fail(params[i], "parameters[" + std::to_string(i) + "]", "path " + p.path + " given twice");
    spec.parameters.push_back(std::move(p));
  }

  const YAML::Node sc = root["scenarios"];
  if (!sc) c.Fail(root, "scenarios", "missing: training (and held_out) lists");
  c.CheckKeys(sc, "scenarios", {"training", "held_out"});
  if (!sc["training"]) c.Fail(sc, "scenarios.training", "missing: the scenarios to tune on");
  spec.training = ParseScenarioList(c, sc["training"], "scenarios.training", file_dir, source_dir);
  if (sc["held_out"]) spec.held_out = ParseScenarioList(c, sc["held_out"], "scenarios.held_out", file_dir, source_dir);

  const YAML::Node obj = root["objectives"];
  if (!obj) c.Fail(root, "objectives", "missing: at least two objectives");
  if (!obj.IsSequence() || obj.size() < 2) c.Fail(obj, "objectives", "NSGA-II needs a list of at least two objectives");
  for (size_t i = 0; i < obj.size(); ++i) {
    const std::string key = "objectives[" + std::to_string(i) + "]";
    c.CheckKeys(obj[i], key, {"name", "terms"});
    Objective o;
    o.name = obj[i]["name"] ? c.Text(obj[i]["name"], key + ".name") : "f" + std::to_string(i);
    const YAML::Node terms = obj[i]["terms"];
    if (!terms || !terms.IsMap() || terms.size() == 0) c.Fail(obj[i], key + ".terms", "expected {metric: coefficient, ...}");
    for (const auto& kv : terms) {
      const std::string m = kv.first.as<std::string>();
      const int index = MetricIndex(m);
      if (index < 0) {
        std::string list;
        for (const char* name : kMetricNames) list += (list.empty() ? "" : ", ") + std::string(name);
        c.Fail(kv.first, key + ".terms." + m, "unknown metric (known: " + list + ")");
      }
      o.terms.push_back({index, c.Number(kv.second, key + ".terms." + m)});
    }
    spec.objectives.push_back(std::move(o));
  }

  if (const YAML::Node o = root["optimizer"]) {
    c.CheckKeys(o, "optimizer", {"population", "generations", "seed", "crossover", "eta_c", "mutation", "eta_m",
                                 "include_default"});
    OptimizerSettings& s = spec.optimizer;
    if (o["population"]) s.population = static_cast<int>(c.Integer(o["population"], "optimizer.population"));
    if (o["generations"]) s.generations = static_cast<int>(c.Integer(o["generations"], "optimizer.generations"));
    if (o["seed"]) s.seed = static_cast<uint64_t>(c.Integer(o["seed"], "optimizer.seed"));
    if (o["crossover"]) s.crossover = c.Number(o["crossover"], "optimizer.crossover");
    if (o["eta_c"]) s.eta_c = c.Number(o["eta_c"], "optimizer.eta_c");
    if (o["mutation"]) s.mutation = c.Number(o["mutation"], "optimizer.mutation");
    if (o["eta_m"]) s.eta_m = c.Number(o["eta_m"], "optimizer.eta_m");
    if (o["include_default"]) {
      if (!YAML::convert<bool>::decode(o["include_default"], s.include_default)) {
        c.Fail(o["include_default"], "optimizer.include_default", "expected true or false");
      }
    }
    if (s.population < 8 || s.population % 4 != 0) {
      c.Fail(o["population"] ? o["population"] : o, "optimizer.population", "NSGA-II needs a multiple of 4, at least 8");
    }
    if (s.generations < 0) c.Fail(o["generations"], "optimizer.generations", "must be >= 0");
    if (s.crossover < 0 || s.crossover >= 1) c.Fail(o["crossover"], "optimizer.crossover", "must be in [0, 1)");
    if (o["mutation"] && (s.mutation < 0 || s.mutation > 1)) c.Fail(o["mutation"], "optimizer.mutation", "must be in [0, 1]");
  }
  return spec;
}

}  // namespace wbc::tune
