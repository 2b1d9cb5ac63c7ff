#include "firmware/central/rt_loop.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cstring>

namespace wbc::central {

namespace {

uint64_t Now() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000000ull + static_cast<uint64_t>(ts.tv_nsec);
}

std::string Why(int error) {
  if (error == EPERM) return "not permitted (EPERM)";
  return std::strerror(error);
}

}  // namespace

uint64_t LinuxMonotonicClock::NowNs() const { return Now(); }

RealTimeReport ApplyRealTimeOptions(const RealTimeOptions& options) {
  RealTimeReport report;
  if (options.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      report.memory_locked = true;
      report.messages += "memory locked (mlockall)\n";
    } else {
      report.messages += "mlockall: " + Why(errno) +
                         "; page faults may delay cycles. Permit with CAP_IPC_LOCK or `ulimit -l unlimited`\n";
    }
  }
  if (options.fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = options.fifo_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc == 0) {
      report.fifo = true;
      report.messages += "SCHED_FIFO priority " + std::to_string(options.fifo_priority) + "\n";
    } else {
      report.messages += "SCHED_FIFO priority " + std::to_string(options.fifo_priority) + ": " + Why(rc) +
                         "; running under the default scheduler. Permit with CAP_SYS_NICE or an rtprio limit "
                         "(/etc/security/limits.conf)\n";
    }
  }
  if (options.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(options.cpu, &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (rc == 0) {
      report.pinned = true;
      report.messages += "pinned to CPU " + std::to_string(options.cpu) + "\n";
    } else {
      report.messages += "CPU affinity " + std::to_string(options.cpu) + ": " + Why(rc) + "; not pinned\n";
    }
  }
  return report;
}

LinuxPeriodicTimer::LinuxPeriodicTimer(uint64_t period_ns) : period_ns_(period_ns), next_deadline_ns_(Now() + period_ns) {}

uint32_t LinuxPeriodicTimer::WaitNextPeriod() {
  timespec deadline{};
  deadline.tv_sec = static_cast<time_t>(next_deadline_ns_ / 1000000000ull);
  deadline.tv_nsec = static_cast<long>(next_deadline_ns_ % 1000000000ull);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
  const uint64_t now = Now();
  ++stats_.periods;
  uint32_t missed = 0;
  // A wake-up later than one whole period past its deadline means deadlines
  // went by without a cycle: count them and skip ahead (no catch-up burst).
  if (now > next_deadline_ns_) {
    const uint64_t lateness = now - next_deadline_ns_;
    ++stats_.late_wakeups;
    if (lateness > stats_.worst_lateness_ns) stats_.worst_lateness_ns = lateness;
    missed = static_cast<uint32_t>(lateness / period_ns_);
  }
  stats_.missed_deadlines += missed;
  next_deadline_ns_ += (static_cast<uint64_t>(missed) + 1u) * period_ns_;
  return missed;
}

}  // namespace wbc::central
