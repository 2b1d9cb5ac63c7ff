#pragma once
// Footholds on unmodelled terrain: the ground under the last touchdown,
// estimated from the measured sole pose, carried to the planned footholds
// that are still ahead.
//
// A footstep plan made for flat ground puts every foothold at the start's
// height with a level sole. When a swing foot lands, its measured sole pose
// (forward kinematics of the estimated base and the joints) is the best
// estimate of the ground there: the sole rests on it. The local ground is
// taken as the plane through the landed sole's origin with the sole's
// normal; a planned foothold ahead keeps its horizontal position and yaw, and
// gets the height of that plane under it and a sole tilted into the plane
// (what a blind humanoid does: Hopkins et al. 2015 walk THOR over unmodelled
// terrain by replanning from the measured footholds). The deadbands keep
// flat ground untouched (the kinematics carry millimetres of noise); the
// bounds keep one bad landing from sending the next foot into the air.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/behaviour/footstep_plan.hpp"

namespace wbc::behaviour {

struct TerrainFootholdConfig {
  bool enabled = true;
  // The tilt deadband is above what a flat-ground walk measures under its
  // stance soles at lift-off (a sole rocking on its edge in fast walking:
  // 0.3 m strides at 1.5 s/step fell with 3 mm / 1.1 deg, a small tilt
  // extrapolated over two strides). The height deadband is not: on flat
  // ground the loaded stance sole sits 1-1.5 mm above the plan's height in
  // the estimator's world (contact and spring deflection), and a swing
  // aimed at the plan's height met the ground that far above its end,
  // still descending at 0.06-0.1 m/s: a 200-300 N impact at each heel
  // strike. Aimed at the stance sole's height it lands slower (session 13:
  // CoP tracking max 240.7 -> 188.4 mm at 1.0 s/step, 93.7 -> 75.2 mm in
  // THOR's gait; 5 mm before, 0 let the unmodelled step fall).
  double height_deadband_m = 0.001;  // a foothold moves only by more than this
  double tilt_deadband_rad = 0.035;  // a stance sole tilted less than this (2 deg) reads as level ground
  double max_tilt_rad = 0.2;         // the plane's tilt is clamped to this (11.5 deg)
  double max_height_change_m = 0.1;  // a foothold moves by at most this from its planned height
  // A stance sole whose normal turned by more than this between its landing
  // settling (its contact ramp full) and its lift-off rocks on an edge under
  // it: its tilt is the edge's, not the ground's (walking_controller.cpp).
  double rock_tilt_rad = 0.035;
};

/// The ground plane under a landed sole.
struct GroundPlane {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();   // a point on it (the landed sole's origin)
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  // unit normal, n_z > 0
};

/// The plane through the measured sole with its normal (level within the
/// tilt deadband, clamped to max_tilt_rad). False for a non-finite pose.
bool GroundUnderSole(const SolePose& landed_W, const TerrainFootholdConfig& config, GroundPlane& ground);

/// The planned foothold moved onto the ground plane: its height the plane's
/// under its horizontal position (unchanged within the height deadband,
/// bounded by max_height_change_m), its sole tilted into the plane with the
/// planned yaw. `planned` is the flat-ground plan's foothold.
SolePose FootholdOnGround(const SolePose& planned, const GroundPlane& ground, const TerrainFootholdConfig& config);

}  // namespace wbc::behaviour
