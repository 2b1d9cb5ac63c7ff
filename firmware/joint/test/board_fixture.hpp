#pragma once
// A joint board closed on the series-elastic plant, at the board's rate, with
// commands going through real encoded frames: shared by the joint-firmware tests.
#include "firmware/joint/joint_board.hpp"
#include "host_sim/plant/series_elastic_plant.hpp"

namespace wbc::firmware::testing {

struct ClosedLoop {
  explicit ClosedLoop(const JointBoardConfig& board_config, const sim::SeriesElasticParameters<double>& plant_parameters)
      : config(board_config), plant(plant_parameters) {}

  hal::JointSensorSample Sample() const {
    const auto& x = plant.State();
    hal::JointSensorSample s;
    s.joint_position_rad = static_cast<float>(x.joint_angle_rad);
    s.joint_velocity_rad_per_s = static_cast<float>(x.joint_velocity_rad_per_s);
    s.motor_position_rad = static_cast<float>(x.motor_angle_rad);
    s.motor_velocity_rad_per_s = static_cast<float>(x.motor_velocity_rad_per_s);
    s.spring_deflection_rad = static_cast<float>(plant.SpringDeflectionRad());
    s.temperature_C = 40.0f;
    return s;
  }
  void SendCommand(const hal::JointCommand& command) {
    hal::CanFrame frame;
    (void)protocol::EncodeJointCommand(command, counter, config.command_id, frame);
    counter = static_cast<uint8_t>((counter + 1) & 0xF);
    board.OnCommandFrame(frame);
  }
  /// One tick: board on the current sample, then the plant over one period.
  hal::ActuatorCommand Tick(double external_torque_Nm = 0.0) {
    hal::CanFrame state;
    bool state_due = false;
    const hal::ActuatorCommand out = board.Tick(Sample(), state, state_due);
    if (state_due) ++states_sent;
    plant.Step(1.0 / config.loop_rate_hz, out.enabled ? out.motor_torque_Nm : 0.0, external_torque_Nm, 2);
    return out;
  }

  JointBoardConfig config;
  JointBoard board;
  sim::SeriesElasticPlant<double> plant;
  uint8_t counter = 0;
  int states_sent = 0;
};

}  // namespace wbc::firmware::testing
