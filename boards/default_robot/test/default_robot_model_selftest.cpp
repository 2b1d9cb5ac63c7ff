// The default robot's generated model in float on the Cortex-M4: forward
// kinematics of the left sole and gravity torques of the left leg against
// the generic model's values computed on the host (expected_leg_values.hpp).
#include "boards/default_robot/generated/default_robot_model.hpp"
#include "boards/default_robot/test/expected_leg_values.hpp"
#include "codegen/fixed/forward_kinematics.hpp"
#include "codegen/fixed/rnea.hpp"
#include "tests/harness/selftest.hpp"

namespace {

using Model = wbc::robots::default_robot::Model;
namespace expected = wbc::robots::default_robot::expected;

// Static: the workspace is kilobytes, too big for a small stack.
wbc::model::Data<Model, float> g_data;

void LeftLegMatchesHost() {
  for (const expected::LegCase& c : expected::kLegCases) {
    wbc::model::ConfigVector<Model, float> q = wbc::model::ConfigVector<Model, float>::Zero();
    q(2) = 1.0f;
    q(6) = 1.0f;
    for (int k = 0; k < 6; ++k) q(7 + expected::kLegJoints[k]) = static_cast<float>(c.q_leg[k]);
    wbc::model::ForwardKinematics(g_data, q);
    Eigen::Matrix3f R;
    Eigen::Vector3f p;
    wbc::model::FramePose(g_data, expected::kSoleFrame, R, p);
    for (int i = 0; i < 3; ++i) WBC_SELFTEST_NEAR(p(i), c.p_W_sole[i], 1e-5f);
    for (int i = 0; i < 9; ++i) WBC_SELFTEST_NEAR(R(i / 3, i % 3), c.R_W_sole[i], 1e-5f);
    wbc::model::TangentVector<Model, float> g;
    wbc::model::GravityTorques(g_data, q, g);
    for (int k = 0; k < 6; ++k) WBC_SELFTEST_NEAR(g(6 + expected::kLegJoints[k]), c.gravity_leg[k], 2e-3f);
  }
}

}  // namespace

int main() {
  wbc::selftest::Begin("default_robot_model");
  LeftLegMatchesHost();
  return wbc::selftest::End();
}
