#pragma once
// The joint-board main loop over the HAL interfaces, in the order one period
// runs: wait for the period, read the sensors, take every frame that arrived,
// tick the joint loop, write the output stage, send the state frame, kick the
// watchdog. The Cortex-M4 image and the simulator's virtual boards run this
// same function; only the HAL objects behind it differ.
#include <cstdint>

#include "firmware/joint/joint_board.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/joint_io.hpp"
#include "hal/watchdog.hpp"

namespace wbc::firmware {

struct JointAppIo {
  hal::CanBus* can;
  hal::JointSensors* sensors;
  hal::JointActuator* actuator;
  hal::PeriodicTimer* timer;
  hal::Watchdog* watchdog;  ///< may be null
};

struct JointAppStatistics {
  uint32_t periods = 0;
  uint32_t missed_deadlines = 0;
  uint32_t frames_received = 0;
  uint32_t state_send_failures = 0;  ///< TX queue full or bus-off: the state is dropped, never waited for
};

/// Runs `periods` periods (0 = for ever). Returns what happened.
JointAppStatistics RunJointLoop(JointBoard& board, const JointAppIo& io, uint32_t periods);

}  // namespace wbc::firmware
