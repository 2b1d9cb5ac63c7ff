#pragma once
// A rotary series-elastic joint: motor and gearbox (inertia and friction
// reflected to the gearbox output), a torsion spring, and the joint-side
// load. The model the joint-firmware tests close their loop on and the
// simulator's virtual joint boards share.
//
//   J_m thetaddot = tau_m - b_m thetadot - tau_s
//   J_l qddot     = tau_s - b_l qdot + tau_ext
//   tau_s         = k_s (theta - q) + b_s (thetadot - qdot)
//
// theta: motor angle at the gearbox output; q: joint angle; the spring
// torque tau_s is what the joint receives (b_s, the spring's own damping, is
// zero unless configured). With the output locked (torque-bandwidth tests,
// as on a test stand) q stays where it is. The simulator (host_sim/) drives
// the output instead: it sets q, qdot from the rigid-body simulation, and
// between two of its steps q moves on at that qdot while the plant integrates
// the motor side, whose TransmittedTorqueNm() drives the joint.
// Integrated with classical RK4 on a sub-step, in the Scalar the caller picks.
namespace wbc::sim {

/// What the joint side does over a step.
enum class SeriesElasticOutput {
  kFree,    ///< the load inertia, integrated with the motor
  kLocked,  ///< q stays where it is (a test stand)
  /// Driven from outside (SetState): q moves at the qdot last set, which
  /// stays. A spring whose far end is held still between the rigid-body
  /// simulation's steps would wind up by k qdot h each step and then jump
  /// back: a sawtooth of 0.7 N m at 0.45 rad/s with 2 kHz physics, which the
  /// joint board's force loop differentiates.
  kDriven,
};

template <typename Scalar>
struct SeriesElasticParameters {
  Scalar motor_inertia_kgm2 = Scalar(0.3);       ///< rotor inertia x gear ratio^2
  Scalar motor_friction_Nms = Scalar(2.0);
  Scalar spring_stiffness_Nm_per_rad = Scalar(3000.0);
  Scalar load_inertia_kgm2 = Scalar(1.0);
  Scalar load_friction_Nms = Scalar(0.5);
  Scalar motor_torque_limit_Nm = Scalar(200.0);  ///< the drive saturates here
  SeriesElasticOutput output = SeriesElasticOutput::kFree;
  Scalar spring_damping_Nms_per_rad = Scalar(0);  ///< b_s: damping in parallel with the spring
};

template <typename Scalar>
struct SeriesElasticState {
  Scalar motor_angle_rad = Scalar(0);
  Scalar motor_velocity_rad_per_s = Scalar(0);
  Scalar joint_angle_rad = Scalar(0);
  Scalar joint_velocity_rad_per_s = Scalar(0);
};

template <typename Scalar>
class SeriesElasticPlant {
 public:
  explicit SeriesElasticPlant(const SeriesElasticParameters<Scalar>& parameters = {}) : p_(parameters) {}

  /// Advances by dt with the motor torque and external joint torque held.
  void Step(Scalar dt_s, Scalar motor_torque_Nm, Scalar external_torque_Nm, int substeps = 4) {
    const Scalar limit = p_.motor_torque_limit_Nm;
    const Scalar tau = motor_torque_Nm > limit ? limit : (motor_torque_Nm < -limit ? -limit : motor_torque_Nm);
    const Scalar h = dt_s / static_cast<Scalar>(substeps);
    for (int i = 0; i < substeps; ++i) {
      const Derivative k1 = Evaluate(x_, tau, external_torque_Nm);
      const Derivative k2 = Evaluate(Advance(x_, k1, h / Scalar(2)), tau, external_torque_Nm);
      const Derivative k3 = Evaluate(Advance(x_, k2, h / Scalar(2)), tau, external_torque_Nm);
      const Derivative k4 = Evaluate(Advance(x_, k3, h), tau, external_torque_Nm);
      Derivative sum;
      for (int j = 0; j < 4; ++j) sum.d[j] = k1.d[j] + Scalar(2) * k2.d[j] + Scalar(2) * k3.d[j] + k4.d[j];
      x_ = Advance(x_, sum, h / Scalar(6));
    }
  }

  Scalar SpringTorqueNm() const { return p_.spring_stiffness_Nm_per_rad * SpringDeflectionRad(); }
  /// tau_s = k_s (theta - q) + b_s (thetadot - qdot): the torque the joint receives.
  Scalar TransmittedTorqueNm() const {
    return p_.spring_stiffness_Nm_per_rad * SpringDeflectionRad() +
           p_.spring_damping_Nms_per_rad * (x_.motor_velocity_rad_per_s - x_.joint_velocity_rad_per_s);
  }
  Scalar SpringDeflectionRad() const { return x_.motor_angle_rad - x_.joint_angle_rad; }
  const SeriesElasticState<Scalar>& State() const { return x_; }
  void SetState(const SeriesElasticState<Scalar>& state) { x_ = state; }
  const SeriesElasticParameters<Scalar>& Parameters() const { return p_; }

 private:
  struct Derivative {
    Scalar d[4] = {Scalar(0), Scalar(0), Scalar(0), Scalar(0)};
  };
  Derivative Evaluate(const SeriesElasticState<Scalar>& x, Scalar tau_m, Scalar tau_ext) const {
    const Scalar spring = p_.spring_stiffness_Nm_per_rad * (x.motor_angle_rad - x.joint_angle_rad) +
                          p_.spring_damping_Nms_per_rad * (x.motor_velocity_rad_per_s - x.joint_velocity_rad_per_s);
    Derivative out;
    out.d[0] = x.motor_velocity_rad_per_s;
    out.d[1] = (tau_m - p_.motor_friction_Nms * x.motor_velocity_rad_per_s - spring) / p_.motor_inertia_kgm2;
    if (p_.output == SeriesElasticOutput::kDriven) {
      out.d[2] = x.joint_velocity_rad_per_s;
    } else if (p_.output == SeriesElasticOutput::kFree) {
      out.d[2] = x.joint_velocity_rad_per_s;
      out.d[3] = (spring - p_.load_friction_Nms * x.joint_velocity_rad_per_s + tau_ext) / p_.load_inertia_kgm2;
    }
    return out;
  }
  static SeriesElasticState<Scalar> Advance(const SeriesElasticState<Scalar>& x, const Derivative& k, Scalar h) {
    SeriesElasticState<Scalar> y = x;
    y.motor_angle_rad += h * k.d[0];
    y.motor_velocity_rad_per_s += h * k.d[1];
    y.joint_angle_rad += h * k.d[2];
    y.joint_velocity_rad_per_s += h * k.d[3];
    return y;
  }

  SeriesElasticParameters<Scalar> p_;
  SeriesElasticState<Scalar> x_;
};

}  // namespace wbc::sim
