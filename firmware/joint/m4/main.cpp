// The joint-board application image for the Cortex-M4 (the image whose
// flash and RAM budgets are checked). QEMU's mps2-an386 has no CAN
// controller, encoder or bridge, so the HAL objects here are the minimal
// stand-ins a board port replaces with its drivers: a CAN controller with
// nothing on the bus, sensors at rest, an output stage that stores the
// command, a timer that returns at once. It runs a fixed number of periods and
// exits 0 when the board behaved (disabled: no command ever arrived).
#include "firmware/joint/joint_app.hpp"
#include "wbc/board/board.h"

namespace {

using namespace wbc;

class SilentCan final : public hal::CanBus {
 public:
  hal::CanSendResult Send(const hal::CanFrame&) override { return hal::CanSendResult::kQueued; }
  bool Receive(hal::CanFrame&) override { return false; }
  hal::CanErrorState ErrorState() const override { return hal::CanErrorState::kErrorActive; }
  hal::CanBusStatistics Statistics() const override { return {}; }
};

class RestingSensors final : public hal::JointSensors {
 public:
  hal::JointSensorSample Read() override {
    hal::JointSensorSample s;
    s.temperature_C = 35.0f;
    return s;
  }
};

class StoredOutput final : public hal::JointActuator {
 public:
  void Write(const hal::ActuatorCommand& command) override { last = command; }
  hal::ActuatorCommand last{};
};

class ImmediateTimer final : public hal::PeriodicTimer {
 public:
  uint32_t WaitNextPeriod() override { return 0; }
  uint64_t PeriodNs() const override { return 100000; }
};

firmware::JointBoard board;

}  // namespace

int main() {
  SilentCan can;
  RestingSensors sensors;
  StoredOutput actuator;
  ImmediateTimer timer;
  if (board.Configure(firmware::JointBoardConfig{}) != firmware::ConfigError::kNone) return 2;
  const firmware::JointAppStatistics stats =
      firmware::RunJointLoop(board, firmware::JointAppIo{&can, &sensors, &actuator, &timer, nullptr}, 1000);
  const bool ok = stats.periods == 1000 && !actuator.last.enabled && board.Mode() == hal::JointMode::kDisabled;
  wbc_board_console_write(ok ? "joint firmware: 1000 periods, disabled without commands (ok)\n"
                             : "joint firmware: unexpected state\n");
  return ok ? 0 : 1;
}
