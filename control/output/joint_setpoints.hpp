#pragma once
// The central controller's output stage: one hal::JointCommand per joint
// from the IK and ID results, for a generated model.
//
//   position  q_d from the IK (Feng et al. 2014, IV: IK positions are the
//             joint servos' references), clamped to the joint's limits;
//   velocity  q_dot*_a by leaky integration of the ID's q_ddot_a (Hopkins et
//             al. 2015, eq. (22)):
//               q_ddot*_a = alpha (q_dot - q_dot*_a) + q_ddot_a,  q_dot*_a = int q_ddot*_a dt
//             alpha >= 0 the leak rate (1/s) toward the measured q_dot (Hopkins
//             use 75 on the legs, 0 on the arms), the state clamped to the
//             velocity limit (no wind-up); sent scaled by gamma in [0, 1], the
//             bias toward zero of Hopkins (23);
//   torque    feed-forward tau from the ID, clamped to the torque limit;
//   gains     stiffness and damping per joint from the table (robot
//             configuration; joint_output_yaml.hpp loads it on the host).
//
// NaN/Inf guard (documented safe command): a joint whose inputs (q_d, q_ddot,
// tau, measured q_dot) hold a non-finite value, or whose command would not be
// finite in float, gets
//   mode = kDamping, position = the last finite position setpoint,
//   velocity = 0, feed-forward = 0, stiffness = 0, damping = safe_damping,
// its integrator restarts from zero, and the event is counted (per joint and
// in total). A non-finite value never reaches a hal::JointCommand.
// SafeCommands() gives that command to every joint (e.g. when the ID QP
// failed and its outputs must not be used).
//
// Real-time: fixed-size, no heap, no exceptions.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "hal/joint_types.hpp"

namespace wbc::output {

/// One joint's output configuration (plain data).
struct JointOutputConfig {
  hal::JointMode mode = hal::JointMode::kImpedance;
  double stiffness_Nm_per_rad = 0.0;
  double damping_Nms_per_rad = 0.0;
  double leak_rate_per_s = 0.0;          ///< alpha of Hopkins (22)
  double velocity_setpoint_scale = 1.0;  ///< gamma of Hopkins (23), in [0, 1]
  double safe_damping_Nms_per_rad = 1.0; ///< damping of the safe command
  double position_lower = 0.0;           ///< lower > upper: no position clamp
  double position_upper = -1.0;
  double velocity_limit = 0.0;           ///< <= 0: no velocity clamp
  double torque_limit = 0.0;             ///< <= 0: feed-forward forced to 0
};

/// True when every field is finite and in range (gains >= 0, gamma in [0, 1], |x| <= 1e30).
inline bool IsValid(const JointOutputConfig& c) {
  const double fields[] = {c.stiffness_Nm_per_rad, c.damping_Nms_per_rad, c.leak_rate_per_s,
                           c.velocity_setpoint_scale, c.safe_damping_Nms_per_rad, c.position_lower,
                           c.position_upper, c.velocity_limit, c.torque_limit};
  for (double f : fields) {
    if (!std::isfinite(f) || std::abs(f) > 1e30) return false;  // 1e30: safely inside float
  }
  return c.stiffness_Nm_per_rad >= 0.0 && c.damping_Nms_per_rad >= 0.0 && c.leak_rate_per_s >= 0.0 &&
         c.velocity_setpoint_scale >= 0.0 && c.velocity_setpoint_scale <= 1.0 &&
         c.safe_damping_Nms_per_rad >= 0.0 && static_cast<uint8_t>(c.mode) < hal::kJointModeCount;
}

template <int kNumJoints>
using JointOutputTable = std::array<JointOutputConfig, kNumJoints>;

/// A table with every joint's limits from the generated model and the gains of `gains`.
template <class Model>
JointOutputTable<Model::kNumJoints> MakeJointOutputTable(const JointOutputConfig& gains) {
  JointOutputTable<Model::kNumJoints> table{};
  for (int j = 0; j < Model::kNumJoints; ++j) {
    const auto& jd = Model::kJoints[static_cast<std::size_t>(j)];
    JointOutputConfig& c = table[static_cast<std::size_t>(j)];
    c = gains;
    c.position_lower = jd.lower;
    c.position_upper = jd.upper;
    c.velocity_limit = jd.velocity_limit;
    c.torque_limit = jd.torque_limit;
  }
  return table;
}

template <class Model>
class JointSetpointStage {
 public:
  static constexpr int kNj = Model::kNumJoints;
  using JointVector = Eigen::Matrix<double, kNj, 1>;
  using Table = JointOutputTable<kNj>;
  using Commands = std::array<hal::JointCommand, kNj>;

  struct Counters {
    uint32_t non_finite_total = 0;            ///< joint-ticks given the safe command
    std::array<uint32_t, kNj> non_finite{};   ///< per joint
    uint32_t safe_ticks = 0;                  ///< SafeCommands calls
  };

  /// A table entry that fails IsValid is replaced by a damping-only entry
  /// with the model's limits; configured() is then false.
  JointSetpointStage(const Table& table, double dt) : dt_(dt) {
    configured_ = dt > 0.0 && std::isfinite(dt);
    for (int j = 0; j < kNj; ++j) {
      const JointOutputConfig& c = table[static_cast<std::size_t>(j)];
      if (IsValid(c)) {
        table_[static_cast<std::size_t>(j)] = c;
      } else {
        configured_ = false;
        JointOutputConfig safe{};
        safe.mode = hal::JointMode::kDamping;
        safe.position_lower = Model::kJoints[static_cast<std::size_t>(j)].lower;
        safe.position_upper = Model::kJoints[static_cast<std::size_t>(j)].upper;
        table_[static_cast<std::size_t>(j)] = safe;
      }
    }
    if (!configured_) dt_ = 0.0;  // integrators frozen
    for (int j = 0; j < kNj; ++j) {
      const JointOutputConfig& c = table_[static_cast<std::size_t>(j)];
      last_position_[static_cast<std::size_t>(j)] = c.position_lower <= c.position_upper
                                                        ? std::clamp(0.0, c.position_lower, c.position_upper)
                                                        : 0.0;
    }
    qd_star_.setZero();
  }

  bool configured() const { return configured_; }
  const Table& table() const { return table_; }

  /// Starts the integrators at the measured joint velocities (0 if non-finite)
  /// and the held positions at the measured ones.
  void Reset(const JointVector& q_measured, const JointVector& qd_measured) {
    for (int j = 0; j < kNj; ++j) {
      qd_star_(j) = std::isfinite(qd_measured(j)) ? ClampVelocity(j, qd_measured(j)) : 0.0;
      if (std::isfinite(q_measured(j))) last_position_[static_cast<std::size_t>(j)] = ClampPosition(j, q_measured(j));
    }
  }

  /// One tick: q_d from IK, q_ddot and tau from ID, measured joint velocity.
  void Update(const JointVector& q_d, const JointVector& qdd_id, const JointVector& tau_id,
              const JointVector& qd_measured, Commands& out) {
    for (int j = 0; j < kNj; ++j) {
      const std::size_t i = static_cast<std::size_t>(j);
      const JointOutputConfig& c = table_[i];
      hal::JointCommand& cmd = out[i];
      if (!std::isfinite(q_d(j)) || !std::isfinite(qdd_id(j)) || !std::isfinite(tau_id(j)) ||
          !std::isfinite(qd_measured(j))) {
        Safe(j, cmd);
        continue;
      }
      // Hopkins (22): the integral leaks toward the measured velocity at rate alpha.
      const double qdd_star = c.leak_rate_per_s * (qd_measured(j) - qd_star_(j)) + qdd_id(j);
      const double qd_star = ClampVelocity(j, qd_star_(j) + qdd_star * dt_);
      const double position = ClampPosition(j, q_d(j));
      const double torque = c.torque_limit > 0.0 ? std::clamp(tau_id(j), -c.torque_limit, c.torque_limit) : 0.0;
      const double velocity = c.velocity_setpoint_scale * qd_star;
      if (!FitsFloat(position) || !FitsFloat(velocity)) {
        Safe(j, cmd);  // a finite double beyond float range (only possible without a limit)
        continue;
      }
      hal::JointCommand next;
      next.mode = c.mode;
      next.position_rad = static_cast<float>(position);
      next.velocity_rad_per_s = static_cast<float>(velocity);
      next.feedforward_torque_Nm = static_cast<float>(torque);
      next.stiffness_Nm_per_rad = static_cast<float>(c.stiffness_Nm_per_rad);
      next.damping_Nms_per_rad = static_cast<float>(c.damping_Nms_per_rad);
      qd_star_(j) = qd_star;
      last_position_[i] = position;
      cmd = next;
    }
  }

  /// The safe command for every joint (integrators restart from zero).
  void SafeCommands(Commands& out) {
    ++counters_.safe_ticks;
    for (int j = 0; j < kNj; ++j) {
      SafeCommand(j, out[static_cast<std::size_t>(j)]);
      qd_star_(j) = 0.0;
    }
  }

  /// q_dot*_a, the integrator state (before the gamma scale).
  const JointVector& velocity_setpoints() const { return qd_star_; }
  const Counters& counters() const { return counters_; }

 private:
  /// Converting a double beyond float range is undefined behaviour: check first.
  static bool FitsFloat(double x) {
    return std::abs(x) <= static_cast<double>(std::numeric_limits<float>::max());
  }
  double ClampPosition(int j, double q) const {
    const JointOutputConfig& c = table_[static_cast<std::size_t>(j)];
    return c.position_lower <= c.position_upper ? std::clamp(q, c.position_lower, c.position_upper) : q;
  }
  double ClampVelocity(int j, double v) const {
    const double lim = table_[static_cast<std::size_t>(j)].velocity_limit;
    return lim > 0.0 ? std::clamp(v, -lim, lim) : v;
  }
  void SafeCommand(int j, hal::JointCommand& cmd) const {
    cmd = hal::JointCommand{};
    cmd.mode = hal::JointMode::kDamping;
    cmd.position_rad = static_cast<float>(last_position_[static_cast<std::size_t>(j)]);
    cmd.damping_Nms_per_rad = static_cast<float>(table_[static_cast<std::size_t>(j)].safe_damping_Nms_per_rad);
  }
  void Safe(int j, hal::JointCommand& cmd) {
    ++counters_.non_finite_total;
    ++counters_.non_finite[static_cast<std::size_t>(j)];
    qd_star_(j) = 0.0;
    SafeCommand(j, cmd);
  }

  Table table_{};
  double dt_;
  bool configured_ = false;
  JointVector qd_star_;
  std::array<double, kNj> last_position_{};
  Counters counters_{};
};

}  // namespace wbc::output
