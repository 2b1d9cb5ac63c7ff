#include "control/behaviour/step_state_machine.hpp"

#include <cmath>

namespace wbc::behaviour {

const char* ToString(StepPhase phase) {
  switch (phase) {
    case StepPhase::kIdle: return "idle";
    case StepPhase::kDoubleSupport: return "double support";
    case StepPhase::kSingleSupport: return "single support";
    case StepPhase::kDone: return "done";
  }
  return "unknown";
}

bool StepStateMachine::Start(const FootstepPlan& plan, const StepMachineConfig& config) {
  if (CheckPlan(plan) != PlanCheck::kOk) return false;
  plan_ = plan;
  config_ = config;
  step_ = 0;
  for (int f = 0; f < 2; ++f) {
    mode_[static_cast<std::size_t>(f)] = ContactMode::kFull;
    ramp_[static_cast<std::size_t>(f)].Reset(1.0);
  }
  std::uint32_t events = 0;
  EnterDoubleSupport(events);
  return true;
}

bool StepStateMachine::SetFoothold(int step, const SolePose& target) {
  // A swing's foothold is free until the tick after its lift-off (the lift-off
  // tick itself is when the caller builds the swing trajectory from it).
  const int first_free = phase_ == StepPhase::kSingleSupport && time_ > 0.0 ? step_ + 1 : step_;
  if (step < first_free || step >= plan_.num_steps || !target.p_W.allFinite() || !target.q_W.coeffs().allFinite() ||
      std::abs(target.q_W.norm() - 1.0) > 1e-6) {
    return false;
  }
  plan_.steps[static_cast<std::size_t>(step)].target = target;
  return true;
}

bool StepStateMachine::SetSwingDuration(int step, double swing_duration_s) {
  const int first_free = phase_ == StepPhase::kSingleSupport && time_ > 0.0 ? step_ + 1 : step_;
  if (step < first_free || step >= plan_.num_steps || !std::isfinite(swing_duration_s) || swing_duration_s <= 0.0) {
    return false;
  }
  plan_.steps[static_cast<std::size_t>(step)].swing_duration_s = swing_duration_s;
  return true;
}

bool StepStateMachine::RetargetSwing(double swing_duration_s, const SolePose& target) {
  if (phase_ != StepPhase::kSingleSupport || step_ >= plan_.num_steps || !std::isfinite(swing_duration_s) ||
      swing_duration_s < time_ || swing_duration_s <= 0.0 || !target.p_W.allFinite() ||
      !target.q_W.coeffs().allFinite() || std::abs(target.q_W.norm() - 1.0) > 1e-6) {
    return false;
  }
  Footstep& s = plan_.steps[static_cast<std::size_t>(step_)];
  s.swing_duration_s = swing_duration_s;
  s.target = target;
  return true;
}

double StepStateMachine::TransferDuration() const {
  return step_ < plan_.num_steps ? plan_[step_].transfer_duration_s : plan_.final_transfer_duration_s;
}

void StepStateMachine::EnterDoubleSupport(std::uint32_t& events) {
  phase_ = StepPhase::kDoubleSupport;
  time_ = 0.0;
  toe_shift_time_ = -1.0;
  events |= kStepStart;
}

void StepStateMachine::StartLandingRamp(std::size_t foot) {
  ramp_[foot].RampTo(1.0, config_.contact_ramp_s);
}

void StepStateMachine::Tick(const StepMachineInput& in, StepMachineOutput& out) {
  std::uint32_t events = 0;
  double dt = in.dt_s;
  if (!std::isfinite(dt) || dt < 0.0) {
    dt = 0.0;
    events |= kRejectedInput;
  }
  auto finite_or = [&](double x, double fallback) {
    if (std::isfinite(x)) return x;
    events |= kRejectedInput;
    return fallback;
  };
  time_ += dt;

  if (phase_ == StepPhase::kDoubleSupport) {
    const double T = TransferDuration();
    if (step_ < plan_.num_steps) {
      const Foot trailing = plan_[step_].swing_foot;
      const std::size_t tr = static_cast<std::size_t>(Index(trailing));
      // Unload the trailing foot over the last contact_ramp_s of the transfer.
      if (time_ >= T - config_.contact_ramp_s && ramp_[tr].Target() > 0.0) {
        ramp_[tr].RampTo(0.0, std::max(T - time_ + dt, config_.contact_ramp_s));
      }
      // Reactive toe-off at the soft knee/ankle limits of the trailing leg.
      if (config_.enable_toe_off) {
        const double knee = finite_or(in.knee_pitch_rad[tr], 0.5 * (config_.knee_soft_min_rad + config_.knee_soft_max_rad));
        const double ankle =
            finite_or(in.ankle_pitch_rad[tr], 0.5 * (config_.ankle_soft_min_rad + config_.ankle_soft_max_rad));
        const bool at_limit = knee < config_.knee_soft_min_rad || knee > config_.knee_soft_max_rad ||
                              ankle < config_.ankle_soft_min_rad || ankle > config_.ankle_soft_max_rad;
        if (mode_[tr] == ContactMode::kFull && at_limit) {
          mode_[tr] = ContactMode::kToeShifted;
          toe_shift_time_ = time_;
          events |= kToeOffShift;
        } else if (mode_[tr] == ContactMode::kToeShifted && time_ - toe_shift_time_ >= config_.toe_pivot_delay_s) {
          mode_[tr] = ContactMode::kToePivot;
          events |= kToeOffPivot;
        }
      }
      ramp_[0].Step(dt);
      ramp_[1].Step(dt);
      // Lift-off once the transfer is over and the foot carries nothing.
      if (time_ >= T && ramp_[tr].Settled() && ramp_[tr].Target() == 0.0) {
        mode_[tr] = ContactMode::kSwing;
        phase_ = StepPhase::kSingleSupport;
        time_ = 0.0;
        missed_reported_ = false;
        events |= kLiftOff;
      }
    } else {
      ramp_[0].Step(dt);
      ramp_[1].Step(dt);
      if (time_ >= T) {
        phase_ = StepPhase::kDone;
        events |= kFinished;
      }
    }
  } else if (phase_ == StepPhase::kSingleSupport) {
    const Footstep& s = plan_[step_];
    const std::size_t sw = static_cast<std::size_t>(Index(s.swing_foot));
    ramp_[0].Step(dt);
    ramp_[1].Step(dt);
    const double force = finite_or(in.sole_force_z_N[sw], 0.0);
    // Past the nominal swing end the foot is expected down: a foot that
    // landed on its heel or toe edge carries little force at first, so the
    // lower threshold accepts it instead of leaving the stance foot alone
    // while the plan has moved on.
    const bool past_nominal = time_ > s.swing_duration_s;
    const bool loaded = force >= (past_nominal ? config_.late_heel_strike_force_N : config_.heel_strike_force_N);
    if (loaded && time_ >= config_.heel_strike_earliest_fraction * s.swing_duration_s) {
      const double lateness = time_ - s.swing_duration_s;
      events |= lateness < -config_.on_time_tolerance_s  ? kHeelStrikeEarly
                : lateness > config_.on_time_tolerance_s ? kHeelStrikeLate
                                                         : kHeelStrikeOnTime;
      mode_[sw] = ContactMode::kFull;
      ++step_;
      EnterDoubleSupport(events);
      StartLandingRamp(sw);
    } else if (!missed_reported_ && time_ > s.swing_duration_s + config_.late_wait_s) {
      missed_reported_ = true;
      events |= kTouchdownMissed;
    }
  }

  out.phase = phase_;
  out.step = step_;
  out.phase_time_s = time_;
  out.phase_duration_s = phase_ == StepPhase::kSingleSupport ? plan_[step_].swing_duration_s
                         : phase_ == StepPhase::kDoubleSupport ? TransferDuration()
                                                               : 0.0;
  out.swing_foot = step_ < plan_.num_steps ? plan_[step_].swing_foot : Foot::kLeft;
  out.late = phase_ == StepPhase::kSingleSupport && time_ > plan_[step_].swing_duration_s;
  out.hold_toe_pitch = false;
  for (int f = 0; f < 2; ++f) {
    const std::size_t i = static_cast<std::size_t>(f);
    out.contacts[i].mode = mode_[i];
    out.contacts[i].ramp = ramp_[i].Value();
    if (mode_[i] == ContactMode::kToePivot && finite_or(in.toe_pitch_rad[i], 0.0) >= config_.toe_pitch_critical_rad) {
      out.hold_toe_pitch = true;
    }
  }
  if (events & kRejectedInput) ++rejected_;
  out.events = events;
}

}  // namespace wbc::behaviour
