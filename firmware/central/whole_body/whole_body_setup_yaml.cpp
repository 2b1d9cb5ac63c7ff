#include "firmware/central/whole_body/whole_body_setup_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <utility>

#include "control/config/text_file.hpp"
#include "control/output/joint_output_yaml.hpp"
#include "control/wbc/controller_config_yaml.hpp"

namespace wbc::central {
namespace {

/// An optional section of named finite numbers >= 0, `section: {key: value, ...}`:
/// a key given overwrites its target, an absent key (or section) keeps it.
/// Errors name the section and key. `other_keys` are the section's keys that
/// are not numbers: accepted here, read by the caller.
bool ParseNumberSection(const YAML::Node& root, const std::string& section,
                        std::initializer_list<std::pair<const char*, double*>> keys, std::string& error,
                        std::initializer_list<const char*> other_keys = {}) {
  const YAML::Node node = root[section];
  if (!node) return true;
  if (!node.IsMap()) {
    error = section + ": expected a map";
    return false;
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    double* target = nullptr;
    bool other = false;
    std::string known;
    for (const char* name : other_keys) {
      other = other || key == name;
      known += (known.empty() ? "" : ", ") + std::string(name);
    }
    for (const auto& [name, t] : keys) {
      if (key == name) target = t;
      known += (known.empty() ? "" : ", ") + std::string(name);
    }
    if (other) continue;
    if (target == nullptr) {
      error = section + "." + key + ": unknown key (" + known + ")";
      return false;
    }
    double value = 0.0;
    try {
      value = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      error = section + "." + key + ": expected a number";
      return false;
    }
    if (!std::isfinite(value) || value < 0.0 || value > 1e6) {
      error = section + "." + key + ": must be a finite number >= 0";
      return false;
    }
    *target = value;
  }
  return true;
}

/// An optional `section.key: true|false`; absent keeps the target.
bool ReadOptionalBool(const YAML::Node& node, const char* section, const char* key, bool& target, std::string& error) {
  const YAML::Node v = node[key];
  if (!v) return true;
  try {
    target = v.as<bool>();
  } catch (const YAML::Exception&) {
    error = "line " + std::to_string(v.Mark().line + 1) + ": " + section + "." + key + ": expected true or false";
    return false;
  }
  return true;
}

/// `toe_off:` (optional): the step machine's reactive toe-off on the robot
/// (StepMachineConfig, toe_off.hpp). Every key optional:
///   toe_off: {enabled: false, knee_soft: [min, max], ankle_soft: [min, max],
///             pivot_delay: 0.05, toe_pitch_critical: 0.4, toe_strip: 0.04, hold_damping: 20}
/// (rad, s, m, 1/s). Errors name the key and the line.
bool ParseToeOff(const YAML::Node& root, behaviour::WalkingConfig& walking, std::string& error) {
  behaviour::StepMachineConfig& m = walking.machine;
  if (!ParseNumberSection(root, "toe_off",
                          {{"pivot_delay", &m.toe_pivot_delay_s},
                           {"toe_pitch_critical", &m.toe_pitch_critical_rad},
                           {"toe_strip", &walking.toe_off.toe_strip_m},
                           {"hold_damping", &walking.toe_off.hold_damping_per_s}},
                          error, {"enabled", "knee_soft", "ankle_soft"})) {
    return false;
  }
  const YAML::Node node = root["toe_off"];
  if (!node) return true;
  auto where = [](const YAML::Node& n) { return "line " + std::to_string(n.Mark().line + 1) + ": toe_off."; };
  if (!ReadOptionalBool(node, "toe_off", "enabled", m.enable_toe_off, error)) return false;
  for (const bool knee : {true, false}) {
    const char* key = knee ? "knee_soft" : "ankle_soft";
    const YAML::Node v = node[key];
    if (!v) continue;
    if (!v.IsSequence() || v.size() != 2) {
      error = where(v) + key + ": expected [min, max] (rad)";
      return false;
    }
    double lo = 0.0, hi = 0.0;
    try {
      lo = v[0].as<double>();
      hi = v[1].as<double>();
    } catch (const YAML::Exception&) {
      error = where(v) + key + ": expected a number";
      return false;
    }
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      error = where(v) + key + ": [min, max] finite, min < max (rad)";
      return false;
    }
    (knee ? m.knee_soft_min_rad : m.ankle_soft_min_rad) = lo;
    (knee ? m.knee_soft_max_rad : m.ankle_soft_max_rad) = hi;
  }
  return true;
}

/// `edge_contact:` (optional): a landing sole on its toe or heel edge
/// (WalkingConfig::edge_contact, edge_contact.hpp). Every key optional:
///   edge_contact: {enabled: false, edge_band: 0.01, min_force: 20, tilt: 0.002, stiffness: 400,
///                  damping: 40, overshoot: 0.002, window: 0.15, other_margin: 0.04}
/// (m, N, rad, 1/s², 1/s, rad, s, m).
bool ParseEdgeContact(const YAML::Node& root, behaviour::EdgeContactConfig& c, std::string& error) {
  if (!ParseNumberSection(root, "edge_contact",
                          {{"edge_band", &c.edge_band_m},
                           {"min_force", &c.min_force_N},
                           {"tilt", &c.tilt_rad},
                           {"stiffness", &c.stiffness_per_s2},
                           {"damping", &c.damping_per_s},
                           {"overshoot", &c.overshoot_rad},
                           {"window", &c.landing_window_s},
                           {"other_margin", &c.other_sole_margin_m}},
                          error, {"enabled"})) {
    return false;
  }
  const YAML::Node node = root["edge_contact"];
  return !node || ReadOptionalBool(node, "edge_contact", "enabled", c.enabled, error);
}

/// The optional sections beside controller: and joint_output:
///   actuator_feedforward: {force_loop_kp: 8, series_elastic: 1.0, rigid: 1.0,
///                          force_loop_damping_ratio: 0.8, lag_compensation: 0.5, lag_filter: 0.002}
///     (WholeBodyRobotSetup::tau_per_qdd, and tau_lead_s / tau_lead_filter_s:
///     lag_compensation (at most 2) times the force loops' lag, 0 or absent:
///     none; with a lead, force_loop_kp and a damping ratio above 0 must be
///     given; lag_filter absent: WholeBodyRobotSetup's 0.005 s; absent
///     section: no feed-forward)
///   stand: {com_offset_gain: 0.5, com_offset_limit: 0.03}
///     (Feng V-A.3's desired-CoM offset from the measured CoP, gain 1/s, limit m; gain 0: off)
///   toe_off: {...} (ParseToeOff)
///   edge_contact: {...} (ParseEdgeContact)
bool ParseSetupSections(const std::string& text, WholeBodyRobotSetup<robots::default_robot::Model>& setup,
                        std::string& error) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    error = e.what();
    return false;
  }
  if (root["actuator_feedforward"]) {
    double kp = 0.0, sea = 0.0, rigid = 0.0, zeta = 0.8, lead = 0.0, filter = setup.tau_lead_filter_s;
    if (!ParseNumberSection(root, "actuator_feedforward",
                            {{"force_loop_kp", &kp},
                             {"series_elastic", &sea},
                             {"rigid", &rigid},
                             {"force_loop_damping_ratio", &zeta},
                             {"lag_compensation", &lead},
                             {"lag_filter", &filter}},
                            error)) {
      return false;
    }
    if (!(filter > 0.0)) {
      error = "actuator_feedforward.lag_filter: a time constant above 0 s";
      return false;
    }
    if (lead > 2.0) {
      error = "actuator_feedforward.lag_compensation: a share of the force loops' lag, 0 to 2";
      return false;
    }
    // The lag follows from the boards' gains: a lead on a default kp of 0
    // would be 3 times the default robot's.
    if (lead > 0.0 && (!root["actuator_feedforward"]["force_loop_kp"] || !(zeta > 0.0))) {
      error = "actuator_feedforward.lag_compensation: needs force_loop_kp and a force_loop_damping_ratio above 0";
      return false;
    }
    setup.tau_per_qdd = ActuatorFeedForward<robots::default_robot::Model>(kp, sea, rigid);
    setup.tau_lead_s = ForceLoopLag<robots::default_robot::Model>(kp, zeta, lead);
    setup.tau_lead_filter_s = filter;
  }
  behaviour::StandConfig& stand = setup.stand;
  if (!ParseNumberSection(root, "stand",
                          {{"com_offset_gain", &stand.com_offset_gain_per_s}, {"com_offset_limit", &stand.com_offset_limit_m}},
                          error)) {
    return false;
  }
  if (root["stand"]) stand.com_offset_integrator = stand.com_offset_gain_per_s > 0.0;  // absent: StandConfig's default
  return ParseToeOff(root, setup.walking, error) && ParseEdgeContact(root, setup.walking.edge_contact, error);
}

}  // namespace

bool LoadWholeBodySetup(const std::string& controller_yaml,
                        WholeBodyRobotSetup<robots::default_robot::Model>& setup, std::string& error) {
  using Model = robots::default_robot::Model;
  if (!whole_body::LoadControllerConfig(controller_yaml, whole_body::ModelNamesOf<Model>(), setup.controller,
                                        error)) {
    return false;
  }
  if (!output::LoadJointOutputTable<Model>(controller_yaml, setup.joint_output, error, "joint_output")) {
    error = controller_yaml + ": " + error;
    return false;
  }
  if (!config::ParseTextFile(controller_yaml, error,
                              [&](const std::string& text, std::string& e) { return ParseSetupSections(text, setup, e); })) {
    return false;
  }
  setup.estimator.dt = setup.controller.dt;
  for (int f = 0; f < Model::kNumFrames; ++f) {
    if (std::string(Model::kFrames[static_cast<std::size_t>(f)].name) == "imu") setup.estimator.imu_frame = f;
  }
  return true;
}

}  // namespace wbc::central
