#pragma once
// Partial footholds: a landed sole that rests on an edge (across a step's
// edge, half over a drop) is supported only on part of its area. The
// whole-body QP takes the whole sole as the CoP box; when it commands the
// CoP onto the unsupported part, the foot rotates about the edge instead
// and the measured CoP (sole F/T) stays pinned at the edge while the
// commanded one sits beyond it. That is the signal used here: while the
// sole is loaded, a commanded CoP beyond the measured one by more than
// pin_error_m, towards one side of the box, for pin_time_s, says that side
// is not supported, and the box's edge on that side moves to the measured
// CoP (edge_margin_m inside it). The box only shrinks during one stance and
// comes back whole at the next lift-off (Reset). On flat ground the
// measured CoP follows the commanded one (the sole is supported wherever
// the CoP goes), so the box stays whole.
//
// A measured CoP is a point where the ground held the loaded sole: the
// box's edge never moves inside a point measured (loaded) during this
// stance. A sole that rocks about a step's edge lags the command by more
// than pin_error_m while it rolls from one side to the other: with the
// 1 cm step at x = 0.35 m (seed 3) the measured CoP travelled from the
// heel (on the floor) to the step's edge while the QP moved its command to
// the toe (on the step), and the rule cut the toe, the supported side
// (docs/unmodelled-terrain.md, "The edge at 0.35 m and the 1.5 cm step").
//
// The pivot rule (UpdatePivot) sees that rocking directly. A loaded sole
// that turns about one of its horizontal axes, faster than
// pivot_rate_rad_per_s and the same way for pivot_time_s, turns about an
// edge of the ground under it; all its load then passes through that edge,
// so the measured CoP is on it. A sole landed across a 1 cm step's edge
// rests on its heel and the edge: whenever the DCM plan's CoP moved past
// the edge it tipped onto the box, then back when the CoP came back, at
// 5-10 Hz, until the DCM left the sole (session 13). The box is cut at that
// line, keeping the side with the sole's centre (the larger one: it holds
// the ankle, and there the sole rests tilted but still), edge_margin_m
// inside; the same edge found again keeps the side kept the first time. A
// pivot near the sole's own edges (pivot_inset_m) is the sole landing on
// its heel or rolling onto its toe, not a foothold's edge. The
// rocking sole was seen loaded on both sides of the line, so this cut
// ignores the CoPs seen; it keeps min_box_m.
//
// Plain data and arithmetic: no heap, bounded loops.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace wbc::behaviour {

struct PartialFootholdConfig {
  bool enabled = true;
  double min_force_N = 150.0;    // a sole carrying less says nothing about its support
  double pin_error_m = 0.04;     // commanded CoP beyond the measured one by more than this ...
  double pin_time_s = 0.1;       // ... for this long: that side is not supported
  double edge_margin_m = 0.01;   // the new edge this far inside the measured CoP
  double min_box_m = 0.04;       // the box keeps at least this length and width
  double pivot_rate_rad_per_s = 0.8;  // a loaded sole turning faster than this (0: no pivot rule) ...
  double pivot_time_s = 0.02;         // ... the same way for this long turns about an edge under it
  double pivot_inset_m = 0.03;        // a line this close to the box's own edge is the sole's edge
  double same_edge_m = 0.01;          // a line this close to the one an axis was cut at is that edge again
};

/// A CoP box in the sole frame (x forward, y left), metres.
struct CopBox {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

class PartialFoothold {
 public:
  /// A new stance: the box is the whole sole again.
  void Reset(const CopBox& full) {
    full_ = full;
    box_ = full;
    // Nothing measured yet: an empty extent (min > max).
    seen_ = CopBox{full.x_max, full.x_min, full.y_max, full.y_min};
    pinned_s_.fill(0.0);
    turning_s_.fill(0.0);
    pivot_line_.fill(std::numeric_limits<double>::quiet_NaN());
    shrunk_ = false;
  }

  /// One tick. cop_commanded_S: the CoP the QP put on this sole (last tick);
  /// cop_measured_S: from the sole's F/T sensor; fz_N: its normal force.
  /// Non-finite input, a sole below min_force_N or a disabled rule: no change
  /// (the timers restart). Returns true when the box changed.
  bool Update(const Eigen::Vector2d& cop_commanded_S, const Eigen::Vector2d& cop_measured_S, double fz_N,
              double dt_s, const PartialFootholdConfig& config) {
    const bool usable = config.enabled && cop_commanded_S.allFinite() && cop_measured_S.allFinite() &&
                        std::isfinite(fz_N) && fz_N >= config.min_force_N && std::isfinite(dt_s) && dt_s > 0.0;
    if (!usable) {
      pinned_s_.fill(0.0);
      return false;
    }
    seen_.x_min = std::min(seen_.x_min, cop_measured_S.x());
    seen_.x_max = std::max(seen_.x_max, cop_measured_S.x());
    seen_.y_min = std::min(seen_.y_min, cop_measured_S.y());
    seen_.y_max = std::max(seen_.y_max, cop_measured_S.y());
    bool changed = false;
    // Sides: 0 x_min (heel), 1 x_max (toe), 2 y_min (right), 3 y_max (left).
    for (std::size_t side = 0; side < 4; ++side) {
      const std::size_t axis = side / 2;
      const double sign = side % 2 == 0 ? -1.0 : 1.0;  // the direction towards that side
      const double beyond = sign * (cop_commanded_S(static_cast<Eigen::Index>(axis)) -
                                    cop_measured_S(static_cast<Eigen::Index>(axis)));
      pinned_s_[side] = beyond > config.pin_error_m ? pinned_s_[side] + dt_s : 0.0;
      if (pinned_s_[side] < config.pin_time_s) continue;
      pinned_s_[side] = 0.0;
      const double edge = cop_measured_S(static_cast<Eigen::Index>(axis)) - sign * config.edge_margin_m;
      changed = MoveEdge(side, edge, config.edge_margin_m, config.min_box_m) || changed;
    }
    return changed;
  }

  /// The pivot rule, one tick. w_S: the sole's angular velocity in its own
  /// frame (rad/s; its x and y rows are used); cop_measured_S and fz_N as
  /// for Update. Returns true when the box changed.
  bool UpdatePivot(const Eigen::Vector3d& w_S, const Eigen::Vector2d& cop_measured_S, double fz_N, double dt_s,
                   const PartialFootholdConfig& config) {
    const bool usable = config.enabled && config.pivot_rate_rad_per_s > 0.0 && w_S.allFinite() &&
                        cop_measured_S.allFinite() && std::isfinite(fz_N) && fz_N >= config.min_force_N &&
                        std::isfinite(dt_s) && dt_s > 0.0;
    if (!usable) {
      turning_s_.fill(0.0);
      return false;
    }
    bool changed = false;
    // Axis 0: turning about the sole's y axis, a line across x; axis 1: about x, a line across y.
    for (std::size_t axis = 0; axis < 2; ++axis) {
      const double rate = axis == 0 ? w_S.y() : w_S.x();
      const double sign = rate > 0.0 ? 1.0 : -1.0;
      // The timer runs while the sole turns one way; a pause stops it, a
      // turn the other way starts it again.
      if (std::abs(rate) <= config.pivot_rate_rad_per_s) {
        turning_s_[axis] = 0.0;
      } else {
        if (sign != turning_sign_[axis]) turning_s_[axis] = 0.0;
        turning_s_[axis] += dt_s;
      }
      turning_sign_[axis] = sign;
      if (turning_s_[axis] < config.pivot_time_s) continue;
      turning_s_[axis] = 0.0;
      const double line = cop_measured_S(static_cast<Eigen::Index>(axis));
      const double lo = axis == 0 ? full_.x_min : full_.y_min;
      const double hi = axis == 0 ? full_.x_max : full_.y_max;
      if (line - lo < config.pivot_inset_m || hi - line < config.pivot_inset_m) continue;
      // Keep the side with the sole's centre; the same edge found again
      // (within same_edge_m of the line this axis was first cut at) keeps
      // the side kept then. A line at the centre itself is a tie that the
      // F/T noise decides: with the 1 cm box's near edge at x = 0.55 m the
      // sole turned about it twice in 20 ms, the lines 0.4 mm apart on
      // either side of the centre, and the two cuts left a 4 cm strip of
      // the toe side, without its toe (session 19). The first line stays
      // the anchor, so a line creeping across the centre cut by cut keeps
      // cutting one side only until it is same_edge_m from where it began.
      const bool same_edge = std::abs(line - pivot_line_[axis]) <= config.same_edge_m;
      const bool cut_upper = same_edge ? pivot_cut_upper_[axis] : line > 0.5 * (lo + hi);
      const std::size_t side = 2 * axis + (cut_upper ? 1 : 0);
      const double edge = cut_upper ? line - config.edge_margin_m : line + config.edge_margin_m;
      if (MoveEdge(side, edge, config.edge_margin_m, config.min_box_m, /*keep_seen=*/false)) {
        changed = true;
        if (!same_edge) {
          pivot_line_[axis] = line;
          pivot_cut_upper_[axis] = cut_upper;
        }
      }
    }
    return changed;
  }

  const CopBox& Box() const { return box_; }
  bool Shrunk() const { return shrunk_; }
  /// The extent of the CoPs measured on the loaded sole since Reset (empty: min > max).
  const CopBox& Seen() const { return seen_; }

 private:
  // Moves one edge inwards to `edge` (never outwards, never past the whole
  // sole, keeping min_box_m between opposite edges and, with keep_seen,
  // never more than margin_m inside a CoP measured in this stance).
  bool MoveEdge(std::size_t side, double edge, double margin_m, double min_box_m, bool keep_seen = true) {
    double* e = side == 0 ? &box_.x_min : side == 1 ? &box_.x_max : side == 2 ? &box_.y_min : &box_.y_max;
    constexpr double kFar = 1e9;
    double target = edge;
    switch (side) {
      case 0: target = std::min({std::max(target, full_.x_min), keep_seen ? seen_.x_min + margin_m : kFar, box_.x_max - min_box_m}); break;
      case 1: target = std::max({std::min(target, full_.x_max), keep_seen ? seen_.x_max - margin_m : -kFar, box_.x_min + min_box_m}); break;
      case 2: target = std::min({std::max(target, full_.y_min), keep_seen ? seen_.y_min + margin_m : kFar, box_.y_max - min_box_m}); break;
      default: target = std::max({std::min(target, full_.y_max), keep_seen ? seen_.y_max - margin_m : -kFar, box_.y_min + min_box_m}); break;
    }
    const bool inwards = side % 2 == 0 ? target > *e : target < *e;
    if (!inwards) return false;
    *e = target;
    shrunk_ = true;
    return true;
  }

  CopBox full_{}, box_{}, seen_{};
  std::array<double, 4> pinned_s_{};
  std::array<double, 2> turning_s_{};     // how long each axis has turned the same way
  std::array<double, 2> turning_sign_{};
  // The line each axis was first cut at by the pivot rule in this stance (NaN: none), and the side cut.
  std::array<double, 2> pivot_line_{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  std::array<bool, 2> pivot_cut_upper_{};
  bool shrunk_ = false;
};

}  // namespace wbc::behaviour
