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
// Plain data and arithmetic: no heap, bounded loops.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace wbc::behaviour {

struct PartialFootholdConfig {
  bool enabled = true;
  double min_force_N = 150.0;    // a sole carrying less says nothing about its support
  double pin_error_m = 0.04;     // commanded CoP beyond the measured one by more than this ...
  double pin_time_s = 0.1;       // ... for this long: that side is not supported
  double edge_margin_m = 0.01;   // the new edge this far inside the measured CoP
  double min_box_m = 0.04;       // the box keeps at least this length and width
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

  const CopBox& Box() const { return box_; }
  bool Shrunk() const { return shrunk_; }
  /// The extent of the CoPs measured on the loaded sole since Reset (empty: min > max).
  const CopBox& Seen() const { return seen_; }

 private:
  // Moves one edge inwards to `edge` (never outwards, never past the whole
  // sole, never more than margin_m inside a CoP measured in this stance,
  // keeping min_box_m between opposite edges).
  bool MoveEdge(std::size_t side, double edge, double margin_m, double min_box_m) {
    double* e = side == 0 ? &box_.x_min : side == 1 ? &box_.x_max : side == 2 ? &box_.y_min : &box_.y_max;
    double target = edge;
    switch (side) {
      case 0: target = std::min({std::max(target, full_.x_min), seen_.x_min + margin_m, box_.x_max - min_box_m}); break;
      case 1: target = std::max({std::min(target, full_.x_max), seen_.x_max - margin_m, box_.x_min + min_box_m}); break;
      case 2: target = std::min({std::max(target, full_.y_min), seen_.y_min + margin_m, box_.y_max - min_box_m}); break;
      default: target = std::max({std::min(target, full_.y_max), seen_.y_max - margin_m, box_.y_min + min_box_m}); break;
    }
    const bool inwards = side % 2 == 0 ? target > *e : target < *e;
    if (!inwards) return false;
    *e = target;
    shrunk_ = true;
    return true;
  }

  CopBox full_{}, box_{}, seen_{};
  std::array<double, 4> pinned_s_{};
  bool shrunk_ = false;
};

}  // namespace wbc::behaviour
