#include "host_sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <utility>

namespace wbc::sim {

namespace {

std::string Where(const std::string& file, const YAML::Node& node) {
  return file + ":" + std::to_string(node.Mark().line + 1) + ": ";
}

template <typename T>
void Read(const YAML::Node& node, const char* key, T& out) {
  if (node && node[key]) out = node[key].as<T>();
}

template <typename T>
void Read(const YAML::Node& node, const char* key, std::optional<T>& out) {
  if (node && node[key]) out = node[key].as<T>();
}

bool Positive(double v) { return v > 0.0; }
bool NonNegative(double v) { return v >= 0.0; }

/// A given setting outside its range is refused with the section's line.
template <typename T, typename Valid>
void Check(const std::string& file, const YAML::Node& section, const std::optional<T>& value, Valid valid,
           const char* what) {
  if (value && !valid(*value)) throw std::runtime_error(Where(file, section) + what);
}

/// A section whose keys are all read by name: any other key is refused,
/// naming its line, so that a misspelt or retired key is never silently
/// ignored (the run would go on with the default it meant to change).
void RefuseUnknownKeys(const std::string& file, const YAML::Node& section, const char* name,
                       std::initializer_list<const char*> known) {
  if (!section.IsMap()) throw std::runtime_error(Where(file, section) + name + ": expected a map of keys");
  for (const auto& kv : section) {
    const std::string key = kv.first.as<std::string>();
    bool found = false;
    for (const char* k : known) found = found || key == k;
    if (found) continue;
    std::string list;
    for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    throw std::runtime_error(Where(file, kv.first) + name + ": unknown key '" + key + "' (" + list + ")");
  }
}

Eigen::Vector3d Vec3(const std::string& file, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 3) throw std::runtime_error(Where(file, node) + "expected [x, y, z]");
  return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
}

/// ODE's solver by name, as robot.yaml's and a scenario's `sim: {solver:}`
/// both spell it: true for the exact (dWorldStep) one.
bool ParseExactSolver(const std::string& file, const YAML::Node& node) {
  const std::string name = node.as<std::string>();
  if (name != "exact" && name != "quick") {
    throw std::runtime_error(Where(file, node) + "unknown solver '" + name + "' (exact, quick)");
  }
  return name == "exact";
}

bool ParseJointsMoveOn(const std::string& file, const YAML::Node& node) {
  const std::string name = node.as<std::string>();
  if (name != "move_on" && name != "hold") {
    throw std::runtime_error(Where(file, node) + "unknown joint_motion '" + name + "' (move_on, hold)");
  }
  return name == "move_on";
}

}  // namespace

const char* FaultTypeName(FaultType type) {
  switch (type) {
    case FaultType::kBoardSilent: return "board_silent";
    case FaultType::kDropFrames: return "drop_frames";
    case FaultType::kCorruptFrames: return "corrupt_frames";
    case FaultType::kSensorNaN: return "sensor_nan";
    case FaultType::kStuckEncoder: return "stuck_encoder";
    case FaultType::kBusOff: return "bus_off";
    case FaultType::kDelayFrames: return "delay_frames";
  }
  return "unknown";
}

SimSettings LoadSimSettings(const std::string& path) {
  SimSettings s;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  try {
    if (root["can"] && root["can"]["board_period_us"]) {
      s.board_rate_hz = 1e6 / root["can"]["board_period_us"].as<double>();
    }
    const YAML::Node rates = root["rates"];
    Read(rates, "central_hz", s.central_rate_hz);
    Read(rates, "physics_hz", s.physics_rate_hz);
    Read(rates, "board_hz", s.board_rate_hz);
    Read(rates, "central_compute_s", s.central_compute_s);
    Read(rates, "stale_periods", s.stale_periods);
    const YAML::Node sim = root["sim"];
    if (sim) {
      const YAML::Node c = sim["contact"];
      Read(c, "stiffness", s.contact.stiffness_N_per_m);
      Read(c, "damping", s.contact.damping_Ns_per_m);
      Read(c, "friction", s.contact.friction_coefficient);
      Read(c, "max_contacts_per_pair", s.contact.max_contacts_per_pair);
      if (sim["solver"]) s.exact_solver = ParseExactSolver(path, sim["solver"]);
      Read(sim, "quickstep_iterations", s.quickstep_iterations);
      Read(sim, "motor_friction", s.motor_friction_Nms);
      Read(sim, "spring_damping", s.spring_damping_Nms_per_rad);
      if (sim["joint_motion"]) s.joints_move_on = ParseJointsMoveOn(path, sim["joint_motion"]);
      Read(sim, "joint_encoder_bits", s.joint_encoder_bits);
      const YAML::Node f = sim["sea_force_loop"];
      Read(f, "kp", s.sea_force_kp);
      Read(f, "ki", s.sea_force_ki);
      Read(f, "damping_ratio", s.sea_force_damping_ratio);
      Read(f, "dob_bandwidth", s.sea_dob_bandwidth_rad_per_s);
      const YAML::Node n = sim["noise"];
      Read(n, "joint_position", s.position_noise_rad);
      Read(n, "joint_velocity", s.velocity_noise_rad_per_s);
      Read(n, "gyro", s.gyro_noise_rad_per_s);
      Read(n, "accelerometer", s.accel_noise_m_per_s2);
      Read(n, "force", s.force_noise_N);
      Read(n, "torque", s.torque_noise_Nm);
      if (sim["standing_posture"]) {
        for (const auto& kv : sim["standing_posture"]) s.standing_posture[kv.first.as<std::string>()] = kv.second.as<double>();
      }
      auto gains = [&](const YAML::Node& node, std::map<std::string, GainPair>& out) {
        if (!node) return;
        for (const auto& kv : node) {
          if (!kv.second.IsSequence() || kv.second.size() != 2) {
            throw std::runtime_error(Where(path, kv.second) + "gains are [stiffness, damping]");
          }
          out[kv.first.as<std::string>()] = {kv.second[0].as<double>(), kv.second[1].as<double>()};
        }
      };
      gains(sim["posture_gains"], s.group_gains);
      gains(sim["joint_gains"], s.joint_gains);
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return s;
}

Scenario LoadScenario(const std::string& path) {
  Scenario sc;
  sc.file = path;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  try {
    Read(root, "name", sc.name);
    Read(root, "description", sc.description);
    Read(root, "duration", sc.duration_s);
    Read(root, "seed", sc.seed);
    Read(root, "cheater", sc.cheater);
    Read(root, "placeholder", sc.placeholder_reason);
    sc.placeholder = !sc.placeholder_reason.empty();
    if (const YAML::Node t = root["terrain"]) {
      const std::string kind = t["type"] ? t["type"].as<std::string>() : "flat";
      if (kind == "flat") sc.terrain.kind = TerrainKind::kFlat;
      else if (kind == "slope") sc.terrain.kind = TerrainKind::kSlope;
      else if (kind == "steps") sc.terrain.kind = TerrainKind::kSteps;
      else if (kind == "debris") sc.terrain.kind = TerrainKind::kDebris;
      else if (kind == "balance_board") sc.terrain.kind = TerrainKind::kBalanceBoard;
      else if (kind == "box") sc.terrain.kind = TerrainKind::kBox;
      else throw std::runtime_error(Where(path, t) + "unknown terrain '" + kind + "' (flat, slope, steps, debris, balance_board, box)");
      Read(t, "slope_deg", sc.terrain.slope_deg);
      Read(t, "start_x", sc.terrain.step_start_x_m);
      Read(t, "ramp_length", sc.terrain.ramp_length_m);
      if (sc.terrain.kind == TerrainKind::kSlope &&
          !(std::abs(sc.terrain.slope_deg) < 45.0 && sc.terrain.ramp_length_m > 0.0 && sc.terrain.ramp_length_m < 10.0)) {
        throw std::runtime_error(Where(path, t) + "slope: slope_deg within (-45, 45) and ramp_length in (0, 10) m");
      }
      Read(t, "step_height", sc.terrain.step_height_m);
      Read(t, "step_depth", sc.terrain.step_depth_m);
      Read(t, "step_count", sc.terrain.step_count);
      if (sc.terrain.kind == TerrainKind::kSteps &&
          !(sc.terrain.step_height_m != 0.0 && std::abs(sc.terrain.step_height_m) < 0.5 && sc.terrain.step_count >= 1 &&
            sc.terrain.step_count <= 20 && sc.terrain.step_depth_m > 0.0)) {
        throw std::runtime_error(Where(path, t) +
                                 "steps: step_height within (-0.5, 0.5) m and not 0 (< 0: down), step_count 1..20, "
                                 "step_depth > 0");
      }
      if (sc.terrain.kind == TerrainKind::kBox &&
          !(sc.terrain.step_height_m > 0.0 && sc.terrain.step_height_m < 0.5 && sc.terrain.step_depth_m > 0.0 &&
            sc.terrain.step_depth_m < 10.0)) {
        throw std::runtime_error(Where(path, t) + "box: step_height within (0, 0.5) m and step_depth within (0, 10) m");
      }
      Read(t, "debris_count", sc.terrain.debris_count);
      Read(t, "debris_size", sc.terrain.debris_size_m);
      Read(t, "board_length", sc.terrain.board_length_m);
      Read(t, "board_width", sc.terrain.board_width_m);
      Read(t, "pivot_height", sc.terrain.pivot_height_m);
      Read(t, "pivot_damping", sc.terrain.board_pivot_damping_Nms);
      Read(t, "board_mass", sc.terrain.board_mass_kg);
      if (sc.terrain.kind == TerrainKind::kBalanceBoard &&
          !(sc.terrain.board_mass_kg > 0.0 && sc.terrain.board_length_m > 0.0 && sc.terrain.board_width_m > 0.0)) {
        throw std::runtime_error(Where(path, t) + "balance_board: board_mass, board_length and board_width must be > 0");
      }
      if (t["pivot_axis"]) sc.terrain.board_pivot_about_x = t["pivot_axis"].as<std::string>() == "x";
    }
    if (const YAML::Node sim = root["sim"]) {
      // A scenario overrides the solver and the joint motion between physics
      // steps only; the rest of the physics is the robot's (robot.yaml), so
      // any other key here would be silently lost.
      for (const auto& kv : sim) {
        const std::string key = kv.first.as<std::string>();
        if (key != "solver" && key != "joint_motion") {
          throw std::runtime_error(Where(path, kv.first) + "sim: unknown key '" + key +
                                   "' (solver, joint_motion; the rest is robot.yaml's)");
        }
      }
      if (const YAML::Node solver = sim["solver"]) {
        sc.solver = ParseExactSolver(path, solver) ? "exact" : "quick";
      }
      if (const YAML::Node motion = sim["joint_motion"]) sc.joints_move_on = ParseJointsMoveOn(path, motion);
    }
    if (const YAML::Node pushes = root["pushes"]) {
      for (const auto& p : pushes) {
        Push push;
        Read(p, "body", push.body);
        Read(p, "time", push.time_s);
        Read(p, "duration", push.duration_s);
        if (p["force"]) push.force_N = Vec3(path, p["force"]);
        sc.pushes.push_back(push);
      }
    }
    if (const YAML::Node keys = root["keyframes"]) {
      for (const auto& k : keys) {
        PostureKeyframe key;
        Read(k, "time", key.time_s);
        Read(k, "support_left", key.support_fraction_left);
        Read(k, "com_height", key.com_height_offset_m);
        if (k["joints"]) {
          for (const auto& kv : k["joints"]) key.joints[kv.first.as<std::string>()] = kv.second.as<double>();
        }
        sc.keyframes.push_back(key);
      }
    }
    if (const YAML::Node faults = root["faults"]) {
      for (const auto& f : faults) {
        FaultSpec spec;
        const std::string type = f["type"] ? f["type"].as<std::string>() : "";
        if (type == "board_silent") spec.type = FaultType::kBoardSilent;
        else if (type == "drop_frames") spec.type = FaultType::kDropFrames;
        else if (type == "corrupt_frames") spec.type = FaultType::kCorruptFrames;
        else if (type == "sensor_nan") spec.type = FaultType::kSensorNaN;
        else if (type == "stuck_encoder") spec.type = FaultType::kStuckEncoder;
        else if (type == "bus_off") spec.type = FaultType::kBusOff;
        else if (type == "delay_frames") spec.type = FaultType::kDelayFrames;
        else throw std::runtime_error(Where(path, f) + "unknown fault type '" + type + "'");
        Read(f, "time", spec.time_s);
        Read(f, "duration", spec.duration_s);
        Read(f, "joint", spec.joint);
        Read(f, "sensor", spec.sensor);
        Read(f, "bus", spec.bus);
        Read(f, "probability", spec.probability);
        Read(f, "delay_ms", spec.delay_s);
        spec.delay_s *= 1e-3;
        sc.faults.push_back(spec);
      }
    }
    if (const YAML::Node st = root["stance"]) {
      for (const YAML::Node& c : st) {
        StanceChange change;
        Read(c, "time", change.time_s);
        std::string support = "double";
        Read(c, "support", support);
        if (support == "double") change.support = 0;
        else if (support == "left") change.support = 1;
        else if (support == "right") change.support = 2;
        else throw std::runtime_error(Where(path, c) + "stance support: double, left or right, not '" + support + "'");
        sc.stance.push_back(change);
      }
    }
    if (const YAML::Node w = root["walk"]) {
      RefuseUnknownKeys(path, w, "walk",
                        {"type", "step_length", "step_duration", "transfer_fraction", "apex", "turn_angle_deg",
                         "max_turn_step_deg", "start", "footsteps", "steps", "hold_plan_while_late",
                         "late_heel_strike_force", "terrain_footholds", "touchdown_force", "partial_footholds",
                         "touchdown_tilt_deg", "estimator_edge_margin", "heel_strike_force", "contact_ramp",
                         "touchdown_speed", "replan_vrp_bridge", "start_vrp_bridge", "recovery", "toe_off", "knee_soft", "ankle_soft",
                         "edge_contact", "transfer_split"});
      sc.walk = true;
      Read(w, "type", sc.walk_type);
      Read(w, "step_length", sc.step_length_m);
      Read(w, "step_duration", sc.step_duration_s);
      Read(w, "transfer_fraction", sc.transfer_fraction);
      Read(w, "apex", sc.swing_apex_m);
      double turn_deg = 0.0, max_turn_deg = sc.max_turn_step_rad * 180.0 / M_PI;
      Read(w, "turn_angle_deg", turn_deg);
      Read(w, "max_turn_step_deg", max_turn_deg);
      sc.turn_angle_rad = turn_deg * M_PI / 180.0;
      sc.max_turn_step_rad = max_turn_deg * M_PI / 180.0;
      Read(w, "start", sc.walk_start_s);
      Read(w, "footsteps", sc.footsteps_file);
      Read(w, "steps", sc.steps);
      Read(w, "hold_plan_while_late", sc.hold_plan_while_late);
      Read(w, "late_heel_strike_force", sc.late_heel_strike_force_N);
      Read(w, "terrain_footholds", sc.terrain_footholds);
      Read(w, "touchdown_force", sc.touchdown_force_N);
      Read(w, "partial_footholds", sc.partial_footholds);
      if (w["touchdown_tilt_deg"]) sc.touchdown_tilt_rad = w["touchdown_tilt_deg"].as<double>() * M_PI / 180.0;
      Read(w, "estimator_edge_margin", sc.estimator_edge_margin_m);
      Read(w, "heel_strike_force", sc.heel_strike_force_N);
      Read(w, "contact_ramp", sc.contact_ramp_s);
      Read(w, "touchdown_speed", sc.touchdown_speed_mps);
      Read(w, "replan_vrp_bridge", sc.replan_vrp_bridge_s);
      Read(w, "start_vrp_bridge", sc.start_vrp_bridge_s);
      Read(w, "transfer_split", sc.transfer_split_weight);
      if (const YAML::Node r = w["recovery"]) {
        RefuseUnknownKeys(path, r, "walk.recovery",
                          {"enabled", "min_swing", "foothold_gain", "margin", "reach", "liftoff_replan_distance",
                           "mid_swing_until", "mid_swing_persist"});
        Read(r, "enabled", sc.recovery_enabled);
        Read(r, "min_swing", sc.recovery_min_swing_s);
        Read(r, "foothold_gain", sc.recovery_foothold_gain);
        Read(r, "margin", sc.recovery_margin_m);
        Read(r, "reach", sc.recovery_reach_m);
        Read(r, "liftoff_replan_distance", sc.recovery_liftoff_replan_m);
        Read(r, "mid_swing_until", sc.recovery_mid_swing_until);
        Read(r, "mid_swing_persist", sc.recovery_mid_swing_persist_s);
        Check(path, r, sc.recovery_mid_swing_persist_s, NonNegative, "walk.recovery.mid_swing_persist: a duration >= 0 s");
        Check(path, r, sc.recovery_liftoff_replan_m, NonNegative,
              "walk.recovery.liftoff_replan_distance: a distance >= 0 m (0: off)");
        Check(path, r, sc.recovery_mid_swing_until, [](double v) { return v >= 0.0 && v <= 1.0; },
              "walk.recovery.mid_swing_until: a share of the swing in [0, 1] (0: off)");
        Check(path, r, sc.recovery_min_swing_s, Positive, "walk.recovery.min_swing: a duration above 0 s");
        Check(path, r, sc.recovery_foothold_gain, NonNegative, "walk.recovery.foothold_gain: a gain >= 0");
        Check(path, r, sc.recovery_margin_m, NonNegative, "walk.recovery.margin: a distance >= 0 m");
        Check(path, r, sc.recovery_reach_m,
              [](const std::vector<double>& b) { return b.size() == 4 && b[0] < b[1] && b[2] < b[3] && b[2] > 0.0; },
              "walk.recovery.reach: [x_min, x_max, y_min, y_max] m, x_min < x_max, 0 < y_min < y_max");
      }
      Read(w, "toe_off", sc.toe_off);
      Read(w, "edge_contact", sc.edge_contact);
      for (const auto& [key, out] : {std::pair<const char*, std::optional<std::vector<double>>*>{"knee_soft", &sc.knee_soft_rad},
                                     std::pair<const char*, std::optional<std::vector<double>>*>{"ankle_soft", &sc.ankle_soft_rad}}) {
        if (!w[key]) continue;
        const YAML::Node n = w[key];
        const std::vector<double> v = n.IsSequence() ? n.as<std::vector<double>>() : std::vector<double>{};
        if (!(v.size() == 2 && std::isfinite(v[0]) && std::isfinite(v[1]) && v[0] < v[1])) {
          throw std::runtime_error(Where(path, n) + "walk." + key + ": [min, max] rad, finite, min < max");
        }
        *out = v;
      }
      Check(path, w, sc.replan_vrp_bridge_s, NonNegative, "walk.replan_vrp_bridge: a duration >= 0 s (0: off)");
      Check(path, w, sc.start_vrp_bridge_s, NonNegative,
            "walk.start_vrp_bridge: a duration >= 0 s (0: the replans' bridge)");
      Check(path, w, sc.transfer_split_weight, NonNegative, "walk.transfer_split: a task weight >= 0 (0: off)");
      Check(path, w, sc.heel_strike_force_N, Positive, "walk.heel_strike_force: a force above 0 N");
      Check(path, w, sc.contact_ramp_s, Positive, "walk.contact_ramp: a duration above 0 s");
      Check(path, w, sc.touchdown_speed_mps, Positive, "walk.touchdown_speed: a speed above 0 m/s");
      Check(path, w, sc.touchdown_force_N, NonNegative, "walk.touchdown_force: a force >= 0 N");
      Check(path, w, sc.late_heel_strike_force_N, Positive, "walk.late_heel_strike_force: a force above 0 N");
      Check(path, w, sc.touchdown_tilt_rad, NonNegative, "walk.touchdown_tilt_deg: an angle >= 0 deg");
      Check(path, w, sc.estimator_edge_margin_m, NonNegative, "walk.estimator_edge_margin: a distance >= 0 m");
      if (sc.walk_type != "straight" && sc.walk_type != "sideways" && sc.walk_type != "turn" && sc.walk_type != "plan") {
        throw std::runtime_error(Where(path, w) + "walk.type: straight, sideways, turn or plan, not '" + sc.walk_type + "'");
      }
      if (!sc.footsteps_file.empty() && std::filesystem::path(sc.footsteps_file).is_relative()) {
        sc.footsteps_file = (std::filesystem::path(path).parent_path() / sc.footsteps_file).string();
      }
      if (sc.walk_type == "plan" && sc.footsteps_file.empty()) sc.footsteps_file = path;  // footstep_plan: inline
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return sc;
}

std::string ResolveScenarioPath(const std::string& name_or_path, const std::string& scenario_dir) {
  if (std::filesystem::exists(name_or_path) && !std::filesystem::is_directory(name_or_path)) return name_or_path;
  const std::string candidate = scenario_dir + "/" + name_or_path + ".yaml";
  if (std::filesystem::exists(candidate)) return candidate;
  throw std::runtime_error("no scenario '" + name_or_path + "' (neither a file nor " + candidate + ")");
}

}  // namespace wbc::sim
