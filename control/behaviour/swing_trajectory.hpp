#pragma once
// The swing-foot trajectory of the step behaviour (Hopkins et al. 2015,
// IV-A.3 and IV-B): piecewise fifth-order minimum-jerk polynomials.
//
//  * horizontal position and orientation: rest-to-rest quintics from the
//    lift-off pose to the foothold over the swing duration T;
//  * height: a quintic up to the apex (swing_apex above the higher of the
//    two ends) at T/2, with zero velocity and acceleration there, and one
//    down to the foothold height at T arriving with the touchdown speed and
//    zero acceleration;
//  * after T (a late heel strike: the ground is lower than planned), the
//    foot keeps descending at the touchdown speed, C1-continuous, for at most
//    max_extension below the foothold, then holds there.
#include <Eigen/Core>

#include "control/behaviour/footstep_plan.hpp"
#include "control/behaviour/min_jerk.hpp"

namespace wbc::behaviour {

struct SwingState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero(), v_W = Eigen::Vector3d::Zero(), a_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_W = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero(), w_dot_W = Eigen::Vector3d::Zero();
};

struct SwingParameters {
  double duration_s = 1.0;
  double apex_m = 0.05;
  double touchdown_speed_mps = 0.05;
  double max_extension_m = 0.05;
};

class SwingTrajectory {
 public:
  /// False (unchanged) for bad input.
  bool Configure(const SolePose& lift_off, const SolePose& foothold, const SwingParameters& parameters);
  SwingState Evaluate(double t) const;
  double Duration() const { return params_.duration_s; }

 private:
  SwingParameters params_{};
  Quintic x_, y_, up_, down_;
  MinJerkOrientation orientation_;
  double foothold_z_ = 0.0;
};

}  // namespace wbc::behaviour
