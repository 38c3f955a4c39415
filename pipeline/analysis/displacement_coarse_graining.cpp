#include "analysis/displacement_coarse_graining.hpp"

#include <cmath>
#include <string>

#include "analysis/error.hpp"

namespace gp::analysis {

std::vector<double> coarse_grain_displacement(const std::vector<double>& positions,
                                              const std::vector<double>& displacement, const std::vector<bool>& use,
                                              double box, double width, const std::vector<std::size_t>& at) {
  const std::size_t n = use.size();
  if (positions.size() != 3 * n || displacement.size() != 3 * n)
    throw AnalysisError("displacement coarse-graining: positions, displacements and the mask differ in size");
  if (!(width > 0) || !(box > 6 * width))
    throw AnalysisError("displacement coarse-graining: needs width > 0 and a box side above 6 widths");
  const double reach2 = 9 * width * width;
  auto image = [box](double d) { return d - box * std::floor(d / box + 0.5); };
  std::vector<double> out;
  out.reserve(3 * at.size());
  for (std::size_t i : at) {
    if (i >= n) throw AnalysisError("displacement coarse-graining: particle index out of range");
    double sum[3] = {0, 0, 0}, weight = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (!use[j]) continue;
      const double dx = image(positions[3 * j] - positions[3 * i]);
      const double dy = image(positions[3 * j + 1] - positions[3 * i + 1]);
      const double dz = image(positions[3 * j + 2] - positions[3 * i + 2]);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= reach2) continue;
      const double g = std::exp(-r2 / (2 * width * width));
      for (int c = 0; c < 3; ++c) sum[c] += g * displacement[3 * j + c];
      weight += g;
    }
    if (!(weight > 0))
      throw AnalysisError("displacement coarse-graining: particle " + std::to_string(i) + " has no particle within 3 w");
    for (int c = 0; c < 3; ++c) out.push_back(sum[c] / weight);
  }
  return out;
}

}  // namespace gp::analysis
