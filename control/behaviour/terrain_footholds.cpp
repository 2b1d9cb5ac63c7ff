#include "control/behaviour/terrain_footholds.hpp"

#include <algorithm>
#include <cmath>

namespace wbc::behaviour {

bool GroundUnderSole(const SolePose& landed_W, const TerrainFootholdConfig& config, GroundPlane& ground) {
  if (!landed_W.p_W.allFinite() || !landed_W.q_W.coeffs().allFinite() || landed_W.q_W.norm() < 1e-6) return false;
  Eigen::Vector3d n = landed_W.q_W.normalized() * Eigen::Vector3d::UnitZ();
  if (!(n.z() > 0.0)) return false;  // a sole upside down is no ground estimate
  const double tilt = std::acos(std::clamp(n.z(), -1.0, 1.0));
  if (tilt < config.tilt_deadband_rad) {
    n = Eigen::Vector3d::UnitZ();
  } else if (tilt > config.max_tilt_rad) {
    // Same downhill direction, tilt clamped.
    const Eigen::Vector2d dir = n.head<2>().normalized();
    n << std::sin(config.max_tilt_rad) * dir, std::cos(config.max_tilt_rad);
  }
  ground.p_W = landed_W.p_W;
  ground.n_W = n;
  return true;
}

SolePose FootholdOnGround(const SolePose& planned, const GroundPlane& ground, const TerrainFootholdConfig& config) {
  SolePose out = planned;
  out.q_W.normalize();  // a plan's quaternion is unit to CheckPlan's tolerance, a foothold to 1e-6
  const Eigen::Vector3d& n = ground.n_W;
  // The plane's height under the foothold: n . (p - p0) = 0 solved for z.
  const Eigen::Vector2d d = planned.p_W.head<2>() - ground.p_W.head<2>();
  const double z_ground = ground.p_W.z() - (n.x() * d.x() + n.y() * d.y()) / n.z();
  const double dz = std::clamp(z_ground - planned.p_W.z(), -config.max_height_change_m, config.max_height_change_m);
  if (std::abs(dz) > config.height_deadband_m) out.p_W.z() = planned.p_W.z() + dz;
  // Tilt: the planned yaw, then the smallest rotation taking e_z to n.
  if (n.z() < 1.0) {
    const double yaw = Yaw(planned.q_W);
    const Eigen::Quaterniond q_tilt = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n);
    out.q_W = (q_tilt * Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))).normalized();
  }
  return out;
}

}  // namespace wbc::behaviour
