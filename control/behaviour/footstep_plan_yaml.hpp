#pragma once
// Reads a footstep plan from YAML (host tools and the simulator's scenarios;
// not on the controller, which receives plain FootstepPlan data).
//
//   footstep_plan:
//     final_transfer_duration: 1.5          # s, optional (default 1.0)
//     defaults:                             # optional, for every step
//       transfer_duration: 0.7              # s
//       swing_duration: 2.8                 # s
//       swing_apex: 0.09                    # m
//     steps:
//       - foot: left                        # left | right
//         position: [0.175, 0.1, 0.0]       # m, world
//         yaw: 0.0                          # rad; or rpy: [r, p, y]; or quaternion: [x, y, z, w]
//         swing_duration: 1.0               # optional per-step overrides
//
// Every error names the file and the key: "plan.yaml: footstep_plan.steps[2].position: must be [x, y, z]".
#include <string>

#include "control/behaviour/footstep_plan.hpp"

namespace wbc::behaviour {

/// Parses and validates (CheckPlan); false with the reason in `error`.
bool ParseFootstepPlan(const std::string& yaml_text, FootstepPlan& plan, std::string& error);
bool LoadFootstepPlan(const std::string& path, FootstepPlan& plan, std::string& error);

}  // namespace wbc::behaviour
