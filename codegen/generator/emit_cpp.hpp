#pragma once
// Writes the generated model header of a RobotModel: compile-time tables the
// templates in codegen/fixed/ run on. Deterministic output (a test compares
// the checked-in copy byte for byte).

#include <string>

#include "codegen/model/robot_model.hpp"

namespace wbc::codegen {

inline constexpr const char* kGeneratorVersion = "0.1.0";

struct EmitOptions {
  std::string name;        // C++ namespace wbc::robots::<name>, file <name>_model.hpp
  std::string input_hash;  // of the URDF and configuration bytes
  std::string inputs;      // how the inputs are named in the header comment
};

std::string EmitModelHeader(const RobotModel& model, const EmitOptions& options);
/// FNV-1a 64 of the generator version, then each input's bytes, as 16 hex digits.
std::string HashInputs(const std::vector<std::string>& contents);
/// A C++ identifier from a name: other characters become '_'.
std::string Identifier(const std::string& name);

}  // namespace wbc::codegen
