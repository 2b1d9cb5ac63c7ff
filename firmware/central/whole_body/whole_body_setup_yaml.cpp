#include "firmware/central/whole_body/whole_body_setup_yaml.hpp"

#include "control/output/joint_output_yaml.hpp"
#include "control/wbc/controller_config_yaml.hpp"

namespace wbc::central {

bool LoadWholeBodySetup(const std::string& controller_yaml,
                        WholeBodyRobotSetup<robots::default_robot::Model>& setup, std::string& error) {
  using Model = robots::default_robot::Model;
  if (!whole_body::LoadControllerConfig(controller_yaml, whole_body::ModelNamesOf<Model>(), setup.controller,
                                        error)) {
    return false;
  }
  if (!output::LoadJointOutputTable<Model>(controller_yaml, setup.joint_output, error, "joint_output")) {
    error = controller_yaml + ": " + error;
    return false;
  }
  setup.estimator.dt = setup.controller.dt;
  for (int f = 0; f < Model::kNumFrames; ++f) {
    if (std::string(Model::kFrames[static_cast<std::size_t>(f)].name) == "imu") setup.estimator.imu_frame = f;
  }
  return true;
}

}  // namespace wbc::central
