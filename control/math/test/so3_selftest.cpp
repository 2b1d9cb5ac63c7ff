// SO(3) maps in float on the joint-controller target: the same identities the
// host test checks, on values whose answers are known in closed form.
#include <Eigen/LU>

#include "control/math/so3.hpp"
#include "tests/harness/selftest.hpp"

namespace {

using wbc::math::Exp;
using wbc::math::Log;
using Matrix3f = wbc::math::Matrix3<float>;
using Vector3f = wbc::math::Vector3<float>;

void QuarterTurnAboutZMapsXOntoY() {
  const Matrix3f R = Exp(Vector3f(0.0f, 0.0f, 1.5707963f));
  const Vector3f y = R * Vector3f::UnitX();
  WBC_SELFTEST_NEAR(y.x(), 0.0f, 1e-6f);
  WBC_SELFTEST_NEAR(y.y(), 1.0f, 1e-6f);
  WBC_SELFTEST_NEAR(y.z(), 0.0f, 1e-6f);
}

void LogInvertsExp() {
  const Vector3f samples[] = {
      {0.0f, 0.0f, 0.0f}, {1e-4f, -2e-4f, 3e-4f}, {0.3f, -0.2f, 0.9f},
      {-1.5f, 0.7f, 0.4f}, {2.0f, 1.0f, -1.5f},
  };
  for (const Vector3f& w : samples) {
    const Vector3f back = Log(Exp(w));
    WBC_SELFTEST_NEAR((back - w).norm(), 0.0f, 2e-5f);
  }
}

void ExpIsOrthonormal() {
  const Matrix3f R = Exp(Vector3f(0.8f, -2.1f, 1.3f));
  WBC_SELFTEST_NEAR((R * R.transpose() - Matrix3f::Identity()).norm(), 0.0f, 1e-5f);
  WBC_SELFTEST_NEAR(R.determinant(), 1.0f, 1e-5f);
}

void HalfTurnAxisIsRecovered() {
  const Vector3f axis = Vector3f(1.0f, 2.0f, -2.0f).normalized();
  const Vector3f w = 3.0f * axis;  // 0.14 rad short of a half turn
  WBC_SELFTEST_NEAR((Log(Exp(w)) - w).norm(), 0.0f, 1e-4f);
}

}  // namespace

int main() {
  wbc::selftest::Begin("control_math_so3");
  QuarterTurnAboutZMapsXOntoY();
  LogInvertsExp();
  ExpIsOrthonormal();
  HalfTurnAxisIsRecovered();
  return wbc::selftest::End();
}
