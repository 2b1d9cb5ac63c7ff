#include "codegen/model/robot_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "codegen/model/error.hpp"

namespace wbc::codegen {
namespace {

class ConfigReader {
 public:
  explicit ConfigReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& where,
                         const std::string& message) const {
    throw ModelError(file_, node.Mark().line + 1, where, message);
  }

  void OnlyKeys(const YAML::Node& map, const std::string& where,
                std::initializer_list<const char*> allowed) const {
    if (!map.IsMap()) Fail(map, where, "expected a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        Fail(kv.first, where, "unknown key '" + key + "' (allowed: " + list + ")");
      }
    }
  }

  double Number(const YAML::Node& node, const std::string& where) const {
    try {
      const double x = node.as<double>();
      if (!std::isfinite(x)) Fail(node, where, "not a finite number");
      return x;
    } catch (const YAML::Exception&) {
      Fail(node, where, "expected a number");
    }
  }

  std::string String(const YAML::Node& node, const std::string& where) const {
    if (!node.IsScalar()) Fail(node, where, "expected a string");
    return node.as<std::string>();
  }

  Eigen::Vector3d Vector(const YAML::Node& node, const std::string& where) const {
    if (!node.IsSequence() || node.size() != 3) Fail(node, where, "expected [x, y, z]");
    return {Number(node[0], where), Number(node[1], where), Number(node[2], where)};
  }

  FrameSpec Frame(const YAML::Node& node) const {
    FrameSpec f;
    f.line = node.Mark().line + 1;
    OnlyKeys(node, "frames[]", {"name", "link", "role", "xyz", "rpy", "contact_points"});
    if (!node["name"]) Fail(node, "frames[]", "a frame needs 'name'");
    f.name = String(node["name"], "frames[]");
    const std::string where = "frames." + f.name;
    if (!node["link"]) Fail(node, where, "a frame needs 'link'");
    f.link = String(node["link"], where);
    f.role = node["role"] ? String(node["role"], where) : "other";
    static const std::set<std::string> roles = {"sole", "hand", "torso", "head", "imu", "other"};
    if (!roles.count(f.role)) {
      Fail(node["role"], where, "unknown role '" + f.role + "' (sole, hand, torso, head, imu, other)");
    }
    if (node["xyz"]) f.X_LF.p = Vector(node["xyz"], where + ".xyz");
    if (node["rpy"]) f.X_LF.R = RotationFromRpy(Vector(node["rpy"], where + ".rpy"));
    if (node["contact_points"]) {
      const YAML::Node& pts = node["contact_points"];
      if (!pts.IsSequence()) Fail(pts, where, "contact_points: expected a list of [x, y, z]");
      for (const auto& p : pts) f.contact_points.push_back(Vector(p, where + ".contact_points"));
    }
    if (f.role == "sole" && f.contact_points.size() < 3) {
      Fail(node, where, "a sole needs at least 3 contact_points (its support polygon)");
    }
    return f;
  }

  ActuatorSpec Actuator(const std::string& joint, const YAML::Node& node) const {
    ActuatorSpec a;
    a.joint = joint;
    a.line = node.Mark().line + 1;
    const std::string where = "actuators." + joint;
    OnlyKeys(node, where, {"gear_ratio", "rotor_inertia", "spring_stiffness", "torque_limit"});
    if (node["gear_ratio"]) a.gear_ratio = Number(node["gear_ratio"], where + ".gear_ratio");
    if (node["rotor_inertia"]) {
      a.rotor_inertia = Number(node["rotor_inertia"], where + ".rotor_inertia");
    }
    if (node["spring_stiffness"]) {
      a.spring_stiffness = Number(node["spring_stiffness"], where + ".spring_stiffness");
    }
    if (node["torque_limit"]) {
      a.has_torque_limit = true;
      a.torque_limit = Number(node["torque_limit"], where + ".torque_limit");
      if (a.torque_limit <= 0.0) Fail(node["torque_limit"], where, "torque_limit must be > 0");
    }
    if (a.gear_ratio <= 0.0) Fail(node, where, "gear_ratio must be > 0");
    if (a.rotor_inertia < 0.0) Fail(node, where, "rotor_inertia must be >= 0");
    if (a.spring_stiffness < 0.0) Fail(node, where, "spring_stiffness must be >= 0 (0 = rigid)");
    return a;
  }

  RobotConfig Read(const YAML::Node& root) const {
    RobotConfig c;
    c.file = file_;
    if (!root.IsMap()) Fail(root, "(document)", "expected a mapping at the top level");
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      const YAML::Node& v = kv.second;
      if (key == "schema_version") {
        if (Number(v, key) != 1.0) Fail(v, key, "only schema_version 1 is known");
      } else if (key == "robot") {
        c.robot = String(v, key);
      } else if (key == "base") {
        OnlyKeys(v, key, {"link", "floating"});
        c.base_line = v.Mark().line + 1;
        if (v["link"]) c.base_link = String(v["link"], "base.link");
        if (v["floating"]) {
          try {
            c.floating_base = v["floating"].as<bool>();
          } catch (const YAML::Exception&) {
            Fail(v["floating"], "base.floating", "expected true or false");
          }
        }
      } else if (key == "frames") {
        if (!v.IsSequence()) Fail(v, key, "expected a list of frames");
        std::set<std::string> names;
        for (const auto& f : v) {
          c.frames.push_back(Frame(f));
          if (!names.insert(c.frames.back().name).second) Fail(f, key, "duplicate frame name");
        }
      } else if (key == "joint_groups") {
        if (!v.IsMap()) Fail(v, key, "expected a mapping group: [joints]");
        for (const auto& g : v) {
          JointGroup group;
          group.name = g.first.as<std::string>();
          group.line = g.first.Mark().line + 1;
          if (!g.second.IsSequence()) Fail(g.second, key + "." + group.name, "expected a list");
          for (const auto& j : g.second) group.joints.push_back(String(j, key + "." + group.name));
          c.joint_groups.push_back(std::move(group));
        }
      } else if (key == "actuators") {
        if (!v.IsMap()) Fail(v, key, "expected a mapping joint: {...}");
        for (const auto& a : v) c.actuators.push_back(Actuator(a.first.as<std::string>(), a.second));
      } else {
        bool foreign = false;
        for (const char* s : kForeignSections) foreign = foreign || key == s;
        if (!foreign) {
          std::string list;
          for (const char* s : kForeignSections) list += std::string(", ") + s;
          Fail(kv.first, key,
               "unknown top-level key (known: schema_version, robot, base, frames, joint_groups, "
               "actuators; owned by other tools" + list + ")");
        }
      }
    }
    return c;
  }

 private:
  std::string file_;
};

}  // namespace

RobotConfig ParseRobotConfigString(const std::string& text, const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ModelError(file_name, e.mark.line + 1, "(YAML)", "malformed YAML: " + e.msg);
  }
  return ConfigReader(file_name).Read(root);
}

std::string GeneratorRelevantText(const std::string& text) {
  YAML::Node root = YAML::Load(text);
  if (!root.IsMap()) return text;
  YAML::Node kept(YAML::NodeType::Map);
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    bool foreign = false;
    for (const char* s : kForeignSections) foreign = foreign || key == s;
    if (!foreign) kept[key] = kv.second;
  }
  YAML::Emitter out;
  out << kept;
  return out.c_str();
}

RobotConfig ParseRobotConfigFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, 0, "(file)", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseRobotConfigString(text.str(), path);
}

}  // namespace wbc::codegen
