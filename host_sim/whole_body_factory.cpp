#include "host_sim/whole_body_factory.hpp"

#include <stdexcept>

#include "firmware/central/whole_body/whole_body_setup_yaml.hpp"

namespace wbc::sim {

void UseWholeBodyController(SimulationOptions& options, const std::string& controller_yaml) {
  using Controller = central::WholeBodyRobotController<DefaultModel>;
  central::WholeBodyRobotSetup<DefaultModel> setup;
  std::string error;
  if (!central::LoadWholeBodySetup(controller_yaml, setup, error)) throw std::runtime_error(error);
  options.controller_name = "WholeBodyRobotController (whole-body QP, " + controller_yaml + ")";
  options.controller_factory = [setup](const ControllerContext& context) mutable {
    setup.posture_rad = context.standing_posture;
    setup.use_input_base = context.cheater;
    auto c = std::make_unique<Controller>(setup, context.can_index);
    if (!c->ConfigOk()) throw std::runtime_error(std::string("whole-body controller: ") + c->ConfigError());
    return std::unique_ptr<central::RobotController>(std::move(c));
  };
  // The hooks below get the controller the factory built: the cast is to its own type.
  options.controller_keyframe = [](central::RobotController& c,
                                   const std::array<double, DefaultModel::kNumJoints>& posture, double support_left) {
    auto& wbc = static_cast<Controller&>(c);
    wbc.SetPosture(posture);
    wbc.SetSupportFractionLeft(support_left);
  };
  options.controller_statistics = [](central::RobotController& c, std::vector<std::pair<std::string, double>>& out) {
    const central::WholeBodyRobotStatistics& s = static_cast<Controller&>(c).Statistics();
    out.push_back({"ticks", static_cast<double>(s.ticks)});
    out.push_back({"waiting_ticks", static_cast<double>(s.waiting_ticks)});
    out.push_back({"qp_failures", static_cast<double>(s.qp_failures)});
    out.push_back({"iterations_max", static_cast<double>(s.max_iterations)});
    const uint64_t solved = s.ticks - s.waiting_ticks;
    out.push_back({"iterations_mean",
                   solved > 0 ? static_cast<double>(s.total_iterations) / static_cast<double>(solved) : 0.0});
    out.push_back({"faulted_joint_ticks", static_cast<double>(s.faulted_joint_ticks)});
    out.push_back({"estimator_rejections", static_cast<double>(s.estimator_rejections)});
  };
}

}  // namespace wbc::sim
