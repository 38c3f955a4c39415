#include "figures/figure_models.hpp"

#include <cmath>

#include "analysis/boussinesq.hpp"
#include "analysis/dilatation_centre.hpp"
#include "figures/figure_common.hpp"

namespace gp::figures::detail {

std::vector<ModelCurve> isotropic_models(const std::vector<double>& x, const DepthSummary& d, double force) {
  const double h = d.depth, to_rescaled = h * h / force;
  const double baseline = std::isfinite(d.features.baseline) ? d.features.baseline : 0.0;
  std::vector<ModelCurve> out;
  ModelCurve fixed{Model::boussinesq_at_force, "Boussinesq, amplitude F", analysis::boussinesq_profile(x, h, force).value};
  for (double& v : fixed.rescaled) v *= to_rescaled;
  out.push_back(std::move(fixed));
  if (const double a = d.boussinesq.amplitude; std::isfinite(a)) {
    ModelCurve fitted{Model::boussinesq_fitted, "Boussinesq, fitted amplitude " + number_token(a) + " F",
                      analysis::boussinesq_profile(x, h, a * force).value};
    for (double& v : fitted.rescaled) v = baseline + v * to_rescaled;
    out.push_back(std::move(fitted));
  }
  if (const double m = d.dilatation.amplitude; std::isfinite(m)) {
    ModelCurve fitted{Model::dilatation_fitted, "centre of dilatation, fitted M = " + number_token(m) + " F d",
                      analysis::dilatation_centre_profile(x, h, m * force).value};
    for (double& v : fitted.rescaled) v = baseline + v * to_rescaled;
    out.push_back(std::move(fitted));
  }
  return out;
}

}  // namespace gp::figures::detail
