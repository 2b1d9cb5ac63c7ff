#pragma once
// A phase lead on the joint torques sent, against the lag of the joint
// boards' series-elastic force loops.
//
// A board's loop F_m = F_d + kp (F_d - F) - kd F' + ... on a rotor of
// reflected inertia J behind a spring k closes, with the output held, as
// J/k F'' + (b/k + kd) F' + (1 + kp) F = (1 + kp) F_d: a second-order
// low-pass whose ramp lag is T = (b/k + kd) / (1 + kp) = 2 zeta / w_n,
// w_n = sqrt(k (1 + kp) / J). The default robot's legs (J = 1.2-5.1 kg m^2,
// kp 8, zeta 0.8) lag 12-19 ms: a stance ankle whose torque sweeps at a few
// hundred N m/s at 1.0 s/step delivers it 5-6 N m short, which is 1 cm of
// CoP under 600 N (docs/balance-walking.md, "The walk's start and the force
// loops' lag (session 15)").
//
// The lead is y = x + (T / T_f) (x - x_f), x_f the first-order low-pass of x
// with time constant T_f (backward Euler): C(s) = 1 + T s / (1 + T_f s). Below
// 1/T_f it is x + T x', which cancels the loop's ramp lag; it leaves a
// constant exactly as it is, and its gain at high frequency is bounded by
// 1 + T / T_f (the QP's tick-to-tick jitter is amplified that much, and the
// force loop's own roll-off takes it out again). Per joint T_k; 0 for a
// joint whose actuator does not lag (a rigid joint).
//
// Plain data, fixed size, no allocation; a non-finite input (or one so large
// that the lead would overflow) passes through untouched (the output stage's
// guard and clamps handle it) and re-seeds that joint's filter with the next
// finite value, so one NaN does not poison it.
#include <array>
#include <cmath>

#include <Eigen/Core>

namespace wbc::output {

template <int N>
class TorqueLead {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  /// lead_s: T per joint (>= 0, finite); filter_s: T_f (> 0); dt_s: the
  /// tick. False (and no lead) on a bad argument.
  bool Configure(const std::array<double, N>& lead_s, double filter_s, double dt_s) {
    active_ = false;
    if (!(std::isfinite(filter_s) && filter_s > 0.0 && std::isfinite(dt_s) && dt_s > 0.0)) return false;
    for (int k = 0; k < N; ++k) {
      const double t = lead_s[static_cast<std::size_t>(k)];
      if (!(std::isfinite(t) && t >= 0.0)) return false;
      gain_(k) = t / filter_s;
      active_ = active_ || t > 0.0;
    }
    alpha_ = dt_s / (filter_s + dt_s);
    Reset();
    return true;
  }

  /// Forgets the history: the next Apply starts from its own input (no lead
  /// in that tick). The whole-body controller calls it on every safe output
  /// (its own and the QP's), so a lead never acts on a decaying torque.
  void Reset() { seeded_.fill(false); }

  /// Leads `tau` in place.
  void Apply(Vector& tau) {
    if (!active_) return;
    for (int k = 0; k < N; ++k) {
      const std::size_t ku = static_cast<std::size_t>(k);
      const double x = tau(k);
      if (!std::isfinite(x)) {
        seeded_[ku] = false;
        continue;
      }
      if (!seeded_[ku]) {
        filtered_(k) = x;
        seeded_[ku] = true;
      }
      filtered_(k) += alpha_ * (x - filtered_(k));
      const double y = x + gain_(k) * (x - filtered_(k));
      if (!std::isfinite(y)) {  // |x| near the double range: pass it, start afresh
        seeded_[ku] = false;
        continue;
      }
      tau(k) = y;
    }
  }

  bool Active() const { return active_; }

 private:
  Vector gain_ = Vector::Zero();
  Vector filtered_ = Vector::Zero();
  std::array<bool, N> seeded_{};
  double alpha_ = 0.0;
  bool active_ = false;
};

}  // namespace wbc::output
