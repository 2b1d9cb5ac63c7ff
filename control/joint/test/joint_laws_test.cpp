// The joint laws against closed forms: Tustin biquad DC gain and step, the
// disturbance observer recovering a constant disturbance on the nominal
// plant, the impedance and Hopkins formulas at hand-computed points.
#include <gtest/gtest.h>

#include "control/joint/biquad.hpp"
#include "control/joint/disturbance_observer.hpp"
#include "control/joint/hopkins_impedance.hpp"
#include "control/joint/impedance.hpp"
#include "control/joint/sea_force_control.hpp"
#include "host_sim/plant/series_elastic_plant.hpp"

namespace wbc::control {
namespace {

TEST(TustinBiquad, LowPassDcGainAndSettling) {
  // w = 200 rad/s, zeta = 0.7: DC gain 1, settled after 0.5 s (70 time constants of 1/(zeta w)).
  TustinBiquad<double> f;
  ASSERT_TRUE(f.Configure({0.0, 0.0, 40000.0, 1.0, 280.0, 40000.0}, 1e-4));
  double y = 0.0;
  for (int i = 0; i < 5000; ++i) y = f.Step(3.0);
  EXPECT_NEAR(y, 3.0, 1e-9);
  f.Reset(2.0);
  EXPECT_NEAR(f.Step(2.0), 2.0, 1e-12);  // steady state from the first sample
}

TEST(Impedance, FengEquationOne) {
  const ImpedanceSetpoint<float> s{0.5f, 1.0f, 2.0f, 100.0f, 3.0f};
  // 2 + 100 (0.5 - 0.4) + 3 (1.0 - 0.5) = 2 + 10 + 1.5
  EXPECT_FLOAT_EQ(ImpedanceTorque(s, 0.4f, 0.5f), 13.5f);
}

TEST(Hopkins, OuterAndInnerLoopDamping) {
  // (23): (10 + 4 (0.5 * 2 - 3)) / 0.05 = (10 - 8) / 0.05 = 40
  EXPECT_DOUBLE_EQ(HopkinsOuterLoopDampingForce(10.0, 4.0, 0.5, 2.0, 3.0, 0.05), 40.0);
  // (24): 10 / 0.05 + 100 (0.5 * 0.05 * 2 - 0.2) = 200 + 100 * (-0.15) = 185
  EXPECT_NEAR(HopkinsInnerLoopDampingForce(10.0, 100.0, 0.5, 2.0, 0.2, 0.05), 185.0, 1e-12);
  // b = 0: both are a plain torque controller.
  EXPECT_DOUBLE_EQ(HopkinsOuterLoopDampingForce(10.0, 0.0, 1.0, 2.0, 3.0, 0.05), 200.0);
  EXPECT_DOUBLE_EQ(HopkinsInnerLoopDampingForce(10.0, 0.0, 1.0, 2.0, 3.0, 0.05), 200.0);
}

TEST(DisturbanceObserver, RecoversConstantInputDisturbance) {
  // On the nominal locked plant, a constant torque d added to the command is
  // estimated as d once the filters settle (Q has unit DC gain).
  sim::SeriesElasticParameters<double> p;
  p.output = sim::SeriesElasticOutput::kLocked;
  sim::SeriesElasticPlant<double> plant(p);
  SpringForceDisturbanceObserver<double> dob;
  ASSERT_TRUE(dob.Configure({p.motor_inertia_kgm2, p.motor_friction_Nms, p.spring_stiffness_Nm_per_rad}, 300.0, 0.7,
                            1e-4));
  const double u = 5.0, d = 7.0;
  for (int i = 0; i < 20000; ++i) {
    plant.Step(1e-4, u + d, 0.0);
    dob.Step(plant.SpringTorqueNm(), u);
  }
  EXPECT_NEAR(dob.Estimate(), d, 1e-3);
}

TEST(SeaForceController, DisturbanceObserverCancelsFrictionBias) {
  // The plant has 3x the nominal friction and a 5 N m Coulomb-like bias on the
  // motor; with the observer the steady torque error vanishes without relying
  // on the integrator (ki = 0).
  sim::SeriesElasticParameters<double> p;
  p.output = sim::SeriesElasticOutput::kLocked;
  sim::SeriesElasticPlant<double> plant(p);
  SeaForceController<double> with_dob, without_dob;
  SeaForceGains<double> gains{0.5, 0.0, 0.0, 2000.0, 50.0, 200.0, 300.0, 0.7};
  const NominalSeaModel<double> nominal{p.motor_inertia_kgm2, p.motor_friction_Nms, p.spring_stiffness_Nm_per_rad};
  ASSERT_TRUE(with_dob.Configure(gains, nominal, 1e-4));
  gains.dob_bandwidth_rad_per_s = 0.0;
  ASSERT_TRUE(without_dob.Configure(gains, nominal, 1e-4));
  for (SeaForceController<double>* c : {&with_dob, &without_dob}) {
    plant.SetState({});
    double u = 0.0;
    for (int i = 0; i < 80000; ++i) {
      u = c->Step(20.0, plant.SpringTorqueNm());
      plant.Step(1e-4, u - 5.0, 0.0);
    }
    const double error = 20.0 - plant.SpringTorqueNm();
    if (c == &with_dob) {
      EXPECT_NEAR(error, 0.0, 1e-3);
    } else {
      EXPECT_GT(std::abs(error), 1.0);  // proportional-only leaves the bias / (1 + kp)
    }
  }
}

}  // namespace
}  // namespace wbc::control
