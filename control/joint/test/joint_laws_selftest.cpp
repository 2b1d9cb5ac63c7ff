// The joint laws in float on the Cortex-M4: the same closed forms as the host test.
#include "control/joint/biquad.hpp"
#include "control/joint/hopkins_impedance.hpp"
#include "control/joint/impedance.hpp"
#include "tests/harness/selftest.hpp"

int main() {
  wbc::selftest::Begin("control_joint_laws");
  using namespace wbc::control;
  const ImpedanceSetpoint<float> s{0.5f, 1.0f, 2.0f, 100.0f, 3.0f};
  WBC_SELFTEST_NEAR(ImpedanceTorque(s, 0.4f, 0.5f), 13.5f, 1e-5f);
  WBC_SELFTEST_NEAR(HopkinsOuterLoopDampingForce(10.0f, 4.0f, 0.5f, 2.0f, 3.0f, 0.05f), 40.0f, 1e-4f);
  WBC_SELFTEST_NEAR(HopkinsInnerLoopDampingForce(10.0f, 100.0f, 0.5f, 2.0f, 0.2f, 0.05f), 185.0f, 1e-3f);
  TustinBiquad<float> f;
  WBC_SELFTEST_CHECK(f.Configure({0.0f, 0.0f, 40000.0f, 1.0f, 280.0f, 40000.0f}, 1e-4f));
  float y = 0.0f;
  for (int i = 0; i < 1000; ++i) y = f.Step(3.0f);
  WBC_SELFTEST_NEAR(y, 3.0f, 1e-4f);
  return wbc::selftest::End();
}
