#include "tools/wbc-tune/scenario_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "firmware/protocol/can_config_yaml.hpp"
#include "control/teleop/motion_file.hpp"
#include "host_sim/simulation.hpp"
#include "host_sim/teleop_hook.hpp"
#include "host_sim/whole_body_factory.hpp"

namespace wbc::tune {

struct RobotContext::Data {
  codegen::RobotModel model;
  protocol::CanConfig can;
  sim::SimSettings settings;
  std::string teleop_config;  ///< teleop_controller.yaml beside robot.yaml, for motion runs
};

RobotContext::RobotContext(const std::string& robot_yaml) : data_(std::make_unique<Data>()) {
  const std::filesystem::path dir = std::filesystem::path(robot_yaml).parent_path();
  const std::string urdf = (dir / (dir.filename().string() + ".urdf")).string();
  data_->model = sim::LoadRobotModel(urdf, robot_yaml);
  std::string error;
  if (!protocol::LoadCanConfig(robot_yaml, data_->can, error)) throw std::runtime_error(error);
  data_->settings = sim::LoadSimSettings(robot_yaml);
  data_->teleop_config = (dir / "teleop_controller.yaml").string();
}

RobotContext::~RobotContext() = default;

namespace {

/// Scenario files as CheckScenario read them (in the parent, before the
/// workers fork): a file edited during a run does not change its rollouts.
std::map<std::string, sim::Scenario>& LoadedScenarios() {
  static std::map<std::string, sim::Scenario> loaded;
  return loaded;
}

sim::Scenario BuildScenario(const ScenarioRun& run) {
  auto& loaded = LoadedScenarios();
  auto it = loaded.find(run.path);
  if (it == loaded.end()) it = loaded.emplace(run.path, sim::LoadScenario(run.path)).first;
  sim::Scenario s = it->second;
  if (run.duration_s > 0) s.duration_s = run.duration_s;
  if (run.seed >= 0) s.seed = static_cast<uint64_t>(run.seed);
  if (run.step_length_m >= 0) s.step_length_m = run.step_length_m;
  if (run.step_duration_s >= 0) s.step_duration_s = run.step_duration_s;
  if (run.steps >= 0) s.steps = run.steps;
  if (run.push_force_N >= 0 || run.push_time_s >= 0) {
    // As wbc-sim --push-force / --push-time: the first push, or one forward at the pelvis.
    if (s.pushes.empty()) s.pushes.push_back(sim::Push{"pelvis", 2.0, 0.1, Eigen::Vector3d(1, 0, 0)});
    sim::Push& p = s.pushes.front();
    Eigen::Vector3d dir = p.force_N.norm() > 0 ? p.force_N.normalized() : Eigen::Vector3d::UnitX();
    if (run.push_force_N >= 0) p.force_N = dir * run.push_force_N;
    if (run.push_time_s >= 0) p.time_s = run.push_time_s;
  }
  return s;
}

}  // namespace

void CheckScenario(const TuningSpec& spec, const ScenarioRun& run) {
  try {
    const sim::Scenario s = BuildScenario(run);
    if (s.duration_s <= 0) throw std::runtime_error("duration must be > 0");
    if (!run.motion.empty()) {
      std::vector<teleop::HumanMotionFrame> frames;
      std::string error;
      if (!teleop::LoadMotionFile(run.motion, frames, error)) throw std::runtime_error(error);
    }
  } catch (const std::exception& e) {
    throw TuningError(spec.file + ":" + std::to_string(run.line) + ": scenario " + run.name + ": " + e.what());
  }
}

Metrics RunScenario(const RobotContext& robot, const ScenarioRun& run, const std::string& controller_yaml_path) {
  using Model = sim::DefaultModel;
  const RobotContext::Data& d = robot.data();
  const sim::Scenario scenario = BuildScenario(run);
  sim::SimulationOptions options;
  options.capture = false;
  options.quiet = true;
  sim::UseWholeBodyController(options, controller_yaml_path);
  if (!run.motion.empty()) {
    // The operator's recorded stream in front of the pipeline, as wbc-sim
    // --motion does; joint_rms is then the retargeted upper body's tracking.
    sim::TeleopRunOptions teleop;
    teleop.motion_file = run.motion;
    teleop.config_file = d.teleop_config;
    sim::UseTeleop(options, teleop);
  }
  // The posture reference the scenario's keyframes set, seen through the
  // seam's hooks: what joint_rms measures the joints against.
  auto reference = std::make_shared<std::array<double, Model::kNumJoints>>();
  auto factory = options.controller_factory;
  options.controller_factory = [factory, reference](const sim::ControllerContext& context) {
    *reference = context.standing_posture;
    return factory(context);
  };
  auto keyframe = options.controller_keyframe;
  options.controller_keyframe = [keyframe, reference](central::RobotController& c,
                                                      const std::array<double, Model::kNumJoints>& posture,
                                                      double support_left) {
    *reference = posture;
    keyframe(c, posture, support_left);
  };
  sim::Simulation simulation(d.model, d.can, d.settings, scenario, options);
  sim::OdeWorld& world = simulation.World();
  const int soles[2] = {d.model.FindFrame("l_sole"), d.model.FindFrame("r_sole")};
  Eigen::Vector2d lo[2], hi[2];
  for (int s = 0; s < 2; ++s) {
    lo[s] = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    hi[s] = -lo[s];
    if (soles[s] < 0) continue;
    for (const Eigen::Vector3d& p : d.model.frames[static_cast<size_t>(soles[s])].contact_points) {
      lo[s] = lo[s].cwiseMin(p.head<2>());
      hi[s] = hi[s].cwiseMax(p.head<2>());
    }
  }
  double joint_sq = 0.0, margin_sum = 0.0;
  uint64_t joint_samples = 0, margin_samples = 0;
  double next_sample_s = 0.0;
  constexpr double kSamplePeriodS = 0.01;
  while (simulation.Step()) {
    const double t = simulation.TimeS();
    if (t + 1e-12 < next_sample_s) continue;
    next_sample_s += kSamplePeriodS;
    if (simulation.Summary().fell) break;  // the fall term says the rest
    for (int k = 0; k < Model::kNumJoints; ++k) {
      const double e = world.JointPosition(k) - (*reference)[static_cast<size_t>(k)];
      joint_sq += e * e;
    }
    ++joint_samples;
    // CoP margin: distance of each loaded foot's CoP to the nearest edge of
    // its contact-point rectangle, the smaller of the two feet.
    double margin = std::numeric_limits<double>::infinity();
    for (int s = 0; s < 2; ++s) {
      if (soles[s] < 0 || !(lo[s].x() < hi[s].x())) continue;
      const sim::FootContact c = world.FootWrench(soles[s]);
      if (c.force_W.z() < 20.0) continue;
      const codegen::Frame& f = d.model.frames[static_cast<size_t>(soles[s])];
      Eigen::Matrix3d R_WB;
      Eigen::Vector3d p_WB;
      world.BodyPose(f.body, R_WB, p_WB);
      const Eigen::Matrix3d R_WS = R_WB * f.X_BF.R;
      // Torque about the sole origin: CoP offset on the ground plane.
      const Eigen::Vector3d cop_offset_W(-c.torque_W.y() / c.force_W.z(), c.torque_W.x() / c.force_W.z(), 0.0);
      const Eigen::Vector3d cop_S = R_WS.transpose() * cop_offset_W;
      const double m = std::min({cop_S.x() - lo[s].x(), hi[s].x() - cop_S.x(), cop_S.y() - lo[s].y(),
                                 hi[s].y() - cop_S.y()});
      margin = std::min(margin, m);
    }
    if (std::isfinite(margin)) {
      margin_sum += margin;
      ++margin_samples;
    }
  }
  const sim::SimulationSummary& summary = simulation.Finish();
  Metrics m{};
  auto set = [&](const char* name, double v) { m[static_cast<size_t>(MetricIndex(name))] = v; };
  double joint_rms = joint_samples > 0 ? std::sqrt(joint_sq / static_cast<double>(joint_samples * Model::kNumJoints)) : 0.0;
  bool teleop_reported = false;
  for (const auto& [name, value] : summary.teleop_statistics) {
    if (name == "tracking_upper_body_rms_rad") {
      joint_rms = value;  // against the retargeted references
      teleop_reported = true;
    }
  }
  if (!run.motion.empty() && !teleop_reported) {
    throw std::runtime_error("scenario " + run.name + ": the motion run reported no teleoperation statistics");
  }
  set("joint_rms", joint_rms);
  set("com_rms", summary.com_error_rms_m);
  set("com_max", summary.com_error_max_m);
  set("cop_rms", summary.cop_error_rms_m);
  set("dcm_rms", summary.dcm_error_rms_m);
  set("dcm_max", summary.dcm_error_max_m);
  const double duration = scenario.duration_s;
  set("fall", summary.fell ? 1.0 + std::clamp((duration - summary.fall_time_s) / duration, 0.0, 1.0) : 0.0);
  set("cop_margin", margin_samples > 0 ? margin_sum / static_cast<double>(margin_samples) : 0.0);
  // The walk's own statistics (0 when the run does not walk): the DCM against
  // the plan's, not against where it stood, which com_rms / dcm_rms measure.
  double ticks = 0.0, failures = 0.0, steps_started = 0.0, touchdowns_missed = 0.0;
  int walk_statistics = 0;  // of the four below: all or none, else a name is wrong
  for (const auto& [name, value] : summary.controller_statistics) {
    if (name == "ticks") ticks = value;
    if (name == "qp_failures") failures = value;
    if (name == "walk_dcm_error_rms_m") set("walk_dcm_rms", value), ++walk_statistics;
    if (name == "walk_dcm_error_max_m") set("walk_dcm_max", value), ++walk_statistics;
    if (name == "walk_steps_started") steps_started = value, ++walk_statistics;
    if (name == "walk_touchdowns_missed") touchdowns_missed = value, ++walk_statistics;
  }
  if (walk_statistics != 0 && walk_statistics != 4) {
    throw std::runtime_error("scenario " + run.name + ": the walk reported " + std::to_string(walk_statistics) +
                             " of its 4 statistics");
  }
  set("qp_failures", ticks > 0 ? failures / ticks : 0.0);
  set("steps_missed", steps_started > 0 ? touchdowns_missed / steps_started : 0.0);
  set("cop_tracking_rms", summary.cop_tracking_error_rms_m);
  return m;
}

}  // namespace wbc::tune
