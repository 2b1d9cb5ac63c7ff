#pragma once
// ZMP retargeting correction (Penco et al. 2018 III-D, in Ivaldi 2019's
// slides): a QP "pre-processor" that adjusts the commanded CoM in real time
// so that, on the linear inverted pendulum (LIPM)
//   p_com'' = g / h (p_com - p_zmp),                                   (12)
// the ZMP stays inside the support polygon:
//   min_{p_zmp} |v_des - v|^2
//   s.t. v = v_{t-1} + T g / h_{t-1} (p_com - p_zmp),  lb_SP <= p_zmp <= ub_SP   (13)
// then p_com <- p_com + T v. The support polygon is the convex hull of the
// contact points (any convex polygon, not just a box: one row per edge).
//
// Two additions to (13), both documented in docs/teleoperation.md:
//  * v_des = (p_des - p_des,prev) / T + (p_des - p_com) / tracking_time_s:
//    the velocity of the retargeted CoM plus a return to it, so that the
//    corrected CoM does not drift from the operator's once the constraint
//    lets go (tracking velocities alone integrates the clipped part away);
//  * the LIPM's capture point xi = p_com + v / omega after the step is kept
//    inside the polygon too: a ZMP inside the polygon is not enough to stop
//    a CoM that already moves out fast, and the pendulum would diverge; with
//    xi inside, ZMP = xi is always a way back. Should the state ever have
//    its capture point outside (a new polygon, a reset), the commanded
//    state is projected back (the velocity set so xi is on the polygon's
//    nearest point inside the margin, the CoM clamped inside): it is a
//    reference, not a body, so it may be moved.
// The polygon is shrunk by margin_m. h is the robot's measured CoM height
// when given (the slides update it every step), else the configured one.
//
// Fixed-size QP (control/qp, 2 variables, up to 16 rows); no heap.
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "control/qp/dual_active_set.hpp"

namespace wbc::teleop {

inline constexpr int kMaxPolygonPoints = 8;

/// A convex polygon as vertices (counter-clockwise) and edge half-planes n' p <= d.
struct SupportPolygon {
  std::array<Eigen::Vector2d, kMaxPolygonPoints> vertex{};
  std::array<Eigen::Vector2d, kMaxPolygonPoints> normal{};
  std::array<double, kMaxPolygonPoints> offset{};
  int count = 0;
  /// Signed distance inside (positive) of p from the nearest edge.
  double Depth(const Eigen::Vector2d& p) const;
  bool Contains(const Eigen::Vector2d& p, double margin = 0.0) const { return count >= 3 && Depth(p) >= margin; }
};

/// Convex hull of up to kMaxPolygonPoints points; false when fewer than 3
/// are not collinear or any is non-finite.
bool BuildSupportPolygon(const Eigen::Vector2d* points, int num_points, SupportPolygon& polygon);

struct ZmpCorrectionConfig {
  double gravity_mps2 = 9.81;
  double com_height_m = 0.8;      ///< used while no measured height is given
  double margin_m = 0.02;          ///< the ZMP stays this far inside the polygon
  /// The capture point (so, at rest, the CoM) stays this far inside: more
  /// than margin_m, so the ZMP can still get ahead of a CoM at its limit and
  /// bring it back (with equal margins the pendulum is stuck there).
  double com_margin_m = 0.05;
  double tracking_time_s = 0.15;
  double max_com_speed_mps = 0.5; ///< |v_des| bound
  /// Low-pass time constant of the retargeted CoM's velocity: the stream is
  /// sampled (100 Hz) and held, so raw per-tick differences are spikes.
  double velocity_filter_s = 0.04;
  bool capture_point_constraint = true;
};

struct ZmpCorrectionOutput {
  Eigen::Vector2d p_com = Eigen::Vector2d::Zero();  ///< the corrected commanded CoM ground projection
  Eigen::Vector2d v_com = Eigen::Vector2d::Zero();
  Eigen::Vector2d p_zmp = Eigen::Vector2d::Zero();  ///< the LIPM ZMP the QP chose
  /// The ZMP the uncorrected desired CoM would need (finite differences): shows what (13) prevents.
  Eigen::Vector2d p_zmp_desired = Eigen::Vector2d::Zero();
  bool active = false;            ///< a constraint is active: the command differs from the retargeted one
  bool capture_point_dropped = false;  ///< infeasible with it: solved without
};

struct ZmpCorrectionStatistics {
  uint64_t updates = 0;
  uint64_t active = 0;
  uint64_t capture_point_dropped = 0;  ///< infeasible: the commanded state was projected back
  uint64_t qp_failures = 0;           ///< the CoM was held (v = 0) instead
  uint64_t desired_zmp_outside = 0;   ///< ticks the uncorrected ZMP was outside the polygon
  double max_correction_m = 0.0;      ///< |p_com - p_des|
};

class ZmpCorrection {
 public:
  void Configure(const ZmpCorrectionConfig& config) { config_ = config; }
  /// Starts at rest at p_com (the desired CoM's history too).
  void Reset(const Eigen::Vector2d& p_com);
  /// One step of length dt toward p_des. measured_height_m <= 0: the configured height.
  bool Update(const Eigen::Vector2d& p_des, const SupportPolygon& polygon, double dt, double measured_height_m,
              ZmpCorrectionOutput& out);
  const ZmpCorrectionStatistics& Statistics() const { return stats_; }

 private:
  using Cap = qp::Capacity<double, 2, 1, 2 * kMaxPolygonPoints>;
  bool Solve(const Eigen::Vector2d& a, double k, double tau, const SupportPolygon& polygon, bool capture,
             const Eigen::Vector2d& target_zmp, Eigen::Vector2d& zmp);

  ZmpCorrectionConfig config_{};
  Eigen::Vector2d p_ = Eigen::Vector2d::Zero(), v_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d p_des_prev_ = Eigen::Vector2d::Zero(), v_des_prev_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_ff_ = Eigen::Vector2d::Zero();
  bool started_ = false;
  qp::Problem<Cap> problem_;
  qp::Workspace<Cap> workspace_;
  qp::Solution<Cap> solution_;
  qp::Options<double> options_{};
  ZmpCorrectionStatistics stats_{};
};

}  // namespace wbc::teleop
