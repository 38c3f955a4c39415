#pragma once
// Percentile bootstrap over realisations: confidence intervals of any ensemble feature, by
// recomputing it from resampled sets of realisations (drawn with replacement, as many as there
// are). Deterministic: the index sets are drawn in order from one std::mt19937_64 stream with
// the given seed (kernels/core/random.hpp's rejection map), and each resample's statistic is
// computed independently (in parallel, each writing its own slot), so the result does not
// depend on the thread count.
//
// Percentile interval at confidence c: the (1 - c)/2 and (1 + c)/2 quantiles (linear
// interpolation between order statistics) of the resampled values in which the statistic is
// defined. A feature undefined in more than half the resamples gets no interval (NaN); the
// fraction is reported. With few realisations the percentile interval under-covers (measured
// in docs/analysis.md, "Bootstrap": about 0.85 at n = 5 for a nominal 0.95 on a mean).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace gp::analysis {

inline constexpr double bootstrap_confidence = 0.95;
inline constexpr double bootstrap_min_defined = 0.5;

struct Interval {
  double lo = NAN, hi = NAN;  // percentile bounds, unit of the feature
  double defined = 0.0;       // fraction of the resamples in which the feature existed
};

// statistic(indices): the k features of the realisations `indices` (n of them, with
// repetitions), NaN where a feature does not exist for that set. Must be safe to call
// concurrently. Throws AnalysisError for n = 0, resamples = 0 or a statistic of the wrong size.
std::vector<Interval> bootstrap_intervals(
    std::size_t n, std::size_t resamples, std::uint64_t seed, std::size_t k,
    const std::function<std::vector<double>(const std::vector<std::size_t>&)>& statistic,
    double confidence = bootstrap_confidence);

}  // namespace gp::analysis
