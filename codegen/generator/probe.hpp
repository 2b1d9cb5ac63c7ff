#pragma once
// wbc-codegen probe: generates the model, builds a small evaluator against
// it with the host compiler, runs it on a states file and prints its JSON.

#include <string>

#include "codegen/model/robot_model.hpp"

namespace wbc::codegen {

int RunProbe(const RobotModel& model, const std::string& header, const std::string& input_hash,
             const std::string& states_path,
             const std::string& work_dir);

}  // namespace wbc::codegen
