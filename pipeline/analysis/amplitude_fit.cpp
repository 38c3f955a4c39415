#include "analysis/amplitude_fit.hpp"

#include <cmath>

namespace gp::analysis {

AmplitudeFit fit_amplitude(const Profile& data, const std::vector<double>& model) {
  validate_profile(data, 3, "amplitude fit");
  const std::size_t n = data.x.size();
  if (model.size() != n) throw AnalysisError("amplitude fit: the model has a different number of samples");
  double ym = 0, mm = 0, mean = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(model[i])) throw AnalysisError("amplitude fit: the model is not finite");
    ym += data.value[i] * model[i];
    mm += model[i] * model[i];
    mean += data.value[i];
  }
  if (!(mm > 0)) throw AnalysisError("amplitude fit: the model vanishes on every sample");
  mean /= static_cast<double>(n);
  AmplitudeFit fit;
  fit.amplitude = ym / mm;
  double residual = 0, total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = data.value[i] - fit.amplitude * model[i];
    residual += r * r;
    total += (data.value[i] - mean) * (data.value[i] - mean);
  }
  if (!(total > 0)) throw AnalysisError("amplitude fit: the data are flat");
  fit.r_squared = 1.0 - residual / total;
  fit.amplitude_error = std::sqrt(residual / static_cast<double>(n - 1) / mm);
  return fit;
}

}  // namespace gp::analysis
