#pragma once
// The solver instantiations the host tools and tests share, compiled once in
// solver_instances.cpp (target wbc::control_qp_instances): the run-time sized
// problem of wbc-qp and the property tests, and the fixed capacity of the
// solver's allocation test and benchmark (a WBC-sized problem). Including
// this header instead of dual_active_set.hpp keeps each user from compiling
// the solver again (~10 s of compiler time each).
#include "control/qp/dual_active_set.hpp"

namespace wbc::qp {

using WbcSizedCapacity = Capacity<double, 110, 70, 150>;

extern template class Workspace<DynamicCapacity<double>>;
extern template class Workspace<WbcSizedCapacity>;

}  // namespace wbc::qp
