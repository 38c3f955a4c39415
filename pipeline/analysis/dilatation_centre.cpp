#include "analysis/dilatation_centre.hpp"

#include <cmath>
#include <numbers>

namespace gp::analysis {

double dilatation_centre_stress(double r, double h, double strength) {
  if (!(std::isfinite(r) && std::isfinite(h) && std::isfinite(strength)))
    throw AnalysisError("centre of dilatation: non-finite argument");
  if (!(h > 0.0)) throw AnalysisError("centre of dilatation: depth h must be positive");
  const double rho2 = h * h + r * r;
  return strength * (2.0 * h * h - r * r) / (4.0 * std::numbers::pi * rho2 * rho2 * std::sqrt(rho2));
}

Profile dilatation_centre_profile(const std::vector<double>& x, double h, double strength) {
  Profile model{x, std::vector<double>(x.size()), {}};
  for (std::size_t i = 0; i < x.size(); ++i) model.value[i] = dilatation_centre_stress(x[i], h, strength);
  return model;
}

}  // namespace gp::analysis
