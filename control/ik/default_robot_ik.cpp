#include "control/ik/default_robot_ik.hpp"

namespace wbc::ik {
template class VelocityIk<wbc::robots::default_robot::Model>;
}  // namespace wbc::ik
