#include "control/teleop/teleop_state_machine.hpp"

namespace wbc::teleop {

const char* ToString(TeleopState state) {
  switch (state) {
    case TeleopState::kIdle: return "idle";
    case TeleopState::kDoubleSupport: return "double_support";
    case TeleopState::kWalkingDoubleSupport: return "walking_double_support";
    case TeleopState::kFootLiftoff: return "foot_liftoff";
    case TeleopState::kFootTouchdown: return "foot_touchdown";
  }
  return "unknown";
}

void TeleopStateMachine::Go(TeleopState next) {
  if (next == state_) return;
  if (state_ == TeleopState::kFootTouchdown && next != TeleopState::kFootLiftoff) ++stats_.steps_completed;
  state_ = next;
  changed_ = true;
  ++stats_.transitions;
}

TeleopState TeleopStateMachine::Tick(const TeleopStateInputs& in) {
  changed_ = false;
  switch (state_) {
    case TeleopState::kIdle:
      if (in.stream_fresh) Go(TeleopState::kDoubleSupport);
      break;
    case TeleopState::kDoubleSupport:
      if (in.walker != WalkerPhase::kStanding) Go(TeleopState::kWalkingDoubleSupport);
      break;
    case TeleopState::kWalkingDoubleSupport:
      if (in.walker == WalkerPhase::kSingleSupport) Go(TeleopState::kFootLiftoff);
      else if (in.walker == WalkerPhase::kStanding) Go(TeleopState::kDoubleSupport);
      break;
    case TeleopState::kFootLiftoff:
      if (in.walker != WalkerPhase::kSingleSupport) Go(TeleopState::kFootTouchdown);  // landed early
      else if (in.swing_progress >= 0.5) Go(TeleopState::kFootTouchdown);
      break;
    case TeleopState::kFootTouchdown:
      if (in.walker == WalkerPhase::kDoubleSupport) Go(TeleopState::kWalkingDoubleSupport);
      else if (in.walker == WalkerPhase::kStanding) Go(TeleopState::kDoubleSupport);
      break;
  }
  // Walking went from touch-down straight into the next swing (no double
  // support tick): count the step and start the next lift-off.
  if (state_ == TeleopState::kFootTouchdown && !changed_ && in.walker == WalkerPhase::kSingleSupport &&
      in.swing_progress < 0.5) {
    Go(TeleopState::kFootLiftoff);
    ++stats_.steps_completed;
  }
  holding_ = !in.stream_fresh && state_ == TeleopState::kDoubleSupport;
  if (holding_) ++stats_.hold_ticks;
  ++stats_.ticks_in[static_cast<std::size_t>(state_)];
  return state_;
}

}  // namespace wbc::teleop
