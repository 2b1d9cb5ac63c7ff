#include "firmware/joint/joint_app.hpp"

namespace wbc::firmware {

JointAppStatistics RunJointLoop(JointBoard& board, const JointAppIo& io, uint32_t periods) {
  JointAppStatistics stats;
  // A CAN controller holds a bounded number of frames; taking more than that
  // per period would mean a babbling sender, so the loop bound is explicit.
  constexpr uint32_t kMaxFramesPerPeriod = 16;
  for (uint32_t period = 0; periods == 0 || period < periods; ++period) {
    stats.missed_deadlines += io.timer->WaitNextPeriod();
    const hal::JointSensorSample sample = io.sensors->Read();
    hal::CanFrame frame;
    for (uint32_t i = 0; i < kMaxFramesPerPeriod && io.can->Receive(frame); ++i) {
      board.OnCommandFrame(frame);
      ++stats.frames_received;
    }
    hal::CanFrame state;
    bool state_due = false;
    const hal::ActuatorCommand out = board.Tick(sample, state, state_due);
    io.actuator->Write(out);
    if (state_due && io.can->Send(state) != hal::CanSendResult::kQueued) ++stats.state_send_failures;
    if (io.watchdog != nullptr) io.watchdog->Kick();
    ++stats.periods;
  }
  return stats;
}

}  // namespace wbc::firmware
