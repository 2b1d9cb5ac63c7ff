#pragma once
// The nearest-rank percentile of a set of samples: the smallest sample with
// at least a fraction p of them at or below it. Host-side measurement of the
// simulator (summary.json's CoP tracking percentiles); a sample, never an
// interpolation, so a percentile is a value the run actually had.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace wbc::sim {

/// p in (0, 1]; 0 for no samples. Reorders samples (nth_element).
inline double NearestRankPercentile(std::vector<double>& samples, double p) {
  if (samples.empty() || !(p > 0.0)) return 0.0;
  const std::size_t n = samples.size();
  const auto rank = static_cast<std::size_t>(std::ceil(std::min(p, 1.0) * static_cast<double>(n)));
  const std::size_t k = std::clamp<std::size_t>(rank, 1, n) - 1;
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k), samples.end());
  return samples[k];
}

}  // namespace wbc::sim
