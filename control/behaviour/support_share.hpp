#pragma once
// The share of the weight the left foot carries under a CoM reference that
// is moved off its balance point (teleoperation's CoM offset, a scenario's).
//
// The stand keeps the CoM over the point that divides the soles in the ratio
// of the weight split (Feng III-A.3). When the CoM is then offset sideways,
// a split held at its old value asks each sole for a CoP beyond its edge:
// at 50 % and a 7 cm offset between soles 0.2 m apart, every sole's CoP
// would have to sit 7 cm off its centre, past the 6 cm half-width, and the
// soles roll onto their edges. The share follows the offset's component
// along the line between the soles instead, so that the statics the split
// asks for are the statics of the CoM where it is asked to be.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace wbc::behaviour {

/// share_left: the split without the offset (0..1). p_W_left, p_W_right: the
/// soles; only their horizontal positions count. com_offset_W: the CoM's
/// horizontal offset from the balance point. Returns the split in [0, 1];
/// share_left itself for a zero offset or soles on top of each other.
inline double SupportShareLeft(double share_left, const Eigen::Vector3d& p_W_left, const Eigen::Vector3d& p_W_right,
                               const Eigen::Vector2d& com_offset_W) {
  const Eigen::Vector2d d = p_W_left.head<2>() - p_W_right.head<2>();
  const double d2 = d.squaredNorm();
  if (!(d2 > 1e-6) || !com_offset_W.allFinite()) return std::clamp(share_left, 0.0, 1.0);
  return std::clamp(share_left + com_offset_W.dot(d) / d2, 0.0, 1.0);
}

}  // namespace wbc::behaviour
