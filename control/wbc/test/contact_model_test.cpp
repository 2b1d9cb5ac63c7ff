// The surface contact's constraint rows (contact_model.hpp) against forces at
// the corners of its CoP box: every wrench the four corners' friction
// pyramids can make passes them, and the yaw moment is bounded where a
// rectangle's contact wrench cone (Caron, Pham, Nakamura 2015) bounds it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "control/wbc/contact_model.hpp"

namespace wbc::whole_body {
namespace {

using Wrench = Eigen::Matrix<double, 6, 1>;  // [fx fy fz mx my mz], sole axes, at the sole origin

// A sole whose box is not centred on the sole origin and not square, so the
// rows' shift to the box centre is exercised.
ContactConfig OffCentreSole(double cop_margin = 0.0) {
  ContactConfig c;
  c.model = ContactModel::kSurface;
  c.num_corners = 4;
  c.corners = {{{0.16, 0.07, 0.0}, {0.16, -0.05, 0.0}, {-0.08, -0.05, 0.0}, {-0.08, 0.07, 0.0}}};
  c.friction = 0.7;
  c.cop_margin = cop_margin;
  return c;
}

struct Rows {
  Eigen::MatrixXd C;
  Eigen::VectorXd lower, upper;
  int n = 0;
};

Rows SurfaceRows(const ContactConfig& c) {
  Rows r;
  r.C = Eigen::MatrixXd::Zero(ContactNumRows(c), 6);
  r.lower = Eigen::VectorXd::Zero(ContactNumRows(c));
  r.upper = r.lower;
  Eigen::VectorXd xl(6), xu(6);
  r.n = WriteContactConstraints(c, 0.0, 1e4, 0, 0, r.C, r.lower, r.upper, xl, xu);
  return r;
}

// The largest violation of the rows by w (<= 0: w passes all).
double Violation(const Rows& r, const Wrench& w) {
  const Eigen::VectorXd a = r.C.topRows(r.n) * w;
  double v = -1e300;
  for (int i = 0; i < r.n; ++i) v = std::max({v, r.lower(i) - a(i), a(i) - r.upper(i)});
  return v;
}

// Σ over the box corners of [f_i; p_i × f_i].
Wrench CornerWrench(const SoleRectangle& b, const std::array<Eigen::Vector3d, 4>& f) {
  const std::array<Eigen::Vector3d, 4> p = {Eigen::Vector3d(b.x_max, b.y_max, 0), Eigen::Vector3d(b.x_max, b.y_min, 0),
                                            Eigen::Vector3d(b.x_min, b.y_min, 0), Eigen::Vector3d(b.x_min, b.y_max, 0)};
  Wrench w = Wrench::Zero();
  for (int i = 0; i < 4; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    w.head<3>() += f[iu];
    w.tail<3>() += p[iu].cross(f[iu]);
  }
  return w;
}

TEST(wbc_contact_model, SurfaceRowsPassEveryWrenchOfTheCornersFrictionPyramids) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double margin : {0.0, 0.02}) {
    const ContactConfig c = OffCentreSole(margin);
    const Rows rows = SurfaceRows(c);
    ASSERT_EQ(rows.n, 16);
    const SoleRectangle box = CopRectangleOf(c);
    for (int trial = 0; trial < 2000; ++trial) {
      std::array<Eigen::Vector3d, 4> f;
      for (auto& fi : f) {
        const double fn = 400.0 * u(rng);
        // Inside the pyramid, often on its edges (the cone's extreme rays).
        const double sx = trial % 3 == 0 ? (u(rng) < 0.5 ? -1.0 : 1.0) : 2.0 * u(rng) - 1.0;
        const double sy = trial % 3 == 0 ? (u(rng) < 0.5 ? -1.0 : 1.0) : 2.0 * u(rng) - 1.0;
        fi = Eigen::Vector3d(sx * c.friction * fn, sy * c.friction * fn, fn);
      }
      EXPECT_LE(Violation(rows, CornerWrench(box, f)), 1e-9) << "margin " << margin << " trial " << trial;
    }
  }
}

// The bounds, at the box centre τ_c: |τz| <= μ(X+Y) fz with no tangential
// force (four corner forces turning the same way reach it), less X|fy| with a
// lateral one, and 0 with the CoP on a corner (one loaded point, no
// tangential force). Without the yaw rows every wrench below passes.
TEST(wbc_contact_model, SurfaceRowsBoundTheYawMomentAsTheRectanglesWrenchCone) {
  for (const double margin : {0.0, 0.02}) {
    const ContactConfig c = OffCentreSole(margin);
    const Rows rows = SurfaceRows(c);
    const SoleRectangle b = CopRectangleOf(c);
    const double X = 0.5 * (b.x_max - b.x_min), Y = 0.5 * (b.y_max - b.y_min), mu = c.friction, fz = 300.0;
    const Eigen::Vector3d centre(0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max), 0.0);
    // A wrench given at the box centre, moved to the sole origin.
    auto at_origin = [&](const Eigen::Vector3d& f, const Eigen::Vector3d& tau_c) {
      Wrench w;
      w << f, tau_c + centre.cross(f);
      return w;
    };
    const double tau_max = mu * (X + Y) * fz;
    for (const double sign : {1.0, -1.0}) {
      EXPECT_LE(Violation(rows, at_origin({0, 0, fz}, {0, 0, sign * 0.999 * tau_max})), 0.0) << margin;
      EXPECT_GT(Violation(rows, at_origin({0, 0, fz}, {0, 0, sign * 1.01 * tau_max})), 0.0) << margin;
      const double fy = 0.5 * mu * fz;
      const double lateral_max = tau_max - X * fy;
      EXPECT_LE(Violation(rows, at_origin({0, fy, fz}, {0, 0, sign * 0.999 * lateral_max})), 0.0) << margin;
      EXPECT_GT(Violation(rows, at_origin({0, fy, fz}, {0, 0, sign * 1.01 * lateral_max})), 0.0) << margin;
      // CoP on the (x_max, y_max) corner: τx = Y fz, τy = -X fz.
      EXPECT_LE(Violation(rows, at_origin({0, 0, fz}, {Y * fz, -X * fz, 0.0})), 1e-9) << margin;
      EXPECT_GT(Violation(rows, at_origin({0, 0, fz}, {Y * fz, -X * fz, sign * 0.5})), 0.0) << margin;
    }
    // The extreme at the centre is reached by four equal corner forces of
    // tangential |μ fn| per axis turning about the centre: the bound is tight.
    const double fn = fz / 4.0;
    const std::array<Eigen::Vector3d, 4> turning = {
        Eigen::Vector3d(-mu * fn, mu * fn, fn), Eigen::Vector3d(mu * fn, mu * fn, fn),
        Eigen::Vector3d(mu * fn, -mu * fn, fn), Eigen::Vector3d(-mu * fn, -mu * fn, fn)};
    const Wrench w = CornerWrench(b, turning);
    EXPECT_NEAR(w(5) - (centre.cross(w.head<3>()))(2), tau_max, 1e-9);
    EXPECT_LE(Violation(rows, w), 1e-9);
  }
}

}  // namespace
}  // namespace wbc::whole_body
