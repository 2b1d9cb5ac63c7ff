// Observation of the co-simulation: per log period the ground-truth CoM,
// CoP, DCM, fall detection, the CSV row and the plot trace; at the end the
// summary (summary.json, plots).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "host_sim/percentile.hpp"
#include "host_sim/simulation.hpp"
#include "host_sim/support_polygon.hpp"

namespace wbc::sim {

void Simulation::Observe() {
  const double t = TimeS();
  const Eigen::Vector3d com = world_->CenterOfMass();
  Eigen::Matrix3d R;
  Eigen::Vector3d p_base;
  world_->BodyPose(0, R, p_base);
  summary_.base_height_min_m = std::min(summary_.base_height_min_m, p_base.z());
  const double tilt = std::acos(std::clamp(R(2, 2), -1.0, 1.0));
  if (!summary_.fell && (p_base.z() < initial_base_z_ - 0.3 || tilt > 45.0 * M_PI / 180.0)) {
    summary_.fell = true;
    summary_.fall_time_s = t;
    summary_.fall_reason = p_base.z() < initial_base_z_ - 0.3 ? "pelvis dropped more than 0.3 m" : "pelvis tilted beyond 45 deg";
  }
  // CoP of both feet together on the plane of the soles.
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  Eigen::Vector3d feet[2];
  double yaw_feet[2] = {0.0, 0.0};
  double sole_roll[2] = {0.0, 0.0};  // each sole frame's roll in the world, for the log
  double sole_pitch[2] = {0.0, 0.0};  // and its pitch (a toe-first or heel-first touchdown)
  Eigen::Vector2d foot_cop[2];
  std::vector<Eigen::Vector2d> support;  // contact points of the loaded feet, world xy
  for (int s = 0; s < 2; ++s) {
    const codegen::Frame& f = model_.frames[static_cast<size_t>(sole_frames_[s])];
    Eigen::Matrix3d Rf;
    Eigen::Vector3d pf;
    world_->BodyPose(f.body, Rf, pf);
    feet[s] = pf + Rf * f.X_BF.p;
    const FootContact c = world_->FootWrench(sole_frames_[s]);
    force += c.force_W;
    torque += c.torque_W + feet[s].cross(c.force_W);
    if (c.force_W.z() > 20.0) {
      for (const Eigen::Vector3d& p_F : f.contact_points) support.push_back((pf + Rf * (f.X_BF.p + f.X_BF.R * p_F)).head<2>());
    }
    yaw_feet[s] = std::atan2(Rf(1, 0), Rf(0, 0));
    const Eigen::Matrix3d R_WS = Rf * f.X_BF.R;
    sole_roll[s] = std::atan2(R_WS(2, 1), R_WS(2, 2));
    sole_pitch[s] = -std::asin(std::clamp(R_WS(2, 0), -1.0, 1.0));
    // Each sole's own CoP (world xy on the sole's horizontal plane; NaN
    // unloaded), for the log: it splits the CoP tracking error into the
    // force distribution between the feet and each foot's CoP.
    foot_cop[s] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    if (c.force_W.z() > 20.0) foot_cop[s] = feet[s].head<2>() + Eigen::Vector2d(-c.torque_W.y(), c.torque_W.x()) / c.force_W.z();
  }
  const double z0 = 0.5 * (feet[0].z() + feet[1].z());
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  const bool cop_valid = force.z() > 20.0;
  if (cop_valid) {
    // Torque about (0, 0, z0): tau_O - z0 e_z x F; then p_x = -tau_y / F_z, p_y = tau_x / F_z.
    const Eigen::Vector3d tau = torque - Eigen::Vector3d(0, 0, z0).cross(force);
    cop = {-tau.y() / force.z(), tau.x() / force.z()};
  }
  // Divergent component of motion, Hopkins et al. 2015 eq. (1): xi = x + xdot
  // / omega, here with the constant omega = sqrt(g / z_c) of the linear
  // inverted pendulum, z_c the CoM height above the soles (the time-varying
  // omega of the paper needs a CoM height plan the interim controller lacks).
  const Eigen::Vector3d com_velocity = world_->CenterOfMassVelocity();
  const double omega = std::sqrt(9.81 / std::max(com.z() - z0, 0.1));
  const Eigen::Vector2d dcm = com.head<2>() + com_velocity.head<2>() / omega;
  if (!com_ref_set_ && t >= 0.5) {
    com_ref_ = com.head<2>();
    com_ref_set_ = true;
  }
  if (com_ref_set_ && !summary_.fell) {
    const double e = (com.head<2>() - com_ref_).norm();
    summary_.com_error_max_m = std::max(summary_.com_error_max_m, e);
    com_err_sq_ += e * e;
    ++com_samples_;
    const double ed = (dcm - com_ref_).norm();
    summary_.dcm_error_max_m = std::max(summary_.dcm_error_max_m, ed);
    dcm_err_sq_ += ed * ed;
    if (cop_valid && support.size() >= 3) {
      // How far inside the support polygon the measured CoP stays.
      const double margin = SignedDistanceToPolygon(ConvexHull(support), cop);
      if (std::isfinite(margin)) summary_.cop_margin_min_m = std::min(summary_.cop_margin_min_m, margin);
    }
    if (cop_valid) {
      const double ec = (cop - com.head<2>()).norm();
      summary_.cop_error_max_m = std::max(summary_.cop_error_max_m, ec);
      cop_err_sq_ += ec * ec;
      ++cop_samples_;
    }
  }
  controller_row_.clear();
  if (options_.controller_trace && custom_controller_) options_.controller_trace(*custom_controller_, controller_row_);
  // The feet's travel (mid-feet displacement and heading change since the start).
  const Eigen::Vector2d mid_feet = 0.5 * (feet[0] + feet[1]).head<2>();
  const double heading = std::atan2(std::sin(yaw_feet[0]) + std::sin(yaw_feet[1]), std::cos(yaw_feet[0]) + std::cos(yaw_feet[1]));
  if (!feet_start_set_) {
    feet_start_ = mid_feet;
    heading_start_ = heading;
    feet_start_set_ = true;
  }
  summary_.feet_travel_m = {mid_feet.x() - feet_start_.x(), mid_feet.y() - feet_start_.y()};
  summary_.heading_change_rad = std::remainder(heading - heading_start_, 2.0 * M_PI);
  // CoP tracking (Feng Fig. 4): the CoP the controller commanded (its contact
  // wrenches, relative to the middle of its soles) against the measured one
  // (relative to the middle of the simulated soles), while both feet carry it.
  double cop_cmd[2] = {0.0, 0.0};
  int found = 0;
  for (const auto& [name, value] : controller_row_) {
    if (name == "cop_cmd_rel_x") cop_cmd[0] = value, ++found;
    if (name == "cop_cmd_rel_y") cop_cmd[1] = value, ++found;
  }
  if (found == 2 && cop_valid && std::isfinite(cop_cmd[0]) && std::isfinite(cop_cmd[1]) && com_ref_set_ &&
      !summary_.fell) {
    const double e = (cop - mid_feet - Eigen::Vector2d(cop_cmd[0], cop_cmd[1])).norm();
    summary_.cop_tracking_error_max_m = std::max(summary_.cop_tracking_error_max_m, e);
    cop_tracking_sq_ += e * e;
    ++cop_tracking_samples_;
    cop_tracking_errors_.push_back(e);
  }
  const double margin_now = cop_valid && support.size() >= 3 ? SignedDistanceToPolygon(ConvexHull(support), cop)
                                                             : std::numeric_limits<double>::quiet_NaN();
  trace_.push_back({t, com, cop, cop_valid, dcm, feet[0], feet[1], margin_now, controller_row_});
  if (!controller_row_.empty() && !options_.out_dir.empty()) {
    if (controller_csv_ == nullptr) {
      controller_csv_ = std::fopen((options_.out_dir + "/controller.csv").c_str(), "w");
      if (controller_csv_ == nullptr) throw std::runtime_error("cannot write " + options_.out_dir + "/controller.csv");
      std::fprintf(controller_csv_, "t_s");
      controller_columns_.clear();
      for (const auto& [name, value] : controller_row_) {
        std::fprintf(controller_csv_, ",%s", name.c_str());
        controller_columns_.push_back(name);
      }
      std::fprintf(controller_csv_, "\n");
    }
    WriteControllerRow(t);
  }
  if (csv_ != nullptr) {
    const FootContact l = world_->FootWrench(sole_frames_[0]), r = world_->FootWrench(sole_frames_[1]);
    const double roll = std::atan2(R(2, 1), R(2, 2)), pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
    auto joint = [&](const char* name) {
      for (int k = 0; k < model_.num_joints(); ++k) {
        if (model_.bodies[static_cast<size_t>(model_.joint_bodies[static_cast<size_t>(k)])].joint_name == name) return k;
      }
      return 0;
    };
    const auto lk = static_cast<size_t>(joint("l_knee_pitch")), rk = static_cast<size_t>(joint("r_knee_pitch"));
    const auto la = static_cast<size_t>(joint("l_ankle_pitch"));
    std::fprintf(csv_, "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.3f,%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.3f,%.6f,%.3f,%.3f,%u,%.6f,%.6f,%.6f,%.6f",
                 t, com.x(), com.y(), com.z(), cop.x(), cop.y(), dcm.x(), dcm.y(), p_base.z(), roll, pitch, l.force_W.z(), r.force_W.z(),
                 feet[0].x(), feet[0].y(), feet[1].x(), feet[1].y(), q_[lk], actuators_[lk].JointTorqueNm(), q_[rk],
                 actuators_[rk].JointTorqueNm(), actuators_[la].JointTorqueNm(),
                 cycle_->Statistics().states_rejected.Rejected(), foot_cop[0].x(), foot_cop[0].y(), foot_cop[1].x(),
                 foot_cop[1].y());
    // The soles' contacts and roll, the ankle rolls, and the balance board's
    // plank (hinge angle and rate; its roll and pitch in the world, which the
    // hinge holds to one axis): what a sole stands on and what it is given.
    const auto lr = static_cast<size_t>(joint("l_ankle_roll")), rr = static_cast<size_t>(joint("r_ankle_roll"));
    double board_angle = 0.0, board_rate = 0.0;
    Eigen::Matrix3d R_Wb = Eigen::Matrix3d::Identity();
    Eigen::Vector3d w_Wb = Eigen::Vector3d::Zero();
    world_->BoardState(board_angle, board_rate, R_Wb, w_Wb);
    std::fprintf(csv_, ",%d,%d,%.6f,%.6f,%.6f,%.3f,%.6f,%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f",
                 l.contacts, r.contacts,
                 sole_roll[0], sole_roll[1], q_[lr], actuators_[lr].JointTorqueNm(), q_[rr],
                 actuators_[rr].JointTorqueNm(), board_angle, board_rate, std::atan2(R_Wb(2, 1), R_Wb(2, 2)),
                 -std::asin(std::clamp(R_Wb(2, 0), -1.0, 1.0)), w_Wb.x(), sole_pitch[0], sole_pitch[1]);
    const auto lh = static_cast<size_t>(joint("l_hip_pitch"));
    std::fprintf(csv_, ",%.3f,%.3f,%.3f,%.3f,%.6f,%.6f,%.6f\n", actuators_[lh].JointTorqueNm(),
                 boards_[FlatIndex("l_hip_pitch")].board.DesiredTorqueNm(), boards_[FlatIndex("l_knee_pitch")].board.DesiredTorqueNm(),
                 boards_[FlatIndex("l_ankle_pitch")].board.DesiredTorqueNm(), q_[la], yaw_feet[0], yaw_feet[1]);
  }
}

void Simulation::WriteControllerRow(double t) {
  std::fprintf(controller_csv_, "%.4f", t);
  const bool same_layout =
      controller_row_.size() == controller_columns_.size() &&
      std::equal(controller_row_.begin(), controller_row_.end(), controller_columns_.begin(),
                 [](const std::pair<std::string, double>& cell, const std::string& name) { return cell.first == name; });
  if (same_layout) {
    for (const auto& [name, value] : controller_row_) std::fprintf(controller_csv_, ",%.6g", value);
  } else {
    // The header's columns by name, so a value never lands under another
    // column's name.
    for (const std::string& column : controller_columns_) {
      const auto cell = std::find_if(controller_row_.begin(), controller_row_.end(),
                                     [&](const std::pair<std::string, double>& c) { return c.first == column; });
      if (cell != controller_row_.end()) {
        std::fprintf(controller_csv_, ",%.6g", cell->second);
      } else {
        std::fprintf(controller_csv_, ",nan");
      }
    }
    for (const auto& [name, value] : controller_row_) {
      if (std::find(controller_columns_.begin(), controller_columns_.end(), name) == controller_columns_.end()) {
        ++summary_.controller_log_columns_dropped;
      }
    }
  }
  std::fprintf(controller_csv_, "\n");
}

const SimulationSummary& Simulation::Finish() {
  if (finished_) return summary_;
  finished_ = true;
  summary_.simulated_s = TimeS();
  if (qp_reports_written_ < options_.qp_report_times_s.size()) {
    std::fprintf(stderr, "wbc-sim: %zu QP report time(s) from %.3f s on are past the run's end (%.3f s): not written\n",
                 options_.qp_report_times_s.size() - qp_reports_written_,
                 options_.qp_report_times_s[qp_reports_written_], TimeS());
  }
  summary_.com_error_rms_m = com_samples_ > 0 ? std::sqrt(com_err_sq_ / static_cast<double>(com_samples_)) : 0.0;
  summary_.dcm_error_rms_m = com_samples_ > 0 ? std::sqrt(dcm_err_sq_ / static_cast<double>(com_samples_)) : 0.0;
  summary_.cop_error_rms_m = cop_samples_ > 0 ? std::sqrt(cop_err_sq_ / static_cast<double>(cop_samples_)) : 0.0;
  summary_.cop_tracking_error_rms_m =
      cop_tracking_samples_ > 0 ? std::sqrt(cop_tracking_sq_ / static_cast<double>(cop_tracking_samples_)) : 0.0;
  summary_.cop_tracking_error_p95_m = NearestRankPercentile(cop_tracking_errors_, 0.95);
  summary_.cop_tracking_error_p99_m = NearestRankPercentile(cop_tracking_errors_, 0.99);
  if (!std::isfinite(summary_.cop_margin_min_m)) summary_.cop_margin_min_m = 0.0;
  for (auto& bus : buses_) {
    summary_.bus_load.push_back(bus->Load().Load());
    summary_.frames_on_bus += bus->Load().frames;
  }
  const central::CentralStatistics& cs = cycle_->Statistics();
  summary_.central_cycles = cs.cycles;
  summary_.states_rejected_central = cs.states_rejected.Rejected();
  summary_.sensor_frames_accepted_central = cs.sensor_frames_accepted;
  summary_.sensor_frames_rejected_central = cs.sensor_frames_rejected.Rejected();
  for (uint8_t r = 1; r < protocol::kSensorDecodeResultCount; ++r) {
    const uint32_t n = cs.sensor_frames_rejected.by_reason[r];
    if (n > 0) {
      summary_.sensor_rejections.emplace_back(protocol::SensorDecodeResultName(static_cast<protocol::SensorDecodeResult>(r)), n);
    }
  }
  summary_.send_failures = cs.send_failures;
  summary_.reply_deadline_misses = cycle_->Monitor().MissedReplies();
  if (options_.controller_statistics && custom_controller_) {
    options_.controller_statistics(*custom_controller_, summary_.controller_statistics);
  }
  if (options_.teleop_statistics && custom_controller_) {
    options_.teleop_statistics(*custom_controller_, summary_.teleop_statistics);
  }
  for (const VirtualBoard& b : boards_) {
    summary_.commands_rejected_boards += b.board.Counters().rejected.Rejected();
    summary_.board_timeouts += b.board.Counters().timeouts;
  }
  if (csv_ != nullptr) {
    std::fclose(csv_);
    csv_ = nullptr;
  }
  if (controller_csv_ != nullptr) {
    std::fclose(controller_csv_);
    controller_csv_ = nullptr;
  }
  captures_.clear();  // flush and close the capture files
  if (!options_.out_dir.empty()) {
    WriteSummaryJson(options_.out_dir + "/summary.json", summary_);
    WritePlots(options_.out_dir, trace_, 0.24, 0.12);
    WriteControllerPlots(options_.out_dir, trace_);
  }
  return summary_;
}

}  // namespace wbc::sim
