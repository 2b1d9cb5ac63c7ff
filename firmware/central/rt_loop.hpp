#pragma once
// The Linux real-time scaffolding of the central loop: memory locked
// (mlockall), optional SCHED_FIFO priority and CPU affinity, and a periodic
// timer on absolute deadlines (clock_nanosleep TIMER_ABSTIME on
// CLOCK_MONOTONIC) that counts missed deadlines. Whatever the process is not
// permitted to do is reported in words and the loop runs without it.
#include <cstdint>
#include <string>

#include "hal/clock.hpp"

namespace wbc::central {

struct RealTimeOptions {
  bool lock_memory = true;
  int fifo_priority = 0;  ///< 1..99 requests SCHED_FIFO; 0 leaves the scheduler alone
  int cpu = -1;           ///< pin to this CPU; -1 leaves the affinity alone
};

struct RealTimeReport {
  bool memory_locked = false;
  bool fifo = false;
  bool pinned = false;
  std::string messages;  ///< one line per setting: what was done, or why not and how to permit it
};

RealTimeReport ApplyRealTimeOptions(const RealTimeOptions& options);

class LinuxMonotonicClock final : public hal::MonotonicClock {
 public:
  uint64_t NowNs() const override;
};

struct DeadlineStatistics {
  uint64_t periods = 0;
  uint64_t missed_deadlines = 0;  ///< whole periods skipped because a wake-up came too late
  uint64_t late_wakeups = 0;      ///< periods that started after their deadline (by any amount)
  uint64_t worst_lateness_ns = 0;
};

class LinuxPeriodicTimer final : public hal::PeriodicTimer {
 public:
  explicit LinuxPeriodicTimer(uint64_t period_ns);
  uint32_t WaitNextPeriod() override;
  uint64_t PeriodNs() const override { return period_ns_; }
  const DeadlineStatistics& Statistics() const { return stats_; }

 private:
  uint64_t period_ns_;
  uint64_t next_deadline_ns_;
  DeadlineStatistics stats_;
};

}  // namespace wbc::central
