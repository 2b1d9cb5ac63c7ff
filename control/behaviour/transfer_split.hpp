#pragma once
// The weight split of a double support, taken from where the DCM law puts
// the CMP (Feng et al. III-A.3: the desired weight distribution between the
// feet follows the desired CoP between them).
//
// In walk mode the QP is told only the net momentum rate, so how the two
// soles share the load is free: the force regularisation spreads it over
// both. The trailing sole therefore still carried 80-170 N when its ramp
// (contact_ramp.hpp) forced the load off in the last 0.1 s, faster than the
// legs' force loops follow (20-30 ms behind), and the measured CoP trailed
// the commanded one by 40 mm at every lift-off (docs/balance-walking.md,
// "The transfer's weight split (session 11)"). With the split following
// the CMP the trailing sole is unloaded over the whole transfer.
//
// Only once a landing sole's ramp is full: while it ramps up, the landing
// is the ramp's (a split asking for the CMP's share at once made the
// touchdowns worse, measured).
//
// Plain arithmetic, no heap.
#include <Eigen/Core>
#include <algorithm>
#include <array>

#include "control/behaviour/step_state_machine.hpp"

namespace wbc::behaviour {

struct TransferSplitOutput {
  bool enabled = false;  // the weight-distribution task is on this tick
  double share_left = 0.5;  // Fz_left / (Fz_left + Fz_right) it asks for
};

/// The left sole's share of the load that puts the net CoP at p_W, from the
/// projection of p_W on the line between the two soles' origins, in [0, 1]
/// (0.5 for coincident soles or a non-finite point).
inline double LeftShareAt(const Eigen::Vector2d& p_W, const Eigen::Vector2d& p_WLeft, const Eigen::Vector2d& p_WRight) {
  const Eigen::Vector2d d = p_WLeft - p_WRight;
  const double d2 = d.squaredNorm();
  if (!(d2 > 1e-12) || !p_W.allFinite() || !d.allFinite()) return 0.5;
  return std::clamp((p_W - p_WRight).dot(d) / d2, 0.0, 1.0);
}

class TransferSplit {
 public:
  /// Back to a standing start (both soles full: the split applies at once).
  void Reset() { armed_ = true; }

  /// One tick: the step machine's phase, events and contacts, the DCM law's
  /// CMP and the soles' origins in the world.
  TransferSplitOutput Update(StepPhase phase, std::uint32_t events, const std::array<FootContact, 2>& contacts,
                             const Eigen::Vector2d& p_WCmp, const Eigen::Vector2d& p_WLeft,
                             const Eigen::Vector2d& p_WRight) {
    constexpr std::uint32_t kHeelStrikes = kHeelStrikeEarly | kHeelStrikeOnTime | kHeelStrikeLate;
    if ((events & kHeelStrikes) != 0u) armed_ = false;
    const bool both = phase == StepPhase::kDoubleSupport && contacts[0].mode != ContactMode::kSwing &&
                      contacts[1].mode != ContactMode::kSwing;
    if (both && contacts[0].ramp >= kFull && contacts[1].ramp >= kFull) armed_ = true;
    TransferSplitOutput out;
    out.enabled = both && armed_ && p_WCmp.allFinite();
    if (out.enabled) out.share_left = LeftShareAt(p_WCmp, p_WLeft, p_WRight);
    return out;
  }

  bool Armed() const { return armed_; }

 private:
  static constexpr double kFull = 0.999;  // the smoothstep's value at a full ramp, within rounding
  bool armed_ = true;
};

}  // namespace wbc::behaviour
