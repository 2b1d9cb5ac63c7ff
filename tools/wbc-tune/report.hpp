#pragma once
// What wbc-tune writes into its output folder (docs/tuning.md):
// front.csv, front.svg, best_<k>.yaml, best.yaml and report.md.
#include <string>
#include <vector>

#include "tools/wbc-tune/tuner.hpp"
#include "tools/wbc-tune/tuning_file.hpp"

namespace wbc::tune {

class ControllerTemplate;

/// front.csv: one row per front member (rank in the front, objectives,
/// natural parameter values), numbers with 17 significant digits.
void WriteFrontCsv(const std::string& path, const TuningSpec& spec, const ControllerTemplate& controller,
                   const TuningState& state, const std::vector<size_t>& front);
/// front.svg: objectives 0 and 1 of the population (grey), the front (red,
/// joined) and the starting configuration (blue square) when evaluated.
void WriteFrontSvg(const std::string& path, const TuningSpec& spec, const TuningState& state,
                   const std::vector<size_t>& front);
/// The front member chosen for best.yaml: among the members that dominate
/// the starting configuration (all of the front when none does), the
/// smallest sum of objectives, each divided by the starting configuration's
/// (by the front's spread when there is no default or it is 0).
size_t ChooseCompromise(const TuningState& state, const std::vector<size_t>& front);

/// How the tuned configuration's objectives compare with the default's, for
/// report.md: "scores the same as the default" (the optimiser found nothing
/// better to choose), "dominates the default (...)", "is dominated by the
/// default" or "trades one objective against another with the default".
std::string VerdictAgainstDefault(const std::vector<double>& f_tuned, const std::vector<double>& f_default);

}  // namespace wbc::tune
