#include "control/behaviour/footstep_plan_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "control/config/text_file.hpp"

namespace wbc::behaviour {

namespace {

// Reads a finite double at `key`; false with the message in error.
bool ReadDouble(const YAML::Node& node, const std::string& key, double& value, std::string& error) {
  try {
    value = node.as<double>();
  } catch (const std::exception&) {
    error = key + ": must be a number";
    return false;
  }
  if (!std::isfinite(value)) {
    error = key + ": must be finite";
    return false;
  }
  return true;
}

bool ReadVector(const YAML::Node& node, const std::string& key, int size, double* out, std::string& error) {
  static const char* const kShapes[] = {"", "", "", "[x, y, z]", "[x, y, z, w]"};
  if (!node.IsSequence() || static_cast<int>(node.size()) != size) {
    error = key + ": must be " + kShapes[size];
    return false;
  }
  for (int i = 0; i < size; ++i) {
    if (!ReadDouble(node[static_cast<std::size_t>(i)], key + "[" + std::to_string(i) + "]", out[i], error)) return false;
  }
  return true;
}

bool ReadOptional(const YAML::Node& map, const char* name, const std::string& where, double& value,
                  std::string& error) {
  const YAML::Node n = map[name];
  if (!n) return true;
  return ReadDouble(n, where + "." + name, value, error);
}

bool ParseRoot(const YAML::Node& root, FootstepPlan& plan, std::string& error) {
  const YAML::Node fp = root["footstep_plan"];
  if (!fp || !fp.IsMap()) {
    error = "no top-level `footstep_plan:` map";
    return false;
  }
  FootstepPlan out;
  if (!ReadOptional(fp, "final_transfer_duration", "footstep_plan", out.final_transfer_duration_s, error)) return false;
  Footstep defaults;
  if (const YAML::Node d = fp["defaults"]) {
    if (!d.IsMap()) {
      error = "footstep_plan.defaults: must be a map";
      return false;
    }
    const std::string w = "footstep_plan.defaults";
    if (!ReadOptional(d, "transfer_duration", w, defaults.transfer_duration_s, error) ||
        !ReadOptional(d, "swing_duration", w, defaults.swing_duration_s, error) ||
        !ReadOptional(d, "swing_apex", w, defaults.swing_apex_m, error)) {
      return false;
    }
  }
  const YAML::Node steps = fp["steps"];
  if (!steps || !steps.IsSequence()) {
    error = "footstep_plan.steps: must be a list";
    return false;
  }
  if (steps.size() > static_cast<std::size_t>(kMaxFootsteps)) {
    error = "footstep_plan.steps: " + std::to_string(steps.size()) + " steps, at most " +
            std::to_string(kMaxFootsteps);
    return false;
  }
  int i = 0;
  for (const YAML::Node& s : steps) {
    const std::string w = "footstep_plan.steps[" + std::to_string(i) + "]";
    ++i;
    if (!s.IsMap()) {
      error = w + ": must be a map";
      return false;
    }
    Footstep step = defaults;
    const YAML::Node foot = s["foot"];
    const std::string foot_name = foot && foot.IsScalar() ? foot.as<std::string>() : "";
    if (foot_name == "left") {
      step.swing_foot = Foot::kLeft;
    } else if (foot_name == "right") {
      step.swing_foot = Foot::kRight;
    } else {
      error = w + ".foot: must be left or right";
      return false;
    }
    const YAML::Node pos = s["position"];
    if (!pos) {
      error = w + ".position: missing";
      return false;
    }
    double p[3];
    if (!ReadVector(pos, w + ".position", 3, p, error)) return false;
    step.target.p_W = Eigen::Vector3d(p[0], p[1], p[2]);
    const int orientations = (s["yaw"] ? 1 : 0) + (s["rpy"] ? 1 : 0) + (s["quaternion"] ? 1 : 0);
    if (orientations > 1) {
      error = w + ": give one of yaw, rpy, quaternion";
      return false;
    }
    if (s["yaw"]) {
      double yaw = 0.0;
      if (!ReadDouble(s["yaw"], w + ".yaw", yaw, error)) return false;
      step.target.q_W = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    } else if (s["rpy"]) {
      double r[3];
      if (!ReadVector(s["rpy"], w + ".rpy", 3, r, error)) return false;
      step.target.q_W = Eigen::Quaterniond(Eigen::AngleAxisd(r[2], Eigen::Vector3d::UnitZ()) *
                                           Eigen::AngleAxisd(r[1], Eigen::Vector3d::UnitY()) *
                                           Eigen::AngleAxisd(r[0], Eigen::Vector3d::UnitX()));
    } else if (s["quaternion"]) {
      double q[4];
      if (!ReadVector(s["quaternion"], w + ".quaternion", 4, q, error)) return false;
      const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
      if (std::abs(quat.norm() - 1.0) > 1e-6) {
        error = w + ".quaternion: must be unit (norm " + std::to_string(quat.norm()) + ")";
        return false;
      }
      step.target.q_W = quat;
    }
    if (!ReadOptional(s, "transfer_duration", w, step.transfer_duration_s, error) ||
        !ReadOptional(s, "swing_duration", w, step.swing_duration_s, error) ||
        !ReadOptional(s, "swing_apex", w, step.swing_apex_m, error)) {
      return false;
    }
    out.Push(step);
  }
  int bad = -1;
  const PlanCheck check = CheckPlan(out, &bad);
  if (check != PlanCheck::kOk) {
    error = bad >= 0 ? "footstep_plan.steps[" + std::to_string(bad) + "]: " + ToString(check)
                     : std::string("footstep_plan: ") + ToString(check);
    return false;
  }
  plan = out;
  return true;
}

}  // namespace

bool ParseFootstepPlan(const std::string& yaml_text, FootstepPlan& plan, std::string& error) {
  try {
    return ParseRoot(YAML::Load(yaml_text), plan, error);
  } catch (const YAML::Exception& e) {
    error = std::string("YAML: ") + e.what();
    return false;
  }
}

bool LoadFootstepPlan(const std::string& path, FootstepPlan& plan, std::string& error) {
  return wbc::config::ParseTextFile(path, error, [&](const std::string& text, std::string& e) {
    return ParseFootstepPlan(text, plan, e);
  });
}

}  // namespace wbc::behaviour
