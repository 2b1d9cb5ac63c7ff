// Host-only YAML front end of ControllerConfig (schema in the header).
#include "control/wbc/controller_config_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <yaml-cpp/yaml.h>

#include <cstdio>

#include "control/config/text_file.hpp"
#include "control/wbc/contact_model.hpp"

namespace wbc::whole_body {
namespace {

struct ParseError {
  std::string message;
};

class Reader {
 public:
  Reader(std::string file, const ModelNames& names) : file_(std::move(file)), names_(names) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw ParseError{file_ + ": " + key + ": " + what};
  }

  double Number(const YAML::Node& n, const std::string& key) const {
    double value = 0.0;
    try {
      value = n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(key, "expected a number");
    }
    // YAML's .inf / .nan are numbers to the parser; no setting of the
    // controller means one (an infinite weight breaks the QP's factor).
    if (!std::isfinite(value)) Fail(key, "expected a finite number");
    return value;
  }
  int Integer(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<int>();
    } catch (const YAML::Exception&) {
      Fail(key, "expected an integer");
    }
  }
  bool Bool(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(key, "expected true or false");
    }
  }
  std::string String(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(key, "expected a name");
    return n.as<std::string>();
  }
  void Name(const YAML::Node& n, const std::string& key, char (&out)[kNameLength]) const {
    const std::string s = String(n, key);
    if (s.empty() || s.size() >= static_cast<std::size_t>(kNameLength)) {
      Fail(key, "name must have 1.." + std::to_string(kNameLength - 1) + " characters");
    }
    std::snprintf(out, kNameLength, "%s", s.c_str());
  }
  int Frame(const YAML::Node& n, const std::string& key) const {
    const std::string s = String(n, key);
    for (std::size_t i = 0; i < names_.frames.size(); ++i) {
      if (names_.frames[i] == s) return static_cast<int>(i);
    }
    Fail(key, "unknown frame '" + s + "'");
  }
  int Joint(const std::string& s, const std::string& key) const {
    for (std::size_t i = 0; i < names_.joints.size(); ++i) {
      if (names_.joints[i] == s) return static_cast<int>(i);
    }
    Fail(key, "unknown joint '" + s + "'");
  }
  template <class E, std::size_t N>
  E Enum(const YAML::Node& n, const std::string& key, const std::array<std::pair<const char*, E>, N>& table) const {
    const std::string s = String(n, key);
    std::string options;
    for (const auto& [name, value] : table) {
      if (s == name) return value;
      options += (options.empty() ? "" : ", ") + std::string(name);
    }
    Fail(key, "unknown value '" + s + "' (one of: " + options + ")");
  }
  std::array<double, 6> SixOrOne(const YAML::Node& n, const std::string& key) const {
    std::array<double, 6> out{};
    if (n.IsSequence()) {
      if (n.size() != 6) Fail(key, "expected one number or a list of 6");
      for (std::size_t i = 0; i < 6; ++i) out[i] = Number(n[i], key + "[" + std::to_string(i) + "]");
    } else {
      out.fill(Number(n, key));
    }
    return out;
  }
  void CheckKeys(const YAML::Node& n, const std::string& key, std::initializer_list<const char*> allowed) const {
    if (!n.IsMap()) Fail(key, "expected a mapping");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      bool ok = false;
      for (const char* a : allowed) ok = ok || k == a;
      if (!ok) Fail(key + "." + k, "unknown key");
    }
  }

  void Contact(const YAML::Node& n, const std::string& key, ContactConfig& c) const {
    CheckKeys(n, key, {"name", "frame", "model", "corners", "friction", "cop_margin", "normal_force", "ramp_time",
                       "hard_no_acceleration", "no_acceleration_weight", "active"});
    if (!n["name"]) Fail(key + ".name", "missing");
    Name(n["name"], key + ".name", c.name);
    if (!n["frame"]) Fail(key + ".frame", "missing");
    c.frame = Frame(n["frame"], key + ".frame");
    if (n["model"]) {
      c.model = Enum(n["model"], key + ".model",
                     std::array<std::pair<const char*, ContactModel>, 3>{{{"surface", ContactModel::kSurface},
                                                                          {"points", ContactModel::kPoints},
                                                                          {"pyramid", ContactModel::kPyramid}}});
    }
    if (n["corners"]) {
      const YAML::Node cs = n["corners"];
      if (!cs.IsSequence() || cs.size() < 1 || cs.size() > static_cast<std::size_t>(kMaxCorners)) {
        Fail(key + ".corners", "expected a list of 1..4 points [x, y, z]");
      }
      c.num_corners = static_cast<int>(cs.size());
      for (std::size_t i = 0; i < cs.size(); ++i) {
        const std::string k = key + ".corners[" + std::to_string(i) + "]";
        if (!cs[i].IsSequence() || cs[i].size() != 3) Fail(k, "expected [x, y, z]");
        for (std::size_t a = 0; a < 3; ++a) c.corners[i][a] = Number(cs[i][a], k);
      }
    } else {
      int k = 0;
      for (const auto& p : names_.contact_points) {
        if (p.frame == c.frame && k < kMaxCorners) c.corners[static_cast<std::size_t>(k++)] = p.p_FC;
      }
      if (k == 0) Fail(key + ".corners", "missing, and the model has no contact points on this frame");
      c.num_corners = k;
    }
    if (n["friction"]) c.friction = Number(n["friction"], key + ".friction");
    if (n["cop_margin"]) c.cop_margin = Number(n["cop_margin"], key + ".cop_margin");
    if (n["normal_force"]) {
      const YAML::Node f = n["normal_force"];
      if (!f.IsSequence() || f.size() != 2) Fail(key + ".normal_force", "expected [min, max]");
      c.min_normal_force = Number(f[0], key + ".normal_force[0]");
      c.max_normal_force = Number(f[1], key + ".normal_force[1]");
    }
    if (n["ramp_time"]) c.ramp_time = Number(n["ramp_time"], key + ".ramp_time");
    if (n["hard_no_acceleration"]) c.hard_no_acceleration = Bool(n["hard_no_acceleration"], key + ".hard_no_acceleration");
    if (n["no_acceleration_weight"]) c.no_acceleration_weight = Number(n["no_acceleration_weight"], key + ".no_acceleration_weight");
    if (n["active"]) c.active_at_start = Bool(n["active"], key + ".active");
    if (!(c.friction > 0.0)) Fail(key + ".friction", "must be positive");
    if (!(c.min_normal_force >= 0.0 && c.max_normal_force >= c.min_normal_force)) {
      Fail(key + ".normal_force", "need 0 <= min <= max");
    }
    if (!(c.ramp_time >= 0.0)) Fail(key + ".ramp_time", "must be >= 0");
    const SoleRectangle r = SoleRectangleOf(c);
    if (!(c.cop_margin >= 0.0) ||
        !(2.0 * c.cop_margin < std::min(r.x_max - r.x_min, r.y_max - r.y_min) || c.cop_margin == 0.0)) {
      Fail(key + ".cop_margin", "need 0 <= margin < half the corners' rectangle");
    }
  }

  int ContactIndex(const YAML::Node& n, const std::string& key, const ControllerConfig& cfg) const {
    const std::string s = String(n, key);
    for (int i = 0; i < cfg.num_contacts; ++i) {
      if (s == cfg.contacts[static_cast<std::size_t>(i)].name) return i;
    }
    Fail(key, "unknown contact '" + s + "' (contacts come before tasks)");
  }

  void Task(const YAML::Node& n, const std::string& key, const ControllerConfig& cfg, TaskConfig& t) const {
    CheckKeys(n, key, {"name", "type", "weight", "level", "enabled", "frame", "contact", "contact_b", "axes",
                       "free_axis", "kp", "kd", "joint_gain_scale", "joint_weight"});
    if (!n["name"]) Fail(key + ".name", "missing");
    Name(n["name"], key + ".name", t.name);
    if (!n["type"]) Fail(key + ".type", "missing");
    t.type = Enum(n["type"], key + ".type",
                  std::array<std::pair<const char*, TaskType>, 16>{{
                      {"frame_pose", TaskType::kFramePose},
                      {"frame_position", TaskType::kFramePosition},
                      {"frame_orientation", TaskType::kFrameOrientation},
                      {"com", TaskType::kCenterOfMass},
                      {"linear_momentum_rate", TaskType::kLinearMomentumRate},
                      {"angular_momentum_rate", TaskType::kAngularMomentumRate},
                      {"posture", TaskType::kPosture},
                      {"cop", TaskType::kCop},
                      {"weight_distribution", TaskType::kWeightDistribution},
                      {"contact_no_acceleration", TaskType::kContactNoAcceleration},
                      {"regularize_acceleration", TaskType::kRegularizeAcceleration},
                      {"regularize_torque", TaskType::kRegularizeTorque},
                      {"regularize_force", TaskType::kRegularizeForce},
                      {"torque_change", TaskType::kTorqueChange},
                      {"friction_use", TaskType::kFrictionUse},
                      {"wrench_change", TaskType::kWrenchChange},
                  }});
    if (n["weight"]) t.weight = Number(n["weight"], key + ".weight");
    if (!(t.weight >= 0.0)) Fail(key + ".weight", "must be >= 0");
    if (n["level"]) t.level = Integer(n["level"], key + ".level");
    if (t.level < 0 || t.level >= kMaxLevels) Fail(key + ".level", "must be in 0.." + std::to_string(kMaxLevels - 1));
    if (n["enabled"]) t.enabled = Bool(n["enabled"], key + ".enabled");
    const bool frame_task = t.type == TaskType::kFramePose || t.type == TaskType::kFramePosition ||
                            t.type == TaskType::kFrameOrientation;
    if (n["frame"]) t.frame = Frame(n["frame"], key + ".frame");
    if (frame_task && t.frame < 0) Fail(key + ".frame", "missing (a frame task)");
    if (n["contact"]) t.contact = ContactIndex(n["contact"], key + ".contact", cfg);
    if (n["contact_b"]) t.contact_b = ContactIndex(n["contact_b"], key + ".contact_b", cfg);
    const bool contact_task = t.type == TaskType::kCop || t.type == TaskType::kContactNoAcceleration ||
                              t.type == TaskType::kWeightDistribution;
    if (contact_task && t.contact < 0) Fail(key + ".contact", "missing (a contact task)");
    if (t.type == TaskType::kWeightDistribution && t.contact_b < 0) Fail(key + ".contact_b", "missing");
    if (n["axes"]) {
      const YAML::Node a = n["axes"];
      if (!a.IsSequence()) Fail(key + ".axes", "expected a list of x y z rx ry rz");
      t.axes.fill(false);
      static const char* kAxes[6] = {"x", "y", "z", "rx", "ry", "rz"};
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string s = String(a[i], key + ".axes[" + std::to_string(i) + "]");
        bool found = false;
        for (std::size_t k = 0; k < 6; ++k) {
          if (s == kAxes[k]) {
            t.axes[k] = true;
            found = true;
          }
        }
        if (!found) Fail(key + ".axes[" + std::to_string(i) + "]", "unknown axis '" + s + "'");
      }
    }
    if (n["free_axis"]) {
      const YAML::Node a = n["free_axis"];
      if (!a.IsSequence() || a.size() != 3) Fail(key + ".free_axis", "expected [x, y, z]");
      t.free_axis = true;
      for (std::size_t i = 0; i < 3; ++i) t.free_axis_D[i] = Number(a[i], key + ".free_axis");
      const double norm2 = t.free_axis_D[0] * t.free_axis_D[0] + t.free_axis_D[1] * t.free_axis_D[1] +
                           t.free_axis_D[2] * t.free_axis_D[2];
      if (!(norm2 > 1e-12)) Fail(key + ".free_axis", "must not be zero");
    }
    if (n["kp"]) t.kp = SixOrOne(n["kp"], key + ".kp");
    if (n["kd"]) t.kd = SixOrOne(n["kd"], key + ".kd");
    for (const char* field : {"joint_gain_scale", "joint_weight"}) {
      if (!n[field]) continue;
      const std::string k = key + "." + field;
      const YAML::Node m = n[field];
      if (!m.IsMap()) Fail(k, "expected {joint: value, ...}");
      auto& arr = std::string(field) == "joint_weight" ? t.joint_weight : t.joint_gain_scale;
      for (const auto& kv : m) {
        const std::string jn = kv.first.as<std::string>();
        const int j = Joint(jn, k + "." + jn);
        arr[static_cast<std::size_t>(j)] = Number(kv.second, k + "." + jn);
      }
    }
  }

  void Controller(const YAML::Node& root, ControllerConfig& cfg) const {
    if (!root.IsMap() || !root["controller"]) Fail("controller", "missing top-level section");
    const YAML::Node n = root["controller"];
    const std::string key = "controller";
    CheckKeys(n, key, {"formulation", "priorities", "strict_mode", "slack_tolerance", "dt", "position_limit_horizon",
                       "position_limits", "velocity_limits", "torque_limits", "relax_joint_limits",
                       "joint_limit_soft_weight", "torque_limit_scale",
                       "velocity_limit_scale", "safe_decay", "max_qp_iterations", "warm_start", "contacts", "tasks"});
    if (n["formulation"]) {
      cfg.formulation = Enum(n["formulation"], key + ".formulation",
                             std::array<std::pair<const char*, Formulation>, 2>{
                                 {{"full", Formulation::kFull}, {"reduced", Formulation::kReduced}}});
    }
    if (n["priorities"]) {
      cfg.priorities = Enum(n["priorities"], key + ".priorities",
                            std::array<std::pair<const char*, Priorities>, 2>{
                                {{"weighted", Priorities::kWeighted}, {"strict", Priorities::kStrict}}});
    }
    if (n["strict_mode"]) {
      cfg.strict_mode = Enum(n["strict_mode"], key + ".strict_mode",
                             std::array<std::pair<const char*, StrictMode>, 2>{
                                 {{"equality", StrictMode::kEquality}, {"slack", StrictMode::kSlackBound}}});
    }
    auto number = [&](const char* k, double& out) {
      if (n[k]) out = Number(n[k], key + "." + k);
    };
    auto boolean = [&](const char* k, bool& out) {
      if (n[k]) out = Bool(n[k], key + "." + k);
    };
    number("slack_tolerance", cfg.slack_tolerance);
    number("dt", cfg.dt);
    number("position_limit_horizon", cfg.position_limit_horizon);
    number("torque_limit_scale", cfg.torque_limit_scale);
    number("velocity_limit_scale", cfg.velocity_limit_scale);
    number("safe_decay", cfg.safe_decay);
    boolean("position_limits", cfg.position_limits);
    boolean("velocity_limits", cfg.velocity_limits);
    boolean("torque_limits", cfg.torque_limits);
    boolean("relax_joint_limits", cfg.relax_joint_limits);
    number("joint_limit_soft_weight", cfg.joint_limit_soft_weight);
    if (!(cfg.joint_limit_soft_weight > 0.0)) Fail(key + ".joint_limit_soft_weight", "must be positive");
    boolean("warm_start", cfg.warm_start);
    if (n["max_qp_iterations"]) cfg.max_qp_iterations = Integer(n["max_qp_iterations"], key + ".max_qp_iterations");
    if (!(cfg.dt > 0.0)) Fail(key + ".dt", "must be positive");
    if (!(cfg.position_limit_horizon > 0.0)) Fail(key + ".position_limit_horizon", "must be positive");
    if (!(cfg.safe_decay >= 0.0 && cfg.safe_decay <= 1.0)) Fail(key + ".safe_decay", "must be in [0, 1]");
    if (n["contacts"]) {
      const YAML::Node cs = n["contacts"];
      if (!cs.IsSequence()) Fail(key + ".contacts", "expected a list");
      if (cs.size() > static_cast<std::size_t>(kMaxConfigContacts)) Fail(key + ".contacts", "more than 4 contacts");
      cfg.num_contacts = 0;
      for (std::size_t i = 0; i < cs.size(); ++i) {
        Contact(cs[i], key + ".contacts[" + std::to_string(i) + "]", cfg.contacts[i]);
        cfg.num_contacts = static_cast<int>(i + 1);
      }
    }
    if (n["tasks"]) {
      const YAML::Node ts = n["tasks"];
      if (!ts.IsSequence()) Fail(key + ".tasks", "expected a list");
      if (ts.size() > static_cast<std::size_t>(kMaxTasks)) Fail(key + ".tasks", "more than " + std::to_string(kMaxTasks) + " tasks");
      cfg.num_tasks = 0;
      for (std::size_t i = 0; i < ts.size(); ++i) {
        Task(ts[i], key + ".tasks[" + std::to_string(i) + "]", cfg, cfg.tasks[i]);
        for (std::size_t k = 0; k < i; ++k) {
          if (std::string(cfg.tasks[k].name) == cfg.tasks[i].name) {
            Fail(key + ".tasks[" + std::to_string(i) + "].name", std::string("duplicate task name '") + cfg.tasks[i].name + "'");
          }
        }
        cfg.num_tasks = static_cast<int>(i + 1);
      }
    }
  }

 private:
  std::string file_;
  const ModelNames& names_;
};

}  // namespace

bool ParseControllerConfig(const std::string& yaml_text, const std::string& file_label, const ModelNames& names,
                           ControllerConfig& config, std::string& error) {
  ControllerConfig cfg;
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    Reader(file_label, names).Controller(root, cfg);
  } catch (const ParseError& e) {
    error = e.message;
    return false;
  } catch (const YAML::Exception& e) {
    error = file_label + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg;
    return false;
  }
  config = cfg;
  return true;
}

bool LoadControllerConfig(const std::string& path, const ModelNames& names, ControllerConfig& config,
                          std::string& error) {
  // The parser names the file itself (with the line), so only reading is shared.
  std::string text;
  if (!wbc::config::ReadTextFile(path, text, error)) return false;
  return ParseControllerConfig(text, path, names, config, error);
}

}  // namespace wbc::whole_body
