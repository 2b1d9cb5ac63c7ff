#include "host_sim/teleop_hook.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "control/teleop/motion_file.hpp"
#include "control/teleop/teleop_config_yaml.hpp"
#include "control/teleop/teleop_session.hpp"
#include "firmware/central/whole_body/whole_body_robot_controller.hpp"
#include "hal/udp/udp_endpoint.hpp"

namespace wbc::sim {
namespace {

using Controller = central::WholeBodyRobotController<DefaultModel>;
constexpr int kNj = DefaultModel::kNumJoints;

struct TrackingError {
  double sum_sq = 0.0, max = 0.0;
  uint64_t samples = 0;
  void Add(double e) {
    sum_sq += e * e;
    max = std::max(max, std::fabs(e));
    ++samples;
  }
  double Rms() const { return samples > 0 ? std::sqrt(sum_sq / static_cast<double>(samples)) : 0.0; }
};

/// The whole-body controller with the teleoperation session in front of it.
class TeleopRobotController final : public central::RobotController {
 public:
  TeleopRobotController(std::unique_ptr<central::RobotController> inner, const teleop::TeleopSessionConfig& config,
                        const TeleopRunOptions& run, std::shared_ptr<const std::vector<teleop::HumanMotionFrame>> frames,
                        const std::array<double, kNj>& standing)
      : inner_(std::move(inner)),
        wbc_(static_cast<Controller&>(*inner_)),
        run_(run),
        frames_(std::move(frames)),
        mac_(reinterpret_cast<const uint8_t*>(run.key.data()), run.key.size()),
        session_(config, reinterpret_cast<const uint8_t*>(run.key.data()), run.key.size()),
        standing_(standing) {
    const char* error = nullptr;
    if (!session_.ConfigOk(&error)) throw std::runtime_error(std::string("teleop: ") + error);
    if (run.listen_port > 0) {
      hal::UdpEndpointConfig udp;
      udp.bind_port = static_cast<uint16_t>(run.listen_port);
      std::string why;
      if (!endpoint_.Open(udp, why)) throw std::runtime_error("teleop: " + why);
    }
  }

  central::RobotController& Inner() { return *inner_; }

  void Compute(const central::RobotInput& input, std::vector<hal::JointCommand>& commands) override {
    const double t = static_cast<double>(input.time_ns) * 1e-9;
    const double dt = last_t_ >= 0.0 ? std::max(1e-4, t - last_t_) : 1e-3;
    last_t_ = t;
    ReceiveDue(t);
    const behaviour::StandMeasurement& m = wbc_.StandMeasured();
    const bool have_robot = m.sole[0].p_W.allFinite() && (m.sole[0].p_W - m.sole[1].p_W).norm() > 0.05;
    if (have_robot && !begun_) Begin(m);
    if (begun_) Teleoperate(t, dt, m);
    inner_->Compute(input, commands);
    for (const hal::JointCommand& c : commands) {
      if (!std::isfinite(c.position_rad) || !std::isfinite(c.velocity_rad_per_s) ||
          !std::isfinite(c.feedforward_torque_Nm) || !std::isfinite(c.stiffness_Nm_per_rad) ||
          !std::isfinite(c.damping_Nms_per_rad)) {
        ++non_finite_commands_;
      }
    }
    if (begun_) MeasureTracking(t);
  }

  void Statistics(std::vector<std::pair<std::string, double>>& out) const {
    const teleop::ChannelCounters& c = session_.Channel().Counters();
    const auto u = [](uint64_t v) { return static_cast<double>(v); };
    out.push_back({"messages_sent", u(sent_)});
    out.push_back({"messages_received", u(c.received)});
    out.push_back({"messages_accepted", u(c.accepted)});
    out.push_back({"dropped_wrong_size", u(c.wrong_size + truncated_)});
    out.push_back({"dropped_bad_header", u(c.bad_header)});
    out.push_back({"dropped_bad_tag", u(c.bad_tag)});
    out.push_back({"dropped_replayed", u(c.replayed)});
    out.push_back({"dropped_out_of_order", u(c.out_of_order)});
    out.push_back({"dropped_non_finite", u(c.non_finite)});
    out.push_back({"dropped_out_of_range", u(c.out_of_range)});
    out.push_back({"dropped_rate_limited", u(c.rate_limited)});
    out.push_back({"stream_timeouts", u(c.stream_timeouts)});
    out.push_back({"bad_injected", u(injected_)});
    out.push_back({"non_finite_commands", u(non_finite_commands_)});
    const auto& ss = session_.Statistics();
    out.push_back({"streaming_ticks", u(ss.streaming_ticks)});
    out.push_back({"hold_ticks", u(session_.StateMachine().Statistics().hold_ticks)});
    out.push_back({"joint_clamps", u(ss.joint_clamps)});
    out.push_back({"joint_rate_limits", u(ss.joint_rate_limits)});
    out.push_back({"restarts", u(ss.restarts)});
    const auto& sm = session_.StateMachine().Statistics();
    for (int s = 0; s < teleop::kNumTeleopStates; ++s) {
      out.push_back({std::string("ticks_") + teleop::ToString(static_cast<teleop::TeleopState>(s)),
                     u(sm.ticks_in[static_cast<std::size_t>(s)])});
    }
    out.push_back({"state_transitions", u(sm.transitions)});
    out.push_back({"task_set_refusals", u(task_set_refusals_)});
    out.push_back({"human_steps_counted", u(static_cast<uint64_t>(human_steps_))});
    out.push_back({"robot_steps_planned", u(ss.steps_planned)});
    out.push_back({"robot_walks", u(ss.walks_planned)});
    out.push_back({"robot_walks_refused", u(walks_refused_)});
    out.push_back({"robot_steps_completed", u(sm.steps_completed)});
    out.push_back({"zmp_correction", session_.Config().zmp_correction ? 1.0 : 0.0});
    const auto& z = session_.Zmp().Statistics();
    out.push_back({"zmp_active_ticks", u(z.active)});
    out.push_back({"zmp_desired_outside_ticks", u(z.desired_zmp_outside)});
    out.push_back({"zmp_capture_point_dropped", u(z.capture_point_dropped)});
    out.push_back({"zmp_qp_failures", u(z.qp_failures)});
    out.push_back({"zmp_max_correction_m", z.max_correction_m});
    out.push_back({"com_offset_cmd_max_m", com_offset_max_});
    out.push_back({"com_offset_desired_max_m", com_desired_max_});
    for (int g = 0; g < teleop::kNumUpperBodyGroups; ++g) {
      const std::string name = std::string("tracking_") + teleop::ToString(static_cast<teleop::UpperBodyGroup>(g));
      out.push_back({name + "_rms_rad", tracking_[static_cast<std::size_t>(g)].Rms()});
      out.push_back({name + "_max_rad", tracking_[static_cast<std::size_t>(g)].max});
    }
    out.push_back({"tracking_upper_body_rms_rad", tracking_all_.Rms()});
    out.push_back({"tracking_upper_body_max_rad", tracking_all_.max});
    out.push_back({"tracking_samples", u(tracking_all_.samples)});
  }

  void Trace(std::vector<std::pair<std::string, double>>& out) const {
    out.push_back({"teleop_state", static_cast<double>(command_.state)});
    out.push_back({"teleop_streaming", command_.streaming ? 1.0 : 0.0});
    out.push_back({"teleop_holding", command_.holding ? 1.0 : 0.0});
    out.push_back({"teleop_com_des_x", command_.com_desired_W.x()});
    out.push_back({"teleop_com_des_y", command_.com_desired_W.y()});
    out.push_back({"teleop_com_off_x", command_.com_offset_W.x()});
    out.push_back({"teleop_com_off_y", command_.com_offset_W.y()});
    out.push_back({"teleop_zmp_x", command_.zmp.p_zmp.x()});
    out.push_back({"teleop_zmp_y", command_.zmp.p_zmp.y()});
    out.push_back({"teleop_zmp_des_x", command_.zmp.p_zmp_desired.x()});
    out.push_back({"teleop_zmp_des_y", command_.zmp.p_zmp_desired.y()});
    out.push_back({"teleop_height_off", command_.base_height_offset_m});
    out.push_back({"teleop_track_err", last_tracking_error_});
  }

 private:
  void Send(const teleop::HumanMotionFrame& f, uint64_t sequence, const teleop::HmacSha256& mac, double t) {
    teleop::EncodeMessage(f, sequence, mac, buffer_);
    session_.Receive(buffer_.data(), buffer_.size(), t);
  }

  /// The messages due by t: the recording's (at their times after the start
  /// delay) or the UDP port's.
  void ReceiveDue(double t) {
    if (run_.listen_port > 0) {
      if (!wall_started_) {
        wall_started_ = true;
        wall_start_ = std::chrono::steady_clock::now();
      }
      // Pace the run to the wall clock: the stream is live.
      std::this_thread::sleep_until(wall_start_ + std::chrono::duration<double>(t));
      for (int i = 0; i < 64; ++i) {
        const hal::DatagramResult r = endpoint_.Receive(buffer_.data(), buffer_.size());
        if (r.status == hal::DatagramStatus::kNone || r.status == hal::DatagramStatus::kError) break;
        if (r.status == hal::DatagramStatus::kTruncated) {
          ++truncated_;
          continue;
        }
        session_.Receive(buffer_.data(), r.size, t);
      }
      return;
    }
    const std::vector<teleop::HumanMotionFrame>& frames = *frames_;
    const double t0 = frames.front().time_s;
    while (next_frame_ < frames.size() && frames[next_frame_].time_s - t0 + run_.start_delay_s <= t) {
      const teleop::HumanMotionFrame& f = frames[next_frame_++];
      const double rel = f.time_s - t0 + run_.start_delay_s;
      if (run_.stop_at_s >= 0.0 && rel >= run_.stop_at_s && rel < run_.stop_at_s + run_.stop_for_s) continue;
      Send(f, sequence_++, mac_, t);
      ++sent_;
      if (run_.inject_bad_input) InjectBad(f, rel, t);
      previous_ = buffer_;
    }
  }

  /// One of each kind of bad message, every 0.25 s from 1.5 s into the
  /// stream: a wrong key, a replay, an out-of-range angle, a NaN, an oversized datagram.
  void InjectBad(const teleop::HumanMotionFrame& f, double rel, double t) {
    const int kind = static_cast<int>(std::floor((rel - run_.start_delay_s - 1.5) / 0.25));
    if (kind < 0 || kind >= 5 || injected_kinds_[static_cast<std::size_t>(kind)]) return;
    injected_kinds_[static_cast<std::size_t>(kind)] = true;
    ++injected_;
    teleop::HumanMotionFrame bad = f;
    bad.time_s += 1e-4;
    switch (kind) {
      case 0: {
        const uint8_t wrong[] = "not the key";
        Send(bad, sequence_++, teleop::HmacSha256(wrong, sizeof wrong - 1), t);
        break;
      }
      case 1: session_.Receive(previous_.data(), previous_.size(), t); break;
      case 2:
        bad.q_parent_child[teleop::Index(teleop::HumanJoint::kLeftElbow)] = teleop::QuaternionFromEulerYxz(-3.0, 0, 0);
        Send(bad, sequence_++, mac_, t);
        break;
      case 3:
        bad.q_parent_child[teleop::Index(teleop::HumanJoint::kRightShoulder)].x() =
            std::numeric_limits<double>::quiet_NaN();
        Send(bad, sequence_++, mac_, t);
        break;
      case 4: {
        std::array<uint8_t, teleop::kMessageBytes + 100> big{};
        session_.Receive(big.data(), big.size(), t);
        break;
      }
      default: break;
    }
  }

  void Begin(const behaviour::StandMeasurement& m) {
    teleop::RobotStart start;
    for (int j = 0; j < kNj; ++j) start.posture_rad[static_cast<std::size_t>(j)] = standing_[static_cast<std::size_t>(j)];
    const auto& q = wbc_.LastConfiguration();
    start.base_height_m = q(2) - 0.5 * (m.sole[0].p_W.z() + m.sole[1].p_W.z());
    start.half_sole_distance_m = 0.5 * std::fabs(m.sole[0].p_W.y() - m.sole[1].p_W.y());
    session_.Begin(start);
    half_width_ = start.half_sole_distance_m;
    ApplyTaskSet(teleop::TeleopState::kIdle);
    begun_ = true;
  }

  void ApplyTaskSet(teleop::TeleopState state) {
    task_set_refusals_ += static_cast<uint64_t>(teleop::ApplyTaskSet(
        session_.Config().task_sets.For(state),
        [&](const char* name, bool enabled, double weight, int level) {
          return wbc_.SetTaskActivation(name, enabled, weight, level);
        }));
  }

  void Teleoperate(double t, double dt, const behaviour::StandMeasurement& m) {
    teleop::RobotFeedback fb;
    int n = 0;
    for (int s = 0; s < 2; ++s) {
      const behaviour::SolePose& sole = m.sole[static_cast<std::size_t>(s)];
      const Eigen::Matrix3d R = sole.q_W.toRotationMatrix();
      for (const double dx : {0.12, -0.12}) {
        for (const double dy : {0.06, -0.06}) {
          fb.support_points[static_cast<std::size_t>(n++)] = (sole.p_W + R * Eigen::Vector3d(dx, dy, 0.0)).head<2>();
        }
      }
    }
    fb.num_support_points = n;
    fb.p_W_mid_soles = 0.5 * (m.sole[0].p_W + m.sole[1].p_W).head<2>();
    fb.feet_yaw_rad = 0.5 * (behaviour::Yaw(m.sole[0].q_W) + behaviour::Yaw(m.sole[1].q_W));
    fb.com_height_m = m.p_WCom.z() - 0.5 * (m.sole[0].p_W.z() + m.sole[1].p_W.z());
    const bool walking = wbc_.Mode() == central::BehaviourMode::kWalk;
    const behaviour::StepPhase phase = wbc_.WalkRefs().phase;
    if (!walking) {
      fb.walker = teleop::WalkerPhase::kStanding;
    } else if (phase == behaviour::StepPhase::kSingleSupport) {
      fb.walker = teleop::WalkerPhase::kSingleSupport;
    } else {
      fb.walker = teleop::WalkerPhase::kDoubleSupport;
    }
    if (fb.walker == teleop::WalkerPhase::kSingleSupport) {
      if (swing_start_s_ < 0.0) swing_start_s_ = t;
      fb.swing_progress = std::clamp((t - swing_start_s_) / std::max(0.1, swing_s_), 0.0, 1.0);
    } else {
      swing_start_s_ = -1.0;
    }
    session_.Tick(t, dt, fb, command_);
    human_steps_ = std::max(human_steps_, session_.Steps().StepsCounted());
    if (command_.state_changed) ApplyTaskSet(command_.state);
    if (command_.state != teleop::TeleopState::kIdle) {
      std::array<double, kNj> posture{};
      for (int j = 0; j < kNj; ++j) posture[static_cast<std::size_t>(j)] = command_.posture_rad[static_cast<std::size_t>(j)];
      wbc_.SetPosture(posture);
      if (!walking) {
        wbc_.SetComOffset(command_.com_offset_W.x(), command_.com_offset_W.y());
        wbc_.SetComHeightOffset(command_.base_height_offset_m);
        com_offset_max_ = std::max(com_offset_max_, command_.com_offset_W.norm());
        com_desired_max_ = std::max(com_desired_max_, (command_.com_desired_W - fb.p_W_mid_soles).norm());
      }
    }
    if (command_.walk_ready && !walking) {
      behaviour::FootstepPlan plan;
      if (session_.TakeWalkPlan(half_width_, plan)) {
        central::WalkCommand walk;
        walk.kind = central::WalkCommand::Kind::kPlan;
        walk.plan = plan;
        walk.start_after_s = 0.0;
        swing_s_ = plan.num_steps > 0 ? plan[0].swing_duration_s : 1.0;
        wbc_.SetComOffset(0.0, 0.0);
        wbc_.SetComHeightOffset(0.0);
        if (!wbc_.Walk(walk)) ++walks_refused_;
      }
    }
  }

  /// |measured - commanded| of the retargeted upper-body joints while the
  /// operator streams in double support (after 0.5 s of it, the start).
  void MeasureTracking(double t) {
    last_tracking_error_ = 0.0;
    if (!command_.streaming || command_.state != teleop::TeleopState::kDoubleSupport) {
      streaming_since_s_ = -1.0;
      return;
    }
    if (streaming_since_s_ < 0.0) streaming_since_s_ = t;
    if (t - streaming_since_s_ < 0.5) return;
    const auto& q = wbc_.LastConfiguration();
    const teleop::RetargetConfig& rc = session_.Config().retarget;
    for (int e = 0; e < rc.num_map; ++e) {
      const teleop::JointMapEntry& m = rc.map[static_cast<std::size_t>(e)];
      const double err = q(7 + m.robot_joint) - command_.posture_rad[static_cast<std::size_t>(m.robot_joint)];
      tracking_[static_cast<std::size_t>(m.group)].Add(err);
      tracking_all_.Add(err);
      last_tracking_error_ = std::max(last_tracking_error_, std::fabs(err));
    }
  }

  std::unique_ptr<central::RobotController> inner_;
  Controller& wbc_;
  TeleopRunOptions run_;
  std::shared_ptr<const std::vector<teleop::HumanMotionFrame>> frames_;
  teleop::HmacSha256 mac_;
  teleop::TeleopSession session_;
  std::array<double, kNj> standing_;
  hal::UdpEndpoint endpoint_;
  bool wall_started_ = false;
  std::chrono::steady_clock::time_point wall_start_{};
  teleop::MessageBuffer buffer_{}, previous_{};
  std::size_t next_frame_ = 0;
  uint64_t sequence_ = 1, sent_ = 0, injected_ = 0, truncated_ = 0, non_finite_commands_ = 0;
  std::array<bool, 5> injected_kinds_{};
  uint64_t task_set_refusals_ = 0, walks_refused_ = 0;
  int human_steps_ = 0;
  bool begun_ = false;
  double last_t_ = -1.0, half_width_ = 0.1, swing_start_s_ = -1.0, swing_s_ = 1.0;
  double streaming_since_s_ = -1.0, last_tracking_error_ = 0.0;
  double com_offset_max_ = 0.0, com_desired_max_ = 0.0;
  teleop::TeleopCommand command_{};
  std::array<TrackingError, teleop::kNumUpperBodyGroups> tracking_{};
  TrackingError tracking_all_{};
};

}  // namespace

void UseTeleop(SimulationOptions& options, const TeleopRunOptions& run) {
  if (!options.controller_factory) throw std::runtime_error("teleop: needs the whole-body controller");
  teleop::RobotJointTable table;
  for (const auto& j : DefaultModel::kJoints) {
    table.names.emplace_back(j.name);
    table.lower_rad.push_back(j.lower);
    table.upper_rad.push_back(j.upper);
    table.velocity_limit_rps.push_back(j.velocity_limit);
  }
  teleop::TeleopSessionConfig config;
  std::string error;
  if (!teleop::LoadTeleopConfig(run.config_file, table, config, error)) throw std::runtime_error(error);
  if (run.zmp_correction >= 0) config.zmp_correction = run.zmp_correction == 1;
  auto frames = std::make_shared<std::vector<teleop::HumanMotionFrame>>();
  if (run.listen_port <= 0) {
    if (!teleop::LoadMotionFile(run.motion_file, *frames, error)) throw std::runtime_error(error);
  }
  if (run.key.empty()) throw std::runtime_error("teleop: empty key");
  options.controller_name += ", teleoperation " +
                             (run.listen_port > 0 ? "live udp:" + std::to_string(run.listen_port) : run.motion_file) +
                             (config.zmp_correction ? ", ZMP correction on" : ", ZMP correction OFF");
  auto inner_factory = options.controller_factory;
  options.controller_factory = [inner_factory, config, run, frames](const ControllerContext& context) {
    auto inner = inner_factory(context);
    return std::unique_ptr<central::RobotController>(
        std::make_unique<TeleopRobotController>(std::move(inner), config, run, frames, context.standing_posture));
  };
  const auto unwrap = [](central::RobotController& c) -> central::RobotController& {
    return static_cast<TeleopRobotController&>(c).Inner();
  };
  if (auto keyframe = options.controller_keyframe) {
    options.controller_keyframe = [keyframe, unwrap](central::RobotController& c,
                                                     const std::array<double, kNj>& posture, double support) {
      keyframe(unwrap(c), posture, support);
    };
  }
  auto trace = options.controller_trace;
  options.controller_trace = [trace, unwrap](central::RobotController& c, std::vector<std::pair<std::string, double>>& out) {
    if (trace) trace(unwrap(c), out);
    static_cast<TeleopRobotController&>(c).Trace(out);
  };
  auto statistics = options.controller_statistics;
  options.controller_statistics = [statistics, unwrap](central::RobotController& c,
                                                       std::vector<std::pair<std::string, double>>& out) {
    if (statistics) statistics(unwrap(c), out);
  };
  if (auto report = options.controller_qp_report) {
    options.controller_qp_report = [report, unwrap](central::RobotController& c, double t_s, std::FILE* out) {
      report(unwrap(c), t_s, out);
    };
  }
  options.teleop_statistics = [](central::RobotController& c, std::vector<std::pair<std::string, double>>& out) {
    static_cast<const TeleopRobotController&>(c).Statistics(out);
  };
}

}  // namespace wbc::sim
