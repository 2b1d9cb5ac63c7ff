#include "control/teleop/teleop_config_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>

#include "control/config/text_file.hpp"

namespace wbc::teleop {
namespace {

struct Reader {
  std::string& error;
  bool Fail(const YAML::Node& node, const std::string& key, const std::string& why) {
    error = "line " + std::to_string(node.Mark().line + 1) + ": " + key + ": " + why;
    return false;
  }
  bool Keys(const YAML::Node& map, const std::string& where, std::initializer_list<const char*> allowed) {
    if (!map.IsMap()) return Fail(map, where, "must be a map");
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      bool ok = false;
      for (const char* a : allowed) ok = ok || k == a;
      if (!ok) return Fail(kv.first, where + "." + k, "unknown key");
    }
    return true;
  }
  bool Double(const YAML::Node& map, const char* key, const std::string& where, double& value) {
    const YAML::Node n = map[key];
    if (!n) return true;
    try {
      value = n.as<double>();
    } catch (const std::exception&) {
      return Fail(n, where + "." + key, "must be a number");
    }
    if (!std::isfinite(value)) return Fail(n, where + "." + key, "must be finite");
    return true;
  }
  bool Bool(const YAML::Node& map, const char* key, const std::string& where, bool& value) {
    const YAML::Node n = map[key];
    if (!n) return true;
    try {
      value = n.as<bool>();
    } catch (const std::exception&) {
      return Fail(n, where + "." + key, "must be true or false");
    }
    return true;
  }
  bool Range(const YAML::Node& map, const char* key, const std::string& where, double& lo, double& hi) {
    const YAML::Node n = map[key];
    if (!n) return true;
    if (!n.IsSequence() || n.size() != 2) return Fail(n, where + "." + key, "must be [min, max]");
    try {
      lo = n[0].as<double>();
      hi = n[1].as<double>();
    } catch (const std::exception&) {
      return Fail(n, where + "." + key, "must be [min, max] numbers");
    }
    if (!(lo < hi)) return Fail(n, where + "." + key, "needs min < max");
    return true;
  }
};

int HumanJointIndex(const std::string& name) {
  for (int j = 0; j < kNumHumanJoints; ++j) {
    if (name == kHumanJointNames[static_cast<std::size_t>(j)]) return j;
  }
  return -1;
}

bool ParseJoints(Reader& r, const YAML::Node& list, const RobotJointTable& table, RetargetConfig& c) {
  if (!list.IsSequence()) return r.Fail(list, "teleop.retarget.joints", "must be a list");
  c.num_map = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string where = "teleop.retarget.joints[" + std::to_string(i) + "]";
    if (!r.Keys(e, where, {"robot", "human", "axis", "gain", "group"})) return false;
    if (c.num_map >= kMaxJointMap) return r.Fail(e, where, "more than 32 mapped joints");
    JointMapEntry& m = c.map[static_cast<std::size_t>(c.num_map)];
    m = JointMapEntry{};
    const std::string robot = e["robot"] ? e["robot"].as<std::string>() : "";
    for (std::size_t k = 0; k < table.names.size(); ++k) {
      if (table.names[k] == robot) m.robot_joint = static_cast<int>(k);
    }
    if (m.robot_joint < 0) return r.Fail(e, where + ".robot", "no robot joint '" + robot + "'");
    const YAML::Node human = e["human"];
    if (!human || !human.IsSequence() || human.size() < 1 || human.size() > kMaxHumanJointsPerRobotJoint) {
      return r.Fail(e, where + ".human", "must list 1 to 6 human joints (jL5S1 ... jLeftBallFoot)");
    }
    for (std::size_t h = 0; h < human.size(); ++h) {
      const int index = HumanJointIndex(human[h].as<std::string>());
      if (index < 0) return r.Fail(human[h], where + ".human", "no human joint '" + human[h].as<std::string>() + "'");
      m.human_joints[static_cast<std::size_t>(m.num_human_joints++)] = index;
    }
    const std::string axis = e["axis"] ? e["axis"].as<std::string>() : "";
    if (axis == "pitch") m.axis = EulerAxis::kPitch;
    else if (axis == "roll") m.axis = EulerAxis::kRoll;
    else if (axis == "yaw") m.axis = EulerAxis::kYaw;
    else return r.Fail(e, where + ".axis", "must be pitch, roll or yaw");
    const std::string group = e["group"] ? e["group"].as<std::string>() : "";
    bool found = false;
    for (const auto g : {UpperBodyGroup::kHead, UpperBodyGroup::kTorso, UpperBodyGroup::kLeftArm, UpperBodyGroup::kRightArm}) {
      if (group == ToString(g)) {
        m.group = g;
        found = true;
      }
    }
    if (!found) return r.Fail(e, where + ".group", "must be head, torso, left_arm or right_arm");
    if (!r.Double(e, "gain", where, m.gain)) return false;
    ++c.num_map;
  }
  return true;
}

bool ParseTaskSet(Reader& r, const YAML::Node& list, const std::string& where, TaskSet& set) {
  if (!list.IsSequence()) return r.Fail(list, where, "must be a list");
  set.count = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string w = where + "[" + std::to_string(i) + "]";
    if (!r.Keys(e, w, {"task", "enabled", "weight", "level"})) return false;
    if (set.count >= kMaxTaskSettings) return r.Fail(e, w, "more than 12 settings");
    TaskSetting& s = set.settings[static_cast<std::size_t>(set.count)];
    s = TaskSetting{};
    const std::string name = e["task"] ? e["task"].as<std::string>() : "";
    if (name.empty() || name.size() >= kTaskNameChars) return r.Fail(e, w + ".task", "needs a task name (< 32 chars)");
    std::snprintf(s.task.data(), s.task.size(), "%s", name.c_str());
    if (!r.Bool(e, "enabled", w, s.enabled) || !r.Double(e, "weight", w, s.weight)) return false;
    double level = 0.0;
    if (!r.Double(e, "level", w, level)) return false;
    if (s.weight < 0.0 || level < 0.0 || level > 7.0) return r.Fail(e, w, "weight >= 0, level in 0..7");
    s.level = static_cast<int>(level);
    ++set.count;
  }
  return true;
}

bool ParseRoot(const YAML::Node& root, const RobotJointTable& table, TeleopSessionConfig& out, Reader& r) {
  const YAML::Node t = root["teleop"];
  if (!t || !t.IsMap()) return r.Fail(root, "teleop", "no top-level `teleop:` map");
  if (!r.Keys(t, "teleop", {"channel", "retarget", "steps", "zmp", "hold_blend_s", "task_sets"})) return false;
  TeleopSessionConfig c = out;
  RetargetConfig& rc = c.retarget;
  rc.num_robot_joints = static_cast<int>(table.names.size());
  if (rc.num_robot_joints > kMaxRobotJoints) return r.Fail(root, "robot", "more than 48 joints");
  for (int j = 0; j < rc.num_robot_joints; ++j) {
    rc.lower_rad[j] = table.lower_rad[static_cast<std::size_t>(j)];
    rc.upper_rad[j] = table.upper_rad[static_cast<std::size_t>(j)];
    rc.velocity_limit_rps[j] = table.velocity_limit_rps[static_cast<std::size_t>(j)];
  }
  if (const YAML::Node n = t["channel"]) {
    if (!r.Keys(n, "teleop.channel", {"max_rate_hz", "burst", "stale_timeout_s"}) ||
        !r.Double(n, "max_rate_hz", "teleop.channel", c.channel.max_rate_hz) ||
        !r.Double(n, "burst", "teleop.channel", c.channel.burst) ||
        !r.Double(n, "stale_timeout_s", "teleop.channel", c.channel.stale_timeout_s)) {
      return false;
    }
    if (!(c.channel.max_rate_hz > 0.0) || !(c.channel.burst >= 1.0) || !(c.channel.stale_timeout_s > 0.0)) {
      return r.Fail(n, "teleop.channel", "max_rate_hz > 0, burst >= 1, stale_timeout_s > 0");
    }
  }
  const YAML::Node rt = t["retarget"];
  if (!rt) return r.Fail(t, "teleop.retarget", "missing (the joint map)");
  if (!r.Keys(rt, "teleop.retarget", {"limit_margin_rad", "human_half_foot_length_m", "robot_half_sole_length_m",
                                      "base_height_offset_m", "joints"}) ||
      !r.Double(rt, "limit_margin_rad", "teleop.retarget", rc.limit_margin_rad) ||
      !r.Double(rt, "human_half_foot_length_m", "teleop.retarget", rc.human_half_foot_length_m) ||
      !r.Double(rt, "robot_half_sole_length_m", "teleop.retarget", rc.robot_half_sole_length_m) ||
      !r.Range(rt, "base_height_offset_m", "teleop.retarget", rc.base_height_min_offset_m, rc.base_height_max_offset_m)) {
    return false;
  }
  if (!rt["joints"]) return r.Fail(rt, "teleop.retarget.joints", "missing");
  if (!ParseJoints(r, rt["joints"], table, rc)) return false;
  if (const YAML::Node n = t["steps"]) {
    StepRetargetConfig& s = c.steps;
    const std::string w = "teleop.steps";
    if (!r.Keys(n, w, {"lift_threshold_m", "land_threshold_m", "activation_displacement_m", "min_step_m", "human_step_m",
                       "robot_step_m", "settle_s", "transfer_s", "swing_s", "apex_m", "final_transfer_s"}) ||
        !r.Double(n, "lift_threshold_m", w, s.lift_threshold_m) || !r.Double(n, "land_threshold_m", w, s.land_threshold_m) ||
        !r.Double(n, "activation_displacement_m", w, s.activation_displacement_m) ||
        !r.Double(n, "min_step_m", w, s.min_step_m) ||
        !r.Range(n, "human_step_m", w, s.human_min_step_m, s.human_max_step_m) ||
        !r.Range(n, "robot_step_m", w, s.robot_min_step_m, s.robot_max_step_m) || !r.Double(n, "settle_s", w, s.settle_s) ||
        !r.Double(n, "transfer_s", w, s.timing.transfer_duration_s) ||
        !r.Double(n, "swing_s", w, s.timing.swing_duration_s) || !r.Double(n, "apex_m", w, s.timing.swing_apex_m) ||
        !r.Double(n, "final_transfer_s", w, s.timing.final_transfer_duration_s)) {
      return false;
    }
  }
  if (const YAML::Node n = t["zmp"]) {
    const std::string w = "teleop.zmp";
    if (!r.Keys(n, w, {"enabled", "margin_m", "com_margin_m", "tracking_time_s", "max_com_speed_mps", "capture_point", "com_height_m"}) ||
        !r.Bool(n, "enabled", w, c.zmp_correction) || !r.Double(n, "margin_m", w, c.zmp.margin_m) ||
        !r.Double(n, "com_margin_m", w, c.zmp.com_margin_m) ||
        !r.Double(n, "tracking_time_s", w, c.zmp.tracking_time_s) ||
        !r.Double(n, "max_com_speed_mps", w, c.zmp.max_com_speed_mps) ||
        !r.Bool(n, "capture_point", w, c.zmp.capture_point_constraint) ||
        !r.Double(n, "com_height_m", w, c.zmp.com_height_m)) {
      return false;
    }
    if (!(c.zmp.tracking_time_s > 0.0) || !(c.zmp.max_com_speed_mps > 0.0) || !(c.zmp.com_height_m > 0.1)) {
      return r.Fail(n, w, "tracking_time_s > 0, max_com_speed_mps > 0, com_height_m > 0.1");
    }
  }
  if (!r.Double(t, "hold_blend_s", "teleop", c.hold_blend_s)) return false;
  if (const YAML::Node n = t["task_sets"]) {
    const std::string w = "teleop.task_sets";
    if (!r.Keys(n, w, {"idle", "double_support", "walking"})) return false;
    if (n["idle"] && !ParseTaskSet(r, n["idle"], w + ".idle", c.task_sets.by_state[0])) return false;
    if (n["double_support"] && !ParseTaskSet(r, n["double_support"], w + ".double_support", c.task_sets.by_state[1])) {
      return false;
    }
    if (n["walking"]) {
      // One set for the three walking states.
      if (!ParseTaskSet(r, n["walking"], w + ".walking", c.task_sets.by_state[2])) return false;
      c.task_sets.by_state[3] = c.task_sets.by_state[2];
      c.task_sets.by_state[4] = c.task_sets.by_state[2];
    }
  }
  const char* why = nullptr;
  Retargeter check;
  if (!check.Configure(c.retarget, &why)) return r.Fail(rt, "teleop.retarget", why != nullptr ? why : "refused");
  out = c;
  return true;
}

}  // namespace

bool ParseTeleopConfig(const std::string& text, const RobotJointTable& joints, TeleopSessionConfig& config,
                       std::string& error) {
  if (joints.names.size() != joints.lower_rad.size() || joints.names.size() != joints.upper_rad.size() ||
      joints.names.size() != joints.velocity_limit_rps.size()) {
    error = "robot joint table: sizes differ";
    return false;
  }
  Reader r{error};
  try {
    return ParseRoot(YAML::Load(text), joints, config, r);
  } catch (const YAML::Exception& e) {
    error = "line " + std::to_string(e.mark.line + 1) + ": " + e.msg;
    return false;
  }
}

bool LoadTeleopConfig(const std::string& path, const RobotJointTable& joints, TeleopSessionConfig& config,
                      std::string& error) {
  return config::ParseTextFile(path, error, [&](const std::string& text, std::string& e) {
    return ParseTeleopConfig(text, joints, config, e);
  });
}

}  // namespace wbc::teleop
