// The joint loop on the simulated series-elastic plant (host_sim/plant), at
// 10 kHz, commands through encoded frames: torque step and torque bandwidth
// with the output locked (as on a test stand), position step and sine in
// impedance mode with the load free, and the damping of Hopkins' (23)/(24).
// The figures are printed ("[figure] ...") and bounded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "firmware/joint/test/board_fixture.hpp"

namespace wbc::firmware {
namespace {

using testing::ClosedLoop;

struct StepFigures {
  double rise_time_s;   ///< 10 % to 90 % of the step
  double overshoot;     ///< peak beyond the final value, fraction of the step
  double final_value;
};

StepFigures Analyse(const std::vector<double>& y, double dt, double step) {
  StepFigures f{-1.0, 0.0, y.back()};
  int t10 = -1, t90 = -1;
  double peak = y[0];
  for (size_t i = 0; i < y.size(); ++i) {
    if (t10 < 0 && y[i] >= 0.1 * step) t10 = static_cast<int>(i);
    if (t90 < 0 && y[i] >= 0.9 * step) t90 = static_cast<int>(i);
    peak = std::max(peak, y[i]);
  }
  if (t10 >= 0 && t90 >= 0) f.rise_time_s = (t90 - t10) * dt;
  f.overshoot = (peak - step) / step;
  return f;
}

JointBoardConfig Config() {
  JointBoardConfig c;
  c.loop_rate_hz = 10000.0f;
  c.command_timeout_s = 1.0f;  // commands are sent every 1 ms below; long runs stay active
  return c;
}

sim::SeriesElasticParameters<double> LockedPlant() {
  sim::SeriesElasticParameters<double> p;
  p.output = sim::SeriesElasticOutput::kLocked;
  // The real actuator differs from the firmware's nominal model (0.3, 2, 3000):
  // the observer and feedback have to cover the difference.
  p.motor_inertia_kgm2 = 0.33;
  p.motor_friction_Nms = 3.0;
  p.spring_stiffness_Nm_per_rad = 3000.0;
  return p;
}

hal::JointCommand TorqueCommand(float tau) {
  hal::JointCommand c;
  c.mode = hal::JointMode::kTorque;
  c.feedforward_torque_Nm = tau;
  return c;
}

TEST(JointTracking, TorqueStepLockedOutput) {
  ClosedLoop loop(Config(), LockedPlant());
  ASSERT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  const double dt = 1.0 / loop.config.loop_rate_hz;
  std::vector<double> torque;
  for (int i = 0; i < 3000; ++i) {  // 0.3 s
    if (i % 10 == 0) loop.SendCommand(TorqueCommand(20.0f));
    loop.Tick();
    torque.push_back(loop.plant.SpringTorqueNm());
  }
  const StepFigures f = Analyse(torque, dt, 20.0);
  std::printf("[figure] torque step 0->20 N m (locked output, 10 kHz): rise time %.2f ms, overshoot %.1f %%, final %.3f N m\n",
              f.rise_time_s * 1e3, f.overshoot * 100.0, f.final_value);
  EXPECT_GT(f.rise_time_s, 0.0);
  EXPECT_LT(f.rise_time_s, 0.02);
  EXPECT_LT(f.overshoot, 0.25);
  EXPECT_NEAR(f.final_value, 20.0, 0.2);
}

/// Closed-loop gain |tau_s / tau_d| at one frequency, by correlation over
/// whole periods after the transient.
double TorqueGainAt(double frequency_hz) {
  ClosedLoop loop(Config(), LockedPlant());
  EXPECT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  const double dt = 1.0 / loop.config.loop_rate_hz;
  const double amplitude = 10.0;
  const int settle = static_cast<int>(0.2 / dt);
  const int periods = std::max(2, static_cast<int>(std::ceil(0.2 * frequency_hz)));
  const int samples = static_cast<int>(std::round(periods / frequency_hz / dt));
  double in_phase = 0.0, quadrature = 0.0;
  for (int i = 0; i < settle + samples; ++i) {
    const double t = i * dt;
    const float tau_d = static_cast<float>(amplitude * std::sin(2.0 * M_PI * frequency_hz * t));
    loop.SendCommand(TorqueCommand(tau_d));  // every tick: the reference itself is sampled at 10 kHz
    loop.Tick();
    if (i >= settle) {
      const double y = loop.plant.SpringTorqueNm();
      in_phase += y * std::sin(2.0 * M_PI * frequency_hz * t);
      quadrature += y * std::cos(2.0 * M_PI * frequency_hz * t);
    }
  }
  return 2.0 * std::hypot(in_phase, quadrature) / samples / amplitude;
}

TEST(JointTracking, TorqueBandwidthLockedOutput) {
  const double frequencies[] = {1, 2, 5, 10, 20, 30, 40, 50, 60, 80, 100, 130, 160, 200, 250, 300};
  double previous_f = 0.0, previous_gain = 1.0, bandwidth = -1.0;
  const double half_power = 1.0 / std::sqrt(2.0);
  for (double f : frequencies) {
    const double gain = TorqueGainAt(f);
    std::printf("[figure] torque loop gain at %5.0f Hz: %.3f\n", f, gain);
    if (f == 1.0) {
      // The slow integrator / observer pole pair leaves a few per cent of
      // low-frequency peaking.
      EXPECT_NEAR(gain, 1.0, 0.05);
    }
    if (bandwidth < 0.0 && gain < half_power) {
      // Interpolate in log frequency between the bracketing points.
      const double a = (previous_gain - half_power) / (previous_gain - gain);
      bandwidth = std::exp(std::log(previous_f) + a * (std::log(f) - std::log(previous_f)));
    }
    previous_f = f;
    previous_gain = gain;
  }
  std::printf("[figure] torque bandwidth (-3 dB, locked output, 10 kHz loop): %.1f Hz\n", bandwidth);
  EXPECT_GT(bandwidth, 20.0);
}

TEST(JointTracking, PositionStepAndSineInImpedanceMode) {
  sim::SeriesElasticParameters<double> p;  // free load, 1 kg m^2
  ClosedLoop loop(Config(), p);
  ASSERT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  const double dt = 1.0 / loop.config.loop_rate_hz;
  hal::JointCommand c;
  c.mode = hal::JointMode::kImpedance;
  c.position_rad = 0.3f;
  c.stiffness_Nm_per_rad = 400.0f;
  c.damping_Nms_per_rad = 30.0f;
  std::vector<double> q;
  for (int i = 0; i < 10000; ++i) {  // 1 s
    if (i % 10 == 0) loop.SendCommand(c);
    loop.Tick();
    q.push_back(loop.plant.State().joint_angle_rad);
  }
  const StepFigures f = Analyse(q, dt, 0.3);
  std::printf("[figure] position step 0->0.3 rad (kp 400, kd 30, 1 kg m^2 load): rise time %.1f ms, overshoot %.1f %%, "
              "final %.4f rad\n", f.rise_time_s * 1e3, f.overshoot * 100.0, f.final_value);
  EXPECT_GT(f.rise_time_s, 0.0);
  EXPECT_LT(f.rise_time_s, 0.15);
  EXPECT_LT(f.overshoot, 0.15);
  EXPECT_NEAR(f.final_value, 0.3, 0.01);

  // 1 Hz sine of 0.2 rad with the velocity feed-forward of the reference.
  double squared_error = 0.0;
  int count = 0;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * dt;
    if (i % 10 == 0) {
      c.position_rad = static_cast<float>(0.3 + 0.2 * std::sin(2.0 * M_PI * t));
      c.velocity_rad_per_s = static_cast<float>(0.2 * 2.0 * M_PI * std::cos(2.0 * M_PI * t));
      loop.SendCommand(c);
    }
    loop.Tick();
    if (i >= 10000) {
      const double reference = 0.3 + 0.2 * std::sin(2.0 * M_PI * (t + dt));
      squared_error += std::pow(loop.plant.State().joint_angle_rad - reference, 2);
      ++count;
    }
  }
  const double rms = std::sqrt(squared_error / count);
  std::printf("[figure] position sine 1 Hz, 0.2 rad: RMS tracking error %.4f rad\n", rms);
  EXPECT_LT(rms, 0.02);
}

double VelocityAfter(ImpedanceVariant variant, double seconds) {
  JointBoardConfig config = Config();
  config.variant = variant;
  ClosedLoop loop(config, {});
  EXPECT_EQ(loop.board.Configure(loop.config), ConfigError::kNone);
  sim::SeriesElasticState<double> x;
  x.joint_velocity_rad_per_s = 2.0;
  x.motor_velocity_rad_per_s = 2.0;
  loop.plant.SetState(x);
  hal::JointCommand c;
  c.mode = hal::JointMode::kImpedance;
  c.damping_Nms_per_rad = 20.0f;  // b_q for (23), b_l for (24) (J_l = 1); zero stiffness, zero setpoint velocity
  const int ticks = static_cast<int>(seconds * config.loop_rate_hz);
  for (int i = 0; i < ticks; ++i) {
    if (i % 10 == 0) loop.SendCommand(c);
    loop.Tick();
  }
  return loop.plant.State().joint_velocity_rad_per_s;
}

TEST(JointTracking, HopkinsVariantsDampTheJoint) {
  // Load friction alone (0.5 N m s/rad on 1 kg m^2) would leave 2 e^-0.1 = 1.8 rad/s
  // after 0.2 s; 20 N m s/rad of damping brings it near zero (tau = 1/20 s).
  const double v_feng = VelocityAfter(ImpedanceVariant::kFengPd, 0.2);
  const double v_outer = VelocityAfter(ImpedanceVariant::kHopkinsOuterDamping, 0.2);
  const double v_inner = VelocityAfter(ImpedanceVariant::kHopkinsInnerDamping, 0.2);
  std::printf("[figure] joint velocity 0.2 s after 2 rad/s, damping 20: Feng %.3f, Hopkins (23) %.3f, (24) %.3f rad/s\n",
              v_feng, v_outer, v_inner);
  EXPECT_LT(std::fabs(v_outer), 0.2);
  EXPECT_LT(std::fabs(v_inner), 0.2);
  // With gamma = 1 and zero setpoint, (23) is the PD law with kp = 0.
  EXPECT_NEAR(v_outer, v_feng, 1e-6);
}

}  // namespace
}  // namespace wbc::firmware
