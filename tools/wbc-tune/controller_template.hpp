#pragma once
// The controller configuration as a function of a decision vector: the
// starting controller YAML (boards/default_robot/controller.yaml) with the
// tuning file's parameters set at their paths, emitted as a complete file
// that wbc-sim --controller-config and the firmware's loader read directly.
//
// Decision vector layout (pagmo's convention: integer components last):
// the real parameters in file order (log10 of the value where scale: log),
// then the integer and level parameters in file order (a level parameter's
// component is the index into its `levels` list).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "tools/wbc-tune/tuning_file.hpp"

namespace wbc::tune {

class ControllerTemplate {
 public:
  /// Loads spec.controller_yaml and resolves every parameter path in it;
  /// throws TuningError naming the tuning file's line for an unknown path.
  explicit ControllerTemplate(const TuningSpec& spec);

  size_t Dimension() const { return order_.size(); }
  size_t IntegerDimension() const { return integer_count_; }
  std::vector<double> Lower() const;
  std::vector<double> Upper() const;
  /// The parameter at decision component i.
  const Parameter& ParameterAt(size_t i) const { return spec_.parameters[order_[i]]; }
  /// The starting file's values (clipped into the ranges; `clipped` lists
  /// the paths whose value lay outside).
  std::vector<double> DefaultDecision(std::vector<std::string>* clipped = nullptr) const;
  /// Natural value of component i (10^x for log scale; the level, -1 = off).
  double NaturalValue(size_t i, double x) const;
  /// The complete controller YAML for decision vector x.
  std::string Emit(const std::vector<double>& x) const;
  /// Emits the starting values and every parameter at its bounds and loads
  /// each through the project's loader (LoadWholeBodySetup); throws
  /// TuningError "file:line: path: ..." for the first refused one.
  void CheckAgainstLoader(const std::string& scratch_dir) const;
  /// FNV-1a of the starting file's text (hex): a checkpoint records it, so
  /// that a resume on an edited starting configuration is flagged.
  const std::string& BaseFingerprint() const { return fingerprint_; }

 private:
  struct Target {
    YAML::Node parent;  ///< the map holding the leaf (a task for levels)
    std::string leaf;
  };
  Target Resolve(YAML::Node root, const Parameter& p) const;
  void SetValue(YAML::Node root, const Parameter& p, double natural) const;

  TuningSpec spec_;
  YAML::Node base_;
  std::vector<size_t> order_;  ///< decision component -> spec_.parameters index
  size_t integer_count_ = 0;
  std::string fingerprint_;
};

/// Loads `yaml_text` (written to `path`) through LoadWholeBodySetup; the
/// loader's error, or empty when it loads.
std::string LoadThroughProjectLoader(const std::string& yaml_text, const std::string& path);

}  // namespace wbc::tune
