#pragma once
// The CAN bus as the firmware sees it: non-blocking send and receive of
// classic and FD frames with timestamps, and the controller's error state.
// Drivers: hal/socketcan (Linux), hal/virtual_can (simulation and tests).
#include <cstdint>

#include "hal/can_frame.hpp"

namespace wbc::hal {

/// ISO 11898-1 fault confinement states of a CAN controller.
enum class CanErrorState : uint8_t {
  kErrorActive,   ///< both error counters below 128
  kErrorPassive,  ///< a counter at or above 128: sends passive error flags
  kBusOff,        ///< transmit counter above 255: the node is off the bus
};

/// Outcome of a non-blocking send.
enum class CanSendResult : uint8_t {
  kQueued,      ///< accepted for transmission
  kQueueFull,   ///< transmit queue full: frame dropped, caller decides (never blocks)
  kBusOff,      ///< controller is bus-off: frame dropped
  kInvalid,     ///< frame not well-formed (see IsWellFormed)
  kIoError,     ///< driver error (errno-style detail in the driver's counters)
};

/// Counters every driver keeps; the firmware reports them, never resets them.
struct CanBusStatistics {
  uint64_t frames_sent = 0;
  uint64_t frames_received = 0;
  uint64_t send_queue_full = 0;   ///< sends refused because the TX queue was full
  uint64_t error_frames = 0;      ///< error frames / error reports seen
  uint64_t bus_off_events = 0;    ///< transitions into bus-off
  uint64_t bus_off_recoveries = 0;
  uint64_t receive_overruns = 0;  ///< frames lost because the RX queue overflowed
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  /// Queues one frame; never blocks.
  virtual CanSendResult Send(const CanFrame& frame) = 0;
  /// Takes the oldest received frame if there is one; never blocks.
  virtual bool Receive(CanFrame& frame) = 0;
  virtual CanErrorState ErrorState() const = 0;
  virtual CanBusStatistics Statistics() const = 0;

 protected:
  CanBus() = default;
  CanBus(const CanBus&) = default;
  CanBus& operator=(const CanBus&) = default;
};

}  // namespace wbc::hal
