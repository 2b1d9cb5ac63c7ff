#include "control/math/so3.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace wbc::math {
namespace {

template <typename Scalar>
class So3Test : public ::testing::Test {
 protected:
  // Tolerances scale with the scalar's precision: 1e-12 for double, ~1e-5 for float.
  static Scalar Tol() { return Scalar(200) * Eigen::NumTraits<Scalar>::epsilon(); }

  Vector3<Scalar> RandomRotationVector(Scalar max_angle) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> angle(0.0, static_cast<double>(max_angle));
    Eigen::Vector3d axis(unit(rng_), unit(rng_), unit(rng_));
    axis.normalize();
    return (angle(rng_) * axis).template cast<Scalar>();
  }

  std::mt19937 rng_{20261214};
};

using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(So3Test, Scalars);

TYPED_TEST(So3Test, ExpMatchesEigenAngleAxis) {
  using S = TypeParam;
  for (int i = 0; i < 1000; ++i) {
    const Vector3<S> w = this->RandomRotationVector(S(3.14));
    const Matrix3<S> expected = Eigen::AngleAxis<S>(w.norm(), w.normalized()).toRotationMatrix();
    EXPECT_TRUE(Exp(w).isApprox(expected, this->Tol())) << w.transpose();
  }
}

TYPED_TEST(So3Test, ExpIsARotation) {
  using S = TypeParam;
  for (int i = 0; i < 1000; ++i) {
    const Matrix3<S> R = Exp(this->RandomRotationVector(S(10)));
    EXPECT_TRUE((R * R.transpose()).isIdentity(this->Tol()));
    EXPECT_NEAR(R.determinant(), S(1), this->Tol());
  }
}

TYPED_TEST(So3Test, LogInvertsExpOverTheWholeBall) {
  using S = TypeParam;
  for (int i = 0; i < 2000; ++i) {
    // Angles up to just below pi, where Log is single-valued.
    const Vector3<S> w = this->RandomRotationVector(S(3.1415));
    EXPECT_LT((Log(Exp(w)) - w).norm(), S(20) * this->Tol()) << w.transpose();
  }
}

TYPED_TEST(So3Test, LogIsExactNearIdentity) {
  using S = TypeParam;
  for (S angle : {S(0), S(1e-7), S(1e-5), S(1e-3), S(2e-2)}) {
    const Vector3<S> w = angle * Vector3<S>(S(0.6), S(-0.8), S(0)).normalized();
    const Vector3<S> back = Log(Exp(w));
    EXPECT_LE((back - w).norm(), this->Tol() * std::max(angle, S(1e-30))) << angle;
  }
}

TYPED_TEST(So3Test, LogRecoversAxisAtAndNearHalfTurn) {
  using S = TypeParam;
  const S pi = S(M_PI);
  const Vector3<S> axis = Vector3<S>(S(1), S(2), S(-2)).normalized();
  for (S delta : {S(0), S(1e-6), S(1e-3), S(0.1)}) {
    const Vector3<S> w = (pi - delta) * axis;
    const Vector3<S> back = Log(Exp(w));
    if (delta == S(0)) {
      // At exactly pi, +axis and -axis are the same rotation.
      EXPECT_TRUE(Exp(back).isApprox(Exp(w), S(10) * this->Tol()));
      EXPECT_NEAR(back.norm(), pi, S(10) * this->Tol());
    } else {
      // float resolves the axis only to ~sqrt(eps) when the skew part is tiny.
      const S tol = std::is_same_v<S, float> ? S(2e-3) : S(1e-7);
      EXPECT_LT((back - w).norm(), tol) << delta;
    }
  }
}

TYPED_TEST(So3Test, SkewIsTheCrossProduct) {
  using S = TypeParam;
  const Vector3<S> a(S(0.3), S(-1.2), S(2.0));
  const Vector3<S> b(S(-0.7), S(0.4), S(1.1));
  EXPECT_TRUE((Skew(a) * b).isApprox(a.cross(b), this->Tol()));
  EXPECT_TRUE((Skew(a) + Skew(a).transpose()).isZero(this->Tol()));
}

TYPED_TEST(So3Test, OrientationErrorRotatesMeasuredOntoDesired) {
  using S = TypeParam;
  for (int i = 0; i < 200; ++i) {
    const Matrix3<S> R_WB = Exp(this->RandomRotationVector(S(3)));
    const Matrix3<S> R_WD = Exp(this->RandomRotationVector(S(3)));
    const Vector3<S> e = OrientationError(R_WD, R_WB);
    EXPECT_TRUE((Exp(e) * R_WB).isApprox(R_WD, S(50) * this->Tol()));
  }
}

}  // namespace
}  // namespace wbc::math
