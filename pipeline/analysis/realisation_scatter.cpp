#include "analysis/realisation_scatter.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "analysis/error.hpp"

namespace gp::analysis {

ScatterRatio scatter_ratio(const std::vector<std::vector<double>>& profiles) {
  const std::size_t n = profiles.size();
  if (n < 2) throw AnalysisError("scatter ratio: needs at least 2 realisations, got " + std::to_string(n));
  const std::size_t k = profiles.front().size();
  for (const auto& p : profiles)
    if (p.size() != k) throw AnalysisError("scatter ratio: profiles of different lengths");
  double sum_mean2 = 0, sum_var = 0;
  std::size_t used = 0;
  for (std::size_t i = 0; i < k; ++i) {
    double mean = 0;
    bool defined = true;
    for (const auto& p : profiles) {
      defined = defined && std::isfinite(p[i]);
      mean += p[i];
    }
    if (!defined) continue;
    mean /= static_cast<double>(n);
    double var = 0;
    for (const auto& p : profiles) var += (p[i] - mean) * (p[i] - mean);
    var /= static_cast<double>(n - 1);
    sum_mean2 += mean * mean;
    sum_var += var;
    ++used;
  }
  if (used == 0) throw AnalysisError("scatter ratio: no sample is defined in every realisation");
  ScatterRatio out;
  out.samples = used;
  out.scatter = std::sqrt(sum_var / static_cast<double>(used));
  const double signal2 = sum_mean2 / static_cast<double>(used) - out.scatter * out.scatter / static_cast<double>(n);
  out.signal = signal2 > 0 ? std::sqrt(signal2) : 0.0;
  out.ratio = out.signal > 0 ? out.scatter / out.signal : std::numeric_limits<double>::infinity();
  return out;
}

double scale_where_ratio_reaches_one(const std::vector<double>& scales, const std::vector<double>& ratio) {
  if (scales.size() != ratio.size() || scales.empty())
    throw AnalysisError("ratio crossing: scales and ratios differ in size or are empty");
  if (!(ratio.front() > 1)) return NAN;
  for (std::size_t i = 1; i < scales.size(); ++i)
    if (ratio[i] <= 1) {
      if (!std::isfinite(ratio[i - 1])) return scales[i];
      const double t = (ratio[i - 1] - 1) / (ratio[i - 1] - ratio[i]);
      return scales[i - 1] + t * (scales[i] - scales[i - 1]);
    }
  return NAN;
}

}  // namespace gp::analysis
