#include "analysis/fits.hpp"

#include <cmath>
#include <string>

#include "analysis/least_squares.hpp"
#include "analysis/student_t.hpp"

namespace gp::analysis {

LineFit fit_line(const Profile& data) {
  validate_profile(data, 3, "line fit");
  const std::size_t m = data.x.size();
  const Eigen::VectorXd inv_err = inverse_errors(data.error, m);
  Eigen::MatrixXd J(m, 2);
  Eigen::VectorXd y(m);
  for (std::size_t i = 0; i < m; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    J(k, 0) = inv_err[k];
    J(k, 1) = inv_err[k] * data.x[i];
    y[k] = inv_err[k] * data.value[i];
  }
  const Eigen::Vector2d beta = J.colPivHouseholderQr().solve(y);
  const Eigen::VectorXd residual = J * beta - y;
  // Distinct x (validated) make the two columns independent, so the errors always exist.
  const Eigen::VectorXd se = *standard_errors(J, residual);
  return LineFit{beta[0], beta[1], se[0], se[1], residual.norm(), m - 2};
}

PowerLawFit fit_power_law(const Profile& data) {
  validate_profile(data, 3, "power-law fit");
  Profile logs;
  logs.x.reserve(data.x.size());
  logs.value.reserve(data.x.size());
  for (std::size_t i = 0; i < data.x.size(); ++i) {
    if (!(data.x[i] > 0.0 && data.value[i] > 0.0))
      throw AnalysisError("power-law fit: sample " + std::to_string(i) +
                          " has h <= 0 or y <= 0, which has no logarithm");
    logs.x.push_back(std::log(data.x[i]));
    logs.value.push_back(std::log(data.value[i]));
    if (!data.error.empty()) logs.error.push_back(data.error[i] / data.value[i]);
  }
  const LineFit line = fit_line(logs);
  const double prefactor = std::exp(line.intercept);
  return PowerLawFit{prefactor,        line.slope,         prefactor * line.intercept_error,
                     line.slope_error, line.residual_norm, line.dof};
}

ExponentTest test_exponent(const PowerLawFit& fit, double target) {
  ExponentTest out;
  out.target = target;
  out.dof = fit.dof;
  if (fit.dof == 0 || !std::isfinite(fit.exponent) || !std::isfinite(fit.exponent_error) || fit.exponent_error < 0.0)
    return out;
  const double gap = fit.exponent - target;
  if (fit.exponent_error == 0.0) {
    out.t = std::abs(gap) <= 1e-9 ? 0.0 : std::copysign(INFINITY, gap);
  } else {
    out.t = gap / fit.exponent_error;
  }
  out.p_value = student_t_two_sided_p(out.t, fit.dof);
  out.verdict = out.p_value < exponent_significance ? "excluded (p < 0.05)" : "consistent with";
  return out;
}

}  // namespace gp::analysis
