#pragma once
// Time as the firmware sees it: a monotonic clock in nanoseconds and a
// periodic timer that wakes a loop at absolute deadlines (so jitter in one
// cycle never shifts the next: the deadline advances by the period, not from
// "now").
#include <cstdint>

namespace wbc::hal {

class MonotonicClock {
 public:
  virtual ~MonotonicClock() = default;
  /// Nanoseconds since an arbitrary fixed origin; never goes backwards.
  virtual uint64_t NowNs() const = 0;

 protected:
  MonotonicClock() = default;
  MonotonicClock(const MonotonicClock&) = default;
  MonotonicClock& operator=(const MonotonicClock&) = default;
};

class PeriodicTimer {
 public:
  virtual ~PeriodicTimer() = default;
  /// Blocks (or, on a simulated clock, advances) until the next deadline.
  /// Returns how many whole deadlines were missed before this wake-up (0 when
  /// on time); a late wake-up skips the missed deadlines rather than bursting.
  virtual uint32_t WaitNextPeriod() = 0;
  virtual uint64_t PeriodNs() const = 0;

 protected:
  PeriodicTimer() = default;
  PeriodicTimer(const PeriodicTimer&) = default;
  PeriodicTimer& operator=(const PeriodicTimer&) = default;
};

}  // namespace wbc::hal
