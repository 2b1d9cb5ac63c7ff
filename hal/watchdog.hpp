#pragma once
// A hardware (or process) watchdog: once started, Kick must come within the
// timeout or the board resets / the process is stopped.
#include <cstdint>

namespace wbc::hal {

class Watchdog {
 public:
  virtual ~Watchdog() = default;
  virtual bool Start(uint32_t timeout_us) = 0;
  virtual void Kick() = 0;

 protected:
  Watchdog() = default;
  Watchdog(const Watchdog&) = default;
  Watchdog& operator=(const Watchdog&) = default;
};

}  // namespace wbc::hal
