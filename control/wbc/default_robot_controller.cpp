#include "control/wbc/default_robot_controller.hpp"

namespace wbc::whole_body {

template class WholeBodyController<robots::default_robot::Model, 2>;

}  // namespace wbc::whole_body
