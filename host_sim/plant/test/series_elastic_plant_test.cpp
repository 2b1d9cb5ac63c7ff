// The plant against closed forms: static deflection under a held torque, the
// locked-output natural frequency, and energy decay without input.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/series_elastic_plant.hpp"

namespace wbc::sim {
namespace {

TEST(SeriesElasticPlant, LockedOutputSettlesToTorqueOverStiffness) {
  SeriesElasticParameters<double> p;
  p.output = SeriesElasticOutput::kLocked;
  SeriesElasticPlant<double> plant(p);
  for (int i = 0; i < 10000; ++i) plant.Step(1e-3, 30.0, 0.0);  // 10 s: 33 decay times 2J/b
  EXPECT_NEAR(plant.SpringDeflectionRad(), 30.0 / p.spring_stiffness_Nm_per_rad, 1e-7);
  EXPECT_NEAR(plant.SpringTorqueNm(), 30.0, 1e-4);
}

TEST(SeriesElasticPlant, LockedNaturalFrequency) {
  // Undamped: theta(t) = theta0 cos(sqrt(k/J) t); a quarter period brings it to zero.
  SeriesElasticParameters<double> p;
  p.output = SeriesElasticOutput::kLocked;
  p.motor_friction_Nms = 0.0;
  SeriesElasticPlant<double> plant(p);
  SeriesElasticState<double> x;
  x.motor_angle_rad = 0.01;
  plant.SetState(x);
  const double w = std::sqrt(p.spring_stiffness_Nm_per_rad / p.motor_inertia_kgm2);
  const double quarter = 0.5 * M_PI / w;
  const int steps = 1000;
  for (int i = 0; i < steps; ++i) plant.Step(quarter / steps, 0.0, 0.0);
  EXPECT_NEAR(plant.State().motor_angle_rad, 0.0, 1e-8);
  EXPECT_NEAR(plant.State().motor_velocity_rad_per_s, -0.01 * w, 1e-7);
}

TEST(SeriesElasticPlant, FreeLoadMovesAndTorqueSaturates) {
  SeriesElasticParameters<double> p;
  p.motor_torque_limit_Nm = 10.0;
  SeriesElasticPlant<double> plant(p);
  for (int i = 0; i < 60000; ++i) plant.Step(1e-4, 1000.0, 0.0);  // 6 s, > 10 time constants of 0.52 s
  // With both frictions the steady velocity under 10 N m is 10 / (b_m + b_l).
  EXPECT_NEAR(plant.State().joint_velocity_rad_per_s, 10.0 / (p.motor_friction_Nms + p.load_friction_Nms), 1e-3);
}

TEST(SeriesElasticPlant, SpringDampingIsTransmittedAndDampsTheLockedMode) {
  // b_s in parallel with the spring: the joint receives k d + b_s d', and the
  // locked-output mode decays at (b_m + b_s) / 2J instead of b_m / 2J.
  SeriesElasticParameters<double> p;
  p.output = SeriesElasticOutput::kLocked;
  p.motor_friction_Nms = 0.0;
  SeriesElasticParameters<double> damped = p;
  damped.spring_damping_Nms_per_rad = 20.0;
  SeriesElasticPlant<double> a(p), b(damped);
  SeriesElasticState<double> x;
  x.motor_angle_rad = 0.01;
  a.SetState(x);
  b.SetState(x);
  for (int i = 0; i < 200; ++i) {  // 0.2 s = 6 decay times 2J / b_s
    a.Step(1e-3, 0.0, 0.0);
    b.Step(1e-3, 0.0, 0.0);
  }
  const auto energy = [](const SeriesElasticPlant<double>& plant) {
    const auto& s = plant.State();
    const auto& q = plant.Parameters();
    return 0.5 * q.motor_inertia_kgm2 * s.motor_velocity_rad_per_s * s.motor_velocity_rad_per_s +
           0.5 * q.spring_stiffness_Nm_per_rad * plant.SpringDeflectionRad() * plant.SpringDeflectionRad();
  };
  const double e0 = 0.5 * p.spring_stiffness_Nm_per_rad * 0.01 * 0.01;
  EXPECT_NEAR(energy(a), e0, 1e-6 * e0);           // undamped: RK4 keeps the energy
  EXPECT_LT(energy(b), std::exp(-5.0) * e0);       // damped: e^(-b t / J) = e^(-13.3)
  const auto& s = b.State();
  EXPECT_DOUBLE_EQ(b.TransmittedTorqueNm(), p.spring_stiffness_Nm_per_rad * b.SpringDeflectionRad() +
                                                20.0 * (s.motor_velocity_rad_per_s - s.joint_velocity_rad_per_s));
  EXPECT_DOUBLE_EQ(a.TransmittedTorqueNm(), a.SpringTorqueNm());  // b_s = 0: the old spring torque
}

}  // namespace
}  // namespace wbc::sim
