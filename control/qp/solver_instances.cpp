#include "control/qp/solver_instances.hpp"

namespace wbc::qp {

template class Workspace<DynamicCapacity<double>>;
template class Workspace<WbcSizedCapacity>;

}  // namespace wbc::qp
