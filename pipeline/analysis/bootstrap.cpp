#include "analysis/bootstrap.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/error.hpp"
#include "kernels/core/parallel.hpp"
#include "kernels/core/random.hpp"

namespace gp::analysis {
namespace {

// Quantile q of ascending values by linear interpolation between order statistics.
double quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

std::vector<Interval> bootstrap_intervals(
    std::size_t n, std::size_t resamples, std::uint64_t seed, std::size_t k,
    const std::function<std::vector<double>(const std::vector<std::size_t>&)>& statistic, double confidence) {
  if (n == 0 || resamples == 0) throw AnalysisError("bootstrap: needs realisations and resamples");
  if (!(confidence > 0.0 && confidence < 1.0)) throw AnalysisError("bootstrap: confidence must lie in (0, 1)");
  std::vector<std::vector<std::size_t>> draws(resamples, std::vector<std::size_t>(n));
  Rng rng(seed);
  for (auto& d : draws)
    for (std::size_t& i : d) i = static_cast<std::size_t>(uniform_index(rng, n));
  std::vector<std::vector<double>> values(resamples);
  for_each_block(resamples, [&](std::size_t b) { values[b] = statistic(draws[b]); });
  std::vector<Interval> out(k);
  for (std::size_t j = 0; j < k; ++j) {
    std::vector<double> v;
    for (const auto& row : values) {
      if (row.size() != k) throw AnalysisError("bootstrap: the statistic returned the wrong number of features");
      if (std::isfinite(row[j])) v.push_back(row[j]);
    }
    out[j].defined = static_cast<double>(v.size()) / static_cast<double>(resamples);
    if (out[j].defined < bootstrap_min_defined) continue;
    std::sort(v.begin(), v.end());
    out[j].lo = quantile(v, 0.5 * (1.0 - confidence));
    out[j].hi = quantile(v, 0.5 * (1.0 + confidence));
  }
  return out;
}

}  // namespace gp::analysis
