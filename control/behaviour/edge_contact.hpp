#pragma once
// A landing sole that touched down on its toe or heel edge: its swing ended
// a little pitched (at THOR's gait the default robot's soles land 0.02 rad
// toe down), so for the first 30-60 ms only that edge carries it. The QP's
// flat contact (J q̈ + J̇v = 0, the CoP anywhere in the sole's box) is then
// wrong twice: it commands a CoP the sole cannot have (on the other edge,
// which is in the air) and plans no rotation, so the sole slaps down onto
// its other edge with a force the QP never commanded. Until the other edge
// is down, the contact is a line contact at the touching edge
// (pivot_line.hpp): the CoP on the edge, the rotation about it driven flat
// by a critically damped spring, α = -k (θ - θ*) - d ω, where θ is the
// sole's pitch against the orientation its swing was landing it at and θ*
// lies a little past flat, so that the other edge arrives at a small speed.
//
// Once per landing, within landing_window_s of the swing's end: a sole that
// rocks onto an edge later (a trailing foot rolling onto its toe) is the
// toe-off's business (toe_off.hpp), and a spring to flat on it fought the
// gait (measured: walk_fast_1s fell).
//
// Plain arithmetic, no heap; one instance per sole.
#include <Eigen/Core>
#include <cmath>

#include "control/behaviour/partial_foothold.hpp"
#include "control/behaviour/toe_off.hpp"

namespace wbc::behaviour {

struct EdgeContactConfig {
  bool enabled = false;
  double edge_band_m = 0.01;         // a measured CoP this close to the toe/heel edge is on it
  double min_force_N = 20.0;         // below it the sole's CoP is not looked at (and a pivot ends)
  double tilt_rad = 0.002;           // the pitch against the landing orientation that makes it a pivot
  double stiffness_per_s2 = 400.0;   // k of the spring to flat
  double damping_per_s = 40.0;       // d (k = d^2 / 4: critically damped)
  double overshoot_rad = 0.002;      // θ*: the spring's rest this far past flat
  double landing_window_s = 0.15;    // a pivot lasts at most this long after the swing's end
  // Meanwhile the other sole, flat, keeps its CoP this far off its toe and
  // heel edges (the whole-body pipeline narrows its CoP box); 0: off.
  double other_sole_margin_m = 0.04;
};

/// What a landing sole's contact is this tick.
struct EdgeContactOutput {
  bool pivot = false;
  double edge_x_S = 0.0;               // the edge: the line x = edge_x_S of the sole frame
  double pitch_rad = 0.0;              // θ (toe down > 0)
  double rotation_acceleration = 0.0;  // the spring's -k (θ - θ*), rad/s² about the line (its damping is the line's own)
};

class SoleEdgeContact {
 public:
  /// The sole swings: R_W_landing is the orientation its swing lands it at
  /// (the swing reference's), a landing follows.
  void Swing(const Eigen::Matrix3d& R_W_landing) {
    if (R_W_landing.allFinite()) R_W_landing_ = R_W_landing;
    edge_ = 0;
    since_landing_s_ = 0.0;
    landing_open_ = true;
  }
  /// The sole's contact is someone else's (a toe-off): no pivot, and none
  /// for the rest of this stance.
  void Yield() {
    edge_ = 0;
    landing_open_ = false;
  }

  /// A sole on the ground: its measured CoP (sole frame; NaN unloaded),
  /// normal force and orientation; sole_S the corners' rectangle.
  EdgeContactOutput Update(const Eigen::Vector2d& cop_S, double force_N, const Eigen::Matrix3d& R_WS,
                           const CopBox& sole_S, const EdgeContactConfig& c, double dt_s) {
    EdgeContactOutput out;
    if (!c.enabled || !landing_open_ || !R_WS.allFinite() || !std::isfinite(dt_s)) {
      Yield();
      return out;
    }
    since_landing_s_ += dt_s;
    const bool loaded = std::isfinite(force_N) && force_N > c.min_force_N && cop_S.allFinite();
    const bool on_toe = loaded && cop_S.x() >= sole_S.x_max - c.edge_band_m;
    const bool on_heel = loaded && cop_S.x() <= sole_S.x_min + c.edge_band_m;
    // The toe-off's pitch: the rotation about the sole's y axis, toe down (heel up) > 0.
    const double theta = ToePitch(R_W_landing_, R_WS);
    if (since_landing_s_ > c.landing_window_s) {  // the landing is over, pivot or not
      Yield();
      return out;
    }
    if (edge_ == 0) {
      if (on_toe && theta > c.tilt_rad) edge_ = 1;
      if (on_heel && theta < -c.tilt_rad) edge_ = -1;
      if (edge_ == 0) return out;
    } else {
      // The other edge is down (the CoP left this one), the sole turned past
      // the spring's rest, or it lifted: a flat contact, for this stance.
      const bool still = edge_ > 0 ? on_toe && theta > -c.overshoot_rad : on_heel && theta < c.overshoot_rad;
      if (!still) {
        Yield();
        return out;
      }
    }
    const double rest = edge_ > 0 ? -c.overshoot_rad : c.overshoot_rad;
    out.pivot = true;
    out.edge_x_S = edge_ > 0 ? sole_S.x_max : sole_S.x_min;
    out.pitch_rad = theta;
    out.rotation_acceleration = -c.stiffness_per_s2 * (theta - rest);
    return out;
  }

  bool Pivoting() const { return edge_ != 0; }

 private:
  Eigen::Matrix3d R_W_landing_ = Eigen::Matrix3d::Identity();
  double since_landing_s_ = 0.0;
  int edge_ = 0;               // +1 toe, -1 heel, 0 flat
  bool landing_open_ = false;  // a swing ended and no pivot has ended since
};

}  // namespace wbc::behaviour
