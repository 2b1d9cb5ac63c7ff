#include "control/behaviour/stand_behaviour.hpp"

#include <algorithm>
#include <cmath>

namespace wbc::behaviour {

namespace {
Eigen::Matrix3d YawRotation(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
}  // namespace

Eigen::Vector3d StandBehaviour::SupportPoint(Support s) const {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ() * config_.com_height_m;
  switch (s) {
    case Support::kLeft: return soles_[0].p_W + up;
    case Support::kRight: return soles_[1].p_W + up;
    case Support::kDouble: break;
  }
  return MidFeet(soles_[0], soles_[1]).p_W + up;
}

void StandBehaviour::StartDcmMove(const Eigen::Vector3d& target) {
  // Rest-to-rest minimum jerk from where the DCM reference is now.
  for (int i = 0; i < 3; ++i) {
    const AxisState now = dcm_move_[static_cast<std::size_t>(i)].Evaluate(1e9);
    dcm_move_[static_cast<std::size_t>(i)].Configure(config_.transfer_s, {now.p, 0.0, 0.0}, {target[i], 0.0, 0.0});
  }
  state_time_ = 0.0;
}

bool StandBehaviour::Start(const StandMeasurement& m, const StandConfig& config, int num_upper_joints) {
  if (!m.p_WCom.allFinite() || !m.v_WCom.allFinite() || !m.sole[0].p_W.allFinite() || !m.sole[1].p_W.allFinite() ||
      !(config.com_height_m > 0.0) || !(config.mass_kg > 0.0) || !(config.transfer_s > 0.0) ||
      !(config.lift_s > 0.0) || num_upper_joints < 0 || num_upper_joints > kMaxTrajectoryJoints) {
    return false;
  }
  config_ = config;
  soles_ = m.sole;
  support_ = target_ = Support::kDouble;
  state_ = StandState::kSteady;
  com_height_m_ = config_.com_height_m;
  omega_ = std::sqrt(config_.gravity_mps2 / com_height_m_);
  const Eigen::Vector3d xi0 = SupportPoint(Support::kDouble);
  for (int i = 0; i < 3; ++i) {
    dcm_move_[static_cast<std::size_t>(i)].Configure(1.0, {xi0[i], 0, 0}, {xi0[i], 0, 0});
  }
  state_time_ = 1e9;
  com_ref_ = m.p_WCom;
  for (std::size_t f = 0; f < 2; ++f) {
    ramp_[f].Reset(1.0);
    mode_[f] = ContactMode::kFull;
  }
  num_upper_ = num_upper_joints;
  upper_.Reset(num_upper_, m.q_upper);
  upper_time_ = 0.0;
  tracker_.SetGains(config_.tracker);
  tracker_.Reset();
  com_offset_ = ComOffsetIntegrator(config_.com_offset_gain_per_s, config_.com_offset_limit_m);
  R_pelvis_ = YawRotation(Yaw(MidFeet(soles_[0], soles_[1]).q_W));
  started_ = true;
  return true;
}

bool StandBehaviour::RequestSupport(Support target) {
  if (!started_ || state_ != StandState::kSteady || target == support_) return false;
  if (support_ == Support::kDouble) {
    target_ = target;
    state_ = StandState::kShifting;
    StartDcmMove(SupportPoint(target));
    return true;
  }
  if (target != Support::kDouble) return false;  // one foot to the other: through double support
  target_ = Support::kDouble;
  state_ = StandState::kLowering;
  state_time_ = 0.0;
  const Foot free_foot = support_ == Support::kLeft ? Foot::kRight : Foot::kLeft;
  const SolePose& foothold = soles_[static_cast<std::size_t>(Index(free_foot))];
  free_foot_ground_z_ = foothold.p_W.z();
  free_foot_z_.Configure(config_.lift_s, {foothold.p_W.z() + config_.lift_height_m, 0, 0},
                         {foothold.p_W.z(), -config_.landing_speed_mps, 0});
  return true;
}

bool StandBehaviour::SetComHeight(double height_m) {
  if (!started_ || !std::isfinite(height_m) || height_m < 0.1) return false;
  com_height_m_ = height_m;
  omega_ = std::sqrt(config_.gravity_mps2 / com_height_m_);
  return true;
}

bool StandBehaviour::SetUpperBodyTrajectory(const JointTrajectory& trajectory) {
  if (trajectory.NumJoints() != num_upper_) return false;
  upper_ = trajectory;
  upper_time_ = 0.0;
  return true;
}

bool StandBehaviour::Tick(const StandMeasurement& m, double dt_s, StandReferences& out) {
  // The measured CoP is not in this check: only Feng's integrator reads it,
  // and it holds its offset (and counts) when the soles measure none (both
  // unloaded, a sensor frame lost) rather than stopping the balance.
  const bool finite = m.p_WCom.allFinite() && m.v_WCom.allFinite() && m.k_WCom.allFinite() &&
                      m.q_upper.head(num_upper_).allFinite() && m.qd_upper.head(num_upper_).allFinite() &&
                      std::isfinite(dt_s) && dt_s >= 0.0;
  if (!started_ || !finite) {
    out = last_;
    out.valid = false;
    return false;
  }
  state_time_ += dt_s;
  upper_time_ += dt_s;
  const Foot free_foot = target_ == Support::kLeft || support_ == Support::kLeft ? Foot::kRight : Foot::kLeft;
  const std::size_t ff = static_cast<std::size_t>(Index(free_foot));
  switch (state_) {
    case StandState::kSteady: break;
    case StandState::kShifting:
      if (state_time_ >= config_.transfer_s) {
        state_ = StandState::kUnloading;
        ramp_[ff].RampTo(0.0, config_.contact_ramp_s);
      }
      break;
    case StandState::kUnloading:
      if (ramp_[ff].Settled()) {
        mode_[ff] = ContactMode::kSwing;
        state_ = StandState::kLifting;
        free_foot_ground_z_ = soles_[ff].p_W.z();
        free_foot_z_.Configure(config_.lift_s, {free_foot_ground_z_, 0, 0},
                               {free_foot_ground_z_ + config_.lift_height_m, 0, 0});
        state_time_ = 0.0;
      }
      break;
    case StandState::kLifting:
      if (state_time_ >= config_.lift_s) {
        support_ = target_;
        state_ = StandState::kSteady;
      }
      break;
    case StandState::kLowering: {
      const double force = std::isfinite(m.sole_force_z_N[ff]) ? m.sole_force_z_N[ff] : 0.0;
      if (state_time_ >= 0.5 * config_.lift_s && force >= config_.landing_force_N) {
        mode_[ff] = ContactMode::kFull;
        ramp_[ff].RampTo(1.0, config_.contact_ramp_s);
        soles_[ff] = m.sole[ff];  // where it actually landed
        state_ = StandState::kLoading;
      }
      break;
    }
    case StandState::kLoading:
      if (ramp_[ff].Settled()) {
        state_ = StandState::kReturning;
        StartDcmMove(SupportPoint(Support::kDouble));
      }
      break;
    case StandState::kReturning:
      if (state_time_ >= config_.transfer_s) {
        support_ = Support::kDouble;
        state_ = StandState::kSteady;
      }
      break;
  }
  ramp_[0].Step(dt_s);
  ramp_[1].Step(dt_s);

  // DCM reference over the support, moving rest-to-rest between supports.
  dcm::DcmReference r;
  for (int i = 0; i < 3; ++i) {
    const AxisState a = dcm_move_[static_cast<std::size_t>(i)].Evaluate(state_ == StandState::kShifting ||
                                                                                state_ == StandState::kReturning
                                                                            ? state_time_
                                                                            : 1e9);
    r.xi[i] = a.p;
    r.xi_dot[i] = a.v;
  }
  // The support points sit config_.com_height_m above the soles; the height
  // asked for now replaces it.
  r.xi.z() += com_height_m_ - config_.com_height_m;
  // Feng V-A.3: offset the desired DCM/CoM by the integrated CoM-CoP error, only while steady.
  const Eigen::Vector3d xi_nominal = r.xi;
  if (config_.com_offset_integrator) {
    r.xi = com_offset_.Update(xi_nominal, m.p_WCop, dt_s, state_ == StandState::kSteady);
  }
  r.omega = omega_;
  r.omega_dot = 0.0;
  r.p_WVrp = r.xi - r.xi_dot / omega_;
  r.p_WCop = r.p_WVrp - Eigen::Vector3d::UnitZ() * com_height_m_;
  // CoM reference: Hopkins (2), x' = omega (xi - x).
  com_ref_ += dt_s * omega_ * (r.xi - com_ref_);
  r.p_WCom = com_ref_;
  r.v_WCom = omega_ * (r.xi - com_ref_);
  r.com_z = com_ref_.z();

  dcm::DcmTrackerInput tin;
  tin.reference = r;
  tin.p_WCom = m.p_WCom;
  tin.v_WCom = m.v_WCom;
  tin.k_WCom = m.k_WCom;
  tin.mass_kg = config_.mass_kg;
  tin.gravity_mps2 = config_.gravity_mps2;
  dcm::DcmTrackerOutput tout;
  const bool tracked = tracker_.Update(tin, dt_s, tout);

  out.support = support_;
  out.state = state_;
  out.dcm = r;
  out.momentum = tout;
  out.p_WCom = r.p_WCom;
  out.v_WCom = r.v_WCom;
  for (std::size_t f = 0; f < 2; ++f) {
    out.contacts[f].mode = mode_[f];
    out.contacts[f].ramp = ramp_[f].Value();
  }
  out.free_foot_active = state_ == StandState::kLifting || state_ == StandState::kLowering ||
                         (state_ == StandState::kSteady && support_ != Support::kDouble);
  out.free_foot = free_foot;
  if (out.free_foot_active) {
    double t = state_ == StandState::kSteady ? 1e9 : state_time_;
    AxisState z = free_foot_z_.Evaluate(t);
    if (state_ == StandState::kLowering && state_time_ > config_.lift_s) {
      // Not loaded yet: keep going down slowly, at most lift_height below the foothold.
      const double extension = std::min(config_.landing_speed_mps * (state_time_ - config_.lift_s), config_.lift_height_m);
      z = AxisState{free_foot_ground_z_ - extension, extension < config_.lift_height_m ? -config_.landing_speed_mps : 0.0,
                    0.0};
    }
    SwingState s;
    s.p_W = soles_[ff].p_W;
    s.p_W.z() = z.p;
    s.v_W = Eigen::Vector3d(0, 0, z.v);
    s.a_W = Eigen::Vector3d(0, 0, z.a);
    s.R_W = soles_[ff].q_W.toRotationMatrix();
    out.free_foot_ref = s;
  }
  out.R_WPelvis = R_pelvis_;
  const JointReference jr = upper_.Evaluate(upper_time_);
  out.qdd_upper = JointPdAcceleration(jr, m.q_upper, m.qd_upper, config_.upper_body_kq, config_.upper_body_bq, num_upper_);
  out.com_offset = com_offset_.Offset();
  out.valid = tracked;
  last_ = out;
  return tracked;
}

}  // namespace wbc::behaviour
