#pragma once
// Puts the whole-body pipeline (firmware/central/whole_body: estimator ->
// whole-body QP with the DCM balance -> joint setpoints) into the
// simulator's controller seam: the factory that builds it for the run, the
// keyframe hook that moves its posture reference and weight split, and the
// statistics that become summary.json's "qp".
#include <string>

#include "control/behaviour/walking_controller.hpp"
#include "host_sim/simulation.hpp"

namespace wbc::sim {

/// Loads `controller_yaml` (controller: and joint_output: sections) now, so
/// a bad file stops before the run; throws std::runtime_error naming the file and key.
void UseWholeBodyController(SimulationOptions& options, const std::string& controller_yaml);

/// The scenario's walk settings over the controller's: each setting the
/// scenario gives replaces that member of `walking`, every other member keeps
/// the controller's value.
void ApplyScenarioWalkSettings(const Scenario& scenario, behaviour::WalkingConfig& walking);

}  // namespace wbc::sim
