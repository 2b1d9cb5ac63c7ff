#pragma once
// Reads the `can:` section of a robot configuration file (host tools).
// Schema (all rates in Hz, times in microseconds, identifiers as integers,
// hex allowed):
//   can:
//     format: native            # native (CAN FD, 12-byte frames) or mit
//     utilization_limit: 0.75   # the schedule check refuses a busier bus
//     board_period_us: 100      # joint boards reply within one period
//     buses:
//       - name: can0
//         nominal_bitrate: 1000000
//         data_bitrate: 5000000
//         rate_hz: 1000
//         send_jitter_us: 20
//         joints:
//           - {name: l_hip_yaw, command_id: 0x101, state_id: 0x181}
//           - name: l_knee_pitch
//             command_id: 0x104
//             state_id: 0x184
//             mit_ranges: {position: [-12.5, 12.5], velocity: [-65, 65], kp: [0, 500], kd: [0, 5], torque: [-18, 18]}
#include <string>

#include "firmware/protocol/can_config.hpp"

namespace wbc::protocol {

/// Parses and validates; on failure returns false with the reason in `error`
/// (file, key and problem).
bool LoadCanConfig(const std::string& path, CanConfig& config, std::string& error);
bool ParseCanConfig(const std::string& yaml_text, CanConfig& config, std::string& error);

}  // namespace wbc::protocol
