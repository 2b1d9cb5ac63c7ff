#include "tools/wbc-tune/controller_template.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "control/config/text_file.hpp"
#include "firmware/central/whole_body/whole_body_setup_yaml.hpp"
#include "boards/default_robot/generated/default_robot_model.hpp"

namespace wbc::tune {
namespace {

std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

std::string Format(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

std::string Where(const TuningSpec& spec, const Parameter& p) {
  return spec.file + ":" + std::to_string(p.line) + ": " + p.path + ": ";
}

}  // namespace

ControllerTemplate::ControllerTemplate(const TuningSpec& spec) : spec_(spec) {
  std::string text, error;
  if (!config::ReadTextFile(spec.controller_yaml, text, error)) throw TuningError(error);
  uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char ch : text) h = (h ^ ch) * 0x100000001b3ull;
  char hex[24];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h));
  fingerprint_ = hex;
  try {
    base_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw TuningError(spec.controller_yaml + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  for (size_t i = 0; i < spec_.parameters.size(); ++i) {
    if (spec_.parameters[i].kind == ParameterKind::kReal) order_.push_back(i);
  }
  for (size_t i = 0; i < spec_.parameters.size(); ++i) {
    if (spec_.parameters[i].kind != ParameterKind::kReal) {
      order_.push_back(i);
      ++integer_count_;
    }
  }
  YAML::Node probe = YAML::Clone(base_);
  for (const Parameter& p : spec_.parameters) Resolve(probe, p);  // throws for an unknown path
}

ControllerTemplate::Target ControllerTemplate::Resolve(YAML::Node root, const Parameter& p) const {
  const std::vector<std::string> parts = Split(p.path);
  if (parts.size() < 2) throw TuningError(Where(spec_, p) + "unknown parameter: expected a dotted path like controller.tasks.com.kp");
  // Node::operator= writes through to the referenced node: walk with reset().
  YAML::Node node;
  node.reset(root);
  std::string walked;
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    const std::string& part = parts[k];
    YAML::Node next;
    bool found = false;
    std::vector<std::string> known;
    if (node.IsMap()) {
      for (const auto& kv : node) known.push_back(kv.first.as<std::string>());
      if (node[part]) {
        next.reset(node[part]);
        found = true;
      }
    } else if (node.IsSequence()) {
      // Lists of named entries (tasks, contacts) are addressed by name.
      for (size_t i = 0; i < node.size(); ++i) {
        if (node[i].IsMap() && node[i]["name"]) {
          known.push_back(node[i]["name"].as<std::string>());
          if (!found && node[i]["name"].as<std::string>() == part) {
            next.reset(node[i]);
            found = true;
          }
        }
      }
    }
    if (!found) {
      std::string list;
      for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
      throw TuningError(Where(spec_, p) + "unknown parameter: no '" + part + "' in " +
                        (walked.empty() ? spec_.controller_yaml : walked) + " (known: " + list + ")");
    }
    walked += (walked.empty() ? "" : ".") + part;
    node.reset(next);
  }
  if (!node.IsMap()) throw TuningError(Where(spec_, p) + "unknown parameter: " + walked + " is not a mapping");
  const std::string& leaf = parts.back();
  if (p.kind == ParameterKind::kLevel) {
    if (leaf != "level" || !node["type"]) {
      throw TuningError(Where(spec_, p) + "a levels parameter addresses a task's level (controller.tasks.NAME.level)");
    }
  } else if (node[leaf] && !node[leaf].IsScalar()) {
    throw TuningError(Where(spec_, p) + "is not a single number in " + spec_.controller_yaml + " (a list?): tune a scalar");
  }
  Target t;
  t.parent.reset(node);
  t.leaf = leaf;
  return t;
}

std::vector<double> ControllerTemplate::Lower() const {
  std::vector<double> lb;
  for (size_t i = 0; i < order_.size(); ++i) {
    const Parameter& p = ParameterAt(i);
    lb.push_back(p.log_scale ? std::log10(p.min) : p.min);
  }
  return lb;
}

std::vector<double> ControllerTemplate::Upper() const {
  std::vector<double> ub;
  for (size_t i = 0; i < order_.size(); ++i) {
    const Parameter& p = ParameterAt(i);
    ub.push_back(p.log_scale ? std::log10(p.max) : p.max);
  }
  return ub;
}

double ControllerTemplate::NaturalValue(size_t i, double x) const {
  const Parameter& p = ParameterAt(i);
  switch (p.kind) {
    case ParameterKind::kReal: return p.log_scale ? std::pow(10.0, x) : x;
    case ParameterKind::kInteger: return std::round(x);
    case ParameterKind::kLevel: {
      const long idx = std::clamp(std::lround(x), 0L, static_cast<long>(p.levels.size()) - 1);
      return p.levels[static_cast<size_t>(idx)];
    }
  }
  return x;
}

std::vector<double> ControllerTemplate::DefaultDecision(std::vector<std::string>* clipped) const {
  YAML::Node root = YAML::Clone(base_);
  std::vector<double> x;
  const std::vector<double> lb = Lower(), ub = Upper();
  for (size_t i = 0; i < order_.size(); ++i) {
    const Parameter& p = ParameterAt(i);
    const Target t = Resolve(root, p);
    double v = 0.0;
    bool outside = false;
    if (p.kind == ParameterKind::kLevel) {
      const bool enabled = !t.parent["enabled"] || t.parent["enabled"].as<bool>();
      const int level = t.parent["level"] ? t.parent["level"].as<int>() : 0;
      const int want = enabled ? level : -1;
      const auto it = std::find(p.levels.begin(), p.levels.end(), want);
      outside = it == p.levels.end();
      v = outside ? 0.0 : static_cast<double>(it - p.levels.begin());
    } else if (t.parent[t.leaf]) {
      const double natural = t.parent[t.leaf].as<double>();
      if (p.log_scale) {
        outside = natural <= 0;
        v = natural > 0 ? std::log10(natural) : lb[i];
      } else {
        v = natural;
      }
    } else {
      v = 0.5 * (lb[i] + ub[i]);  // not in the file: the middle of the range
      if (p.kind == ParameterKind::kInteger) v = std::round(v);
    }
    if (v < lb[i] || v > ub[i]) outside = true;
    v = std::clamp(v, lb[i], ub[i]);
    if (outside && clipped != nullptr) clipped->push_back(p.path);
    x.push_back(v);
  }
  return x;
}

void ControllerTemplate::SetValue(YAML::Node root, const Parameter& p, double natural) const {
  Target t = Resolve(root, p);
  if (p.kind == ParameterKind::kLevel) {
    if (natural < 0) {
      t.parent["enabled"] = false;
    } else {
      t.parent["enabled"] = true;
      t.parent["level"] = Format(natural);
    }
    return;
  }
  t.parent[t.leaf] = Format(natural);
}

std::string ControllerTemplate::Emit(const std::vector<double>& x) const {
  YAML::Node root = YAML::Clone(base_);
  for (size_t i = 0; i < order_.size() && i < x.size(); ++i) SetValue(root, ParameterAt(i), NaturalValue(i, x[i]));
  YAML::Emitter out;
  out << root;
  std::string text = "# Written by wbc-tune from " + spec_.controller_yaml + " and " + spec_.file +
                     " (docs/tuning.md).\n# Tuned values:\n";
  for (size_t i = 0; i < order_.size() && i < x.size(); ++i) {
    const double v = NaturalValue(i, x[i]);
    text += "#   " + ParameterAt(i).path + " = " +
            (ParameterAt(i).kind == ParameterKind::kLevel && v < 0 ? std::string("off") : Format(v)) + "\n";
  }
  return text + out.c_str() + "\n";
}

std::string LoadThroughProjectLoader(const std::string& yaml_text, const std::string& path) {
  {
    std::ofstream f(path);
    if (!f) return path + ": cannot write";
    f << yaml_text;
  }
  central::WholeBodyRobotSetup<robots::default_robot::Model> setup;
  std::string error;
  if (!central::LoadWholeBodySetup(path, setup, error)) return error.empty() ? "refused" : error;
  return "";
}

void ControllerTemplate::CheckAgainstLoader(const std::string& scratch_dir) const {
  std::filesystem::create_directories(scratch_dir);
  const std::string path = scratch_dir + "/check_controller.yaml";
  auto emit_one = [&](size_t i, double x) {
    YAML::Node root = YAML::Clone(base_);
    SetValue(root, ParameterAt(i), NaturalValue(i, x));
    YAML::Emitter out;
    out << root;
    return std::string(out.c_str()) + "\n";
  };
  {
    YAML::Emitter out;
    out << base_;
    const std::string error = LoadThroughProjectLoader(std::string(out.c_str()) + "\n", path);
    if (!error.empty()) throw TuningError(spec_.controller_yaml + ": the starting configuration does not load: " + error);
  }
  // One parameter at a time (at its starting value and at both bounds), so
  // that a refusal names the tuning file's line; then all at their starting values.
  const std::vector<double> x0 = DefaultDecision(), lb = Lower(), ub = Upper();
  for (size_t i = 0; i < order_.size(); ++i) {
    for (const double x : {x0[i], lb[i], ub[i]}) {
      const std::string error = LoadThroughProjectLoader(emit_one(i, x), path);
      if (!error.empty()) {
        throw TuningError(Where(spec_, ParameterAt(i)) + "the controller loader refuses the value " +
                          Format(NaturalValue(i, x)) + ": " + error);
      }
    }
  }
  const std::string error = LoadThroughProjectLoader(Emit(x0), path);
  if (!error.empty()) throw TuningError(spec_.file + ": the starting values together do not load: " + error);
  std::filesystem::remove(path);
}

}  // namespace wbc::tune
