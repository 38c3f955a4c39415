#include "analysis/boussinesq.hpp"

#include <cmath>
#include <numbers>

namespace gp::analysis {

double boussinesq_stress(double r, double h, double force) {
  if (!(std::isfinite(r) && std::isfinite(h) && std::isfinite(force)))
    throw AnalysisError("Boussinesq profile: non-finite argument");
  if (!(h > 0.0)) throw AnalysisError("Boussinesq profile: depth h must be positive");
  const double rho2 = h * h + r * r;
  return 3.0 * force / (2.0 * std::numbers::pi) * h * h * h / (rho2 * rho2 * std::sqrt(rho2));
}

double boussinesq_stress_periodic(double x, double y, double h, double force,
                                  const PeriodicImages& images) {
  const double L = images.box_side;
  if (!(L > 0.0 && std::isfinite(L)) || images.shells < 0)
    throw AnalysisError("Boussinesq images: needs box side L > 0 and shells >= 0");
  if (!(h > 0.0 && h <= 0.5 * L))
    throw AnalysisError("Boussinesq images: depth h must lie in (0, L/2]");
  const int s = images.shells;
  double sum = 0.0;
  for (int n = -s; n <= s; ++n) {
    const double depth = std::abs(h + n * L);
    for (int i = -s; i <= s; ++i)
      for (int j = -s; j <= s; ++j)
        sum += boussinesq_stress(std::hypot(x - i * L, y - j * L), depth, force);
  }
  return sum;
}

Profile boussinesq_profile(const std::vector<double>& x, double h, double force,
                           const std::optional<PeriodicImages>& images) {
  Profile model{x, std::vector<double>(x.size()), {}};
  for (std::size_t i = 0; i < x.size(); ++i)
    model.value[i] = images ? boussinesq_stress_periodic(x[i], 0.0, h, force, *images)
                            : boussinesq_stress(x[i], h, force);
  return model;
}

}  // namespace gp::analysis
