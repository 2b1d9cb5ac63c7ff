#include "control/estimation/default_robot_estimator.hpp"

namespace wbc::estimation {
template class FloatingBaseEstimator<wbc::robots::default_robot::Model>;
}  // namespace wbc::estimation
