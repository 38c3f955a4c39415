#include "figures/figure_models.hpp"

#include "analysis/boussinesq.hpp"

namespace gp::figures::detail {

std::vector<ModelCurve> isotropic_models(const std::vector<double>& x, double h, double force) {
  std::vector<ModelCurve> out;
  ModelCurve b{"Boussinesq, amplitude F", analysis::boussinesq_profile(x, h, force).value};
  for (double& v : b.rescaled) v *= h * h / force;
  out.push_back(std::move(b));
  return out;
}

}  // namespace gp::figures::detail
