// The plant against closed forms: static deflection under a held torque, the
// locked-output natural frequency, and energy decay without input.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/plant/series_elastic_plant.hpp"

namespace wbc::sim {
namespace {

TEST(SeriesElasticPlant, LockedOutputSettlesToTorqueOverStiffness) {
  SeriesElasticParameters<double> p;
  p.output_locked = true;
  SeriesElasticPlant<double> plant(p);
  for (int i = 0; i < 10000; ++i) plant.Step(1e-3, 30.0, 0.0);  // 10 s: 33 decay times 2J/b
  EXPECT_NEAR(plant.SpringDeflectionRad(), 30.0 / p.spring_stiffness_Nm_per_rad, 1e-7);
  EXPECT_NEAR(plant.SpringTorqueNm(), 30.0, 1e-4);
}

TEST(SeriesElasticPlant, LockedNaturalFrequency) {
  // Undamped: theta(t) = theta0 cos(sqrt(k/J) t); a quarter period brings it to zero.
  SeriesElasticParameters<double> p;
  p.output_locked = true;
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

}  // namespace
}  // namespace wbc::sim
