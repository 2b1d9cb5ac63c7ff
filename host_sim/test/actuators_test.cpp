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

#include "control/joint/sea_force_control.hpp"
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
  // The force-loop gains the simulator gives these actuators (simulation.cpp).
  const double kp = 8.0, J = p.ReflectedInertia(), k = p.spring_stiffness_Nm_per_rad;
  const double wn = std::sqrt(k * (1.0 + kp) / J);
  const double kd = 2.0 * 0.8 * (1.0 + kp) / wn - p.motor_friction_Nms / k;
  control::SeaForceController<float> loop;
  const control::SeaForceGains<float> gains{static_cast<float>(kp), 30.0f, static_cast<float>(kd), 3000.0f,
                                            60.0f, static_cast<float>(p.torque_limit_Nm), 0.0f, 0.8f};
  const control::NominalSeaModel<float> nominal{static_cast<float>(J), static_cast<float>(p.motor_friction_Nms),
                                                static_cast<float>(k)};
  EXPECT_TRUE(loop.Configure(gains, nominal, static_cast<float>(kBoardDt)));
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
