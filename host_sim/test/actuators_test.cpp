// The virtual actuators between the joint boards (10 kHz) and ODE (1 kHz):
// a board's force loop, closed on a series-elastic actuator whose joint the
// physics moves only every tenth board tick, delivers the torque it is asked
// for. With the joint held between physics steps (the model before session
// 12), the spring winds up and jumps back once per physics step, and the
// loop's derivative turns the jumps into a motor command chattering between
// its +-limits (a joint accelerating at 3 rad/s^2: -10 N m delivered for
// -0.4 asked).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "control/joint/sea_force_control.hpp"
#include "control/output/torque_lead.hpp"
#include "firmware/central/whole_body/whole_body_robot_controller.hpp"
#include "boards/default_robot/generated/default_robot_model.hpp"
#include "host_sim/actuators.hpp"

namespace wbc::sim {
namespace {

constexpr double kBoardDt = 1e-4;
constexpr int kBoardTicksPerPhysicsStep = 10;  // the default robot: 1 kHz physics

ActuatorParameters AnkleLike() {
  ActuatorParameters p;  // the default robot's ankle pitch (robot.yaml) with sim's friction and spring damping
  p.series_elastic = true;
  p.gear_ratio = 120.0;
  p.rotor_inertia_kgm2 = 0.00015;
  p.spring_stiffness_Nm_per_rad = 3000.0;
  p.spring_damping_Nms_per_rad = 2.0;
  p.motor_friction_Nms = 2.0;
  p.torque_limit_Nm = 200.0;
  p.position_noise_rad = 0.0;
  p.velocity_noise_rad_per_s = 0.0;
  p.deflection_noise_rad = 0.0;
  return p;
}

// The force-loop gains the simulator gives a series-elastic actuator
// (simulation.cpp): kp 8, ki 30, kd placed for a 0.8 damping ratio with the
// output held, no disturbance observer.
void ConfigureSimForceLoop(const ActuatorParameters& p, control::SeaForceController<float>& loop) {
  const double kp = 8.0, J = p.ReflectedInertia(), k = p.spring_stiffness_Nm_per_rad;
  const double kd = SeaForceLoopKd(p, kp, 0.8);
  const control::SeaForceGains<float> gains{static_cast<float>(kp), 30.0f, static_cast<float>(kd), 3000.0f,
                                            60.0f, static_cast<float>(p.torque_limit_Nm), 0.0f, 0.8f};
  const control::NominalSeaModel<float> nominal{static_cast<float>(J), static_cast<float>(p.motor_friction_Nms),
                                                static_cast<float>(k)};
  EXPECT_TRUE(loop.Configure(gains, nominal, static_cast<float>(kBoardDt)));
}

struct TrackingFigures {
  double mean_abs_error_Nm = 0.0;  // delivered against desired, after the first 0.5 s
  double max_abs_command_Nm = 0.0;
};

// The joint follows q(t) = a sin(w t) (a swinging ankle's range and rate),
// set at the physics rate; the board asks for a constant torque.
TrackingFigures TrackWhileTheJointSwings(double desired_Nm, bool joint_moves_on) {
  ActuatorParameters p = AnkleLike();
  p.joint_moves_on = joint_moves_on;
  JointActuator actuator(p, 0.0);
  control::SeaForceController<float> loop;
  ConfigureSimForceLoop(p, loop);
  const double k = p.spring_stiffness_Nm_per_rad;
  GaussianNoise noise(1);
  const double a = 0.25, w = 2.0 * M_PI * 0.5;  // up to 0.79 rad/s and 2.5 rad/s^2
  TrackingFigures f;
  double error_sum = 0.0;
  int n = 0;
  for (int i = 0; i < 30000; ++i) {  // 3 s
    const double t = i * kBoardDt;
    if (i % kBoardTicksPerPhysicsStep == 0) actuator.SetJointState(a * std::sin(w * t), a * w * std::cos(w * t));
    const hal::JointSensorSample s = actuator.Sample(noise);
    const float command = loop.Step(static_cast<float>(desired_Nm), static_cast<float>(k * s.spring_deflection_rad));
    actuator.Step(kBoardDt, command, true);
    if (t < 0.5) continue;
    error_sum += std::abs(actuator.JointTorqueNm() - desired_Nm);
    ++n;
    f.max_abs_command_Nm = std::max(f.max_abs_command_Nm, std::abs(static_cast<double>(command)));
  }
  f.mean_abs_error_Nm = error_sum / n;
  return f;
}

TEST(SimActuators, AForceLoopTracksAJointThePhysicsMovesAtALowerRate) {
  for (double desired : {-0.4, 5.0}) {
    const TrackingFigures f = TrackWhileTheJointSwings(desired, true);
    std::printf("[figure] SEA force loop at 10 kHz, joint moved by 1 kHz physics (0.25 rad, 0.5 Hz), %.1f N m asked: "
                "mean |error| %.3f N m, max |motor command| %.1f N m\n",
                desired, f.mean_abs_error_Nm, f.max_abs_command_Nm);
    EXPECT_LT(f.mean_abs_error_Nm, 0.3);
    // The command carries the motor's own inertia and friction (J qdd + b qd
    // < 4 N m here), nothing like the chatter at the drive's limit.
    EXPECT_LT(f.max_abs_command_Nm, 0.25 * AnkleLike().torque_limit_Nm);
  }
}

TEST(SimActuators, HeldBetweenPhysicsStepsTheForceLoopChatters) {
  // The model before session 12 (sim.joint_motion: hold), kept selectable to
  // reproduce the figures measured on it: its artefact, measured.
  const TrackingFigures f = TrackWhileTheJointSwings(-0.4, false);
  std::printf("[figure] the same with the joint held between physics steps: mean |error| %.3f N m, max |motor command| "
              "%.1f N m\n", f.mean_abs_error_Nm, f.max_abs_command_Nm);
  EXPECT_GT(f.max_abs_command_Nm, 0.5 * AnkleLike().torque_limit_Nm);
}

// The central sends a torque ramp at 1 kHz (a stance ankle's 300 N m/s at
// 1.0 s/step) to the ankle's board; the joint is held (a loaded stance
// ankle barely moves). Returns the largest |delivered - wanted| over the
// ramps, the error 90 ms into the first ramp (the loop settled on it), and
// the error once the torque has held still for 0.25 s.
struct RampFigures {
  double ramp_error_max_Nm = 0.0;
  double ramp_error_settled_Nm = 0.0;
  double held_error_Nm = 0.0;
};
RampFigures TrackARamp(double lead_s) {
  ActuatorParameters p = AnkleLike();
  JointActuator actuator(p, 0.0);
  control::SeaForceController<float> loop;
  ConfigureSimForceLoop(p, loop);
  const double k = p.spring_stiffness_Nm_per_rad;
  output::TorqueLead<1> lead;
  EXPECT_TRUE(lead.Configure({lead_s}, 0.002, 1e-3));  // controller.yaml lag_filter
  GaussianNoise noise(1);
  const double slope = 300.0;
  auto wanted = [&](double t) {  // 0.1 s up to 30 N m, held 0.3 s, 0.1 s back down
    if (t < 0.1) return 0.0;
    if (t < 0.2) return slope * (t - 0.1);
    if (t < 0.5) return 30.0;
    if (t < 0.6) return 30.0 - slope * (t - 0.5);
    return 0.0;
  };
  RampFigures f;
  Eigen::Matrix<double, 1, 1> sent = Eigen::Matrix<double, 1, 1>::Zero();
  for (int i = 0; i < 8000; ++i) {  // 0.8 s
    const double t = i * kBoardDt;
    if (i % kBoardTicksPerPhysicsStep == 0) {
      actuator.SetJointState(0.0, 0.0);
      sent(0) = wanted(t);  // the central's tick: the value it wants now, led
      lead.Apply(sent);
    }
    const hal::JointSensorSample s = actuator.Sample(noise);
    const float command = loop.Step(static_cast<float>(sent(0)), static_cast<float>(k * s.spring_deflection_rad));
    actuator.Step(kBoardDt, command, true);
    const double error = std::abs(actuator.JointTorqueNm() - wanted(t));
    if ((t > 0.1 && t < 0.2) || (t > 0.5 && t < 0.6)) f.ramp_error_max_Nm = std::max(f.ramp_error_max_Nm, error);
    if (std::abs(t - 0.19) < 0.5 * kBoardDt) f.ramp_error_settled_Nm = error;
    if (std::abs(t - 0.45) < 0.5 * kBoardDt) f.held_error_Nm = error;
  }
  return f;
}

TEST(SimActuators, TheTorqueLeadCancelsTheForceLoopsRampLag) {
  // The loop's ramp lag with the output held is 2 zeta / w_n (14.3 ms for
  // this ankle): what ForceLoopLag gives the default robot's ankle.
  const ActuatorParameters p = AnkleLike();
  const double lag = 2.0 * 0.8 / std::sqrt(p.spring_stiffness_Nm_per_rad * 9.0 / p.ReflectedInertia());
  using Model = robots::default_robot::Model;
  const auto model_lag = central::ForceLoopLag<Model>(8.0, 0.8, 1.0);
  int ankle = -1;
  for (int j = 0; j < Model::kNumJoints; ++j) {
    if (std::string(Model::kJoints[static_cast<std::size_t>(j)].name) == "l_ankle_pitch") ankle = j;
  }
  ASSERT_GE(ankle, 0);
  EXPECT_NEAR(model_lag[static_cast<std::size_t>(ankle)], lag, 1e-12);
  const RampFigures plain = TrackARamp(0.0), half = TrackARamp(0.5 * lag), full = TrackARamp(lag);
  std::printf("[figure] ankle SEA, a 300 N m/s torque ramp sent at 1 kHz (lag %.1f ms), without a lead / with half "
              "of it / all: error 90 ms into the ramp %.2f / %.2f / %.2f N m, largest on the ramps %.2f / %.2f / %.2f, "
              "held 0.25 s %.3f / %.3f / %.3f\n",
              1e3 * lag, plain.ramp_error_settled_Nm, half.ramp_error_settled_Nm, full.ramp_error_settled_Nm,
              plain.ramp_error_max_Nm, half.ramp_error_max_Nm, full.ramp_error_max_Nm, plain.held_error_Nm,
              half.held_error_Nm, full.held_error_Nm);
  // Without the lead the ramp is delivered its lag late, less what the
  // loop's slow integrator (ki 30, (1 + kp) / ki = 0.3 s) has made up by
  // then. That integrator is why half of the lag does as well as all of it
  // 90 ms into the ramp (controller.yaml lag_compensation: 0.5 when on).
  EXPECT_GT(plain.ramp_error_settled_Nm, 0.7 * 300.0 * lag);
  EXPECT_LT(half.ramp_error_settled_Nm, 0.4 * plain.ramp_error_settled_Nm);
  EXPECT_LT(full.ramp_error_settled_Nm, 0.4 * plain.ramp_error_settled_Nm);
  EXPECT_LT(half.ramp_error_max_Nm, 0.75 * plain.ramp_error_max_Nm);
  EXPECT_LT(full.ramp_error_max_Nm, 0.6 * plain.ramp_error_max_Nm);
  // A held torque is not led: what is left of the ramp's error decays in
  // the integrator as it does without the lead.
  EXPECT_NEAR(full.held_error_Nm, plain.held_error_Nm, 0.1);
}

TEST(SimActuators, TheJointMovesOnAtItsVelocityBetweenPhysicsSteps) {
  for (bool series_elastic : {true, false}) {
    ActuatorParameters p = AnkleLike();
    p.series_elastic = series_elastic;
    JointActuator actuator(p, 0.1);
    actuator.SetJointState(0.2, 0.5);
    for (int i = 0; i < 4; ++i) actuator.Step(kBoardDt, 0.0, true);
    EXPECT_NEAR(actuator.JointAngleRad(), 0.2 + 4 * kBoardDt * 0.5, 1e-12) << series_elastic;
    GaussianNoise noise(1);
    EXPECT_NEAR(actuator.Sample(noise).joint_position_rad, 0.2002, 1e-5) << series_elastic;  // 19-bit encoder
    p.joint_moves_on = false;
    JointActuator held(p, 0.1);
    held.SetJointState(0.2, 0.5);
    for (int i = 0; i < 4; ++i) held.Step(kBoardDt, 0.0, true);
    EXPECT_DOUBLE_EQ(held.JointAngleRad(), 0.2) << series_elastic;
  }
}

}  // namespace
}  // namespace wbc::sim
