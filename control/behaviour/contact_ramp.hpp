#pragma once
// Contact transitions with force ramps (Hopkins et al. 2015, IV-B.2, the
// contact phases of Fig. 4): a foot that lands is not loaded at once, and a
// foot about to lift off is unloaded first, so the contact force the
// whole-body QP may put on it (its upper bound on the normal force, or its
// weight) is scaled by a ramp value in [0, 1].
//
// The ramp moves an internal linear phase towards its target at
// 1/duration per second and reports the smoothstep 3x^2 - 2x^3 of it:
// continuous, with continuous slope, whatever the target does (a heel strike
// during an unloading ramp just turns it around).
#include <algorithm>
#include <cmath>

namespace wbc::behaviour {

class ContactRamp {
 public:
  /// Jumps to a value (start-up only: the one discontinuous call).
  void Reset(double value) {
    phase_ = std::clamp(std::isfinite(value) ? value : 0.0, 0.0, 1.0);
    target_ = phase_;
  }
  void RampTo(double target, double duration_s) {
    target_ = std::clamp(std::isfinite(target) ? target : 0.0, 0.0, 1.0);
    rate_ = std::isfinite(duration_s) && duration_s > 0.0 ? 1.0 / duration_s : 1e9;
  }
  /// Advances by dt_s (a bad dt is ignored) and returns the ramp value.
  double Step(double dt_s) {
    if (std::isfinite(dt_s) && dt_s > 0.0) {
      const double step = rate_ * dt_s;
      phase_ = phase_ < target_ ? std::min(target_, phase_ + step) : std::max(target_, phase_ - step);
    }
    return Value();
  }
  double Value() const { return phase_ * phase_ * (3.0 - 2.0 * phase_); }
  double Target() const { return target_; }
  bool Settled() const { return phase_ == target_; }

 private:
  double phase_ = 0.0;
  double target_ = 0.0;
  double rate_ = 10.0;
};

}  // namespace wbc::behaviour
