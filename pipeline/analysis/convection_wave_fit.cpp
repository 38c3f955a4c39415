#include "analysis/convection_wave_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <unsupported/Eigen/NonLinearOptimization>

#include "analysis/convection_wave.hpp"
#include "analysis/least_squares.hpp"

namespace gp::analysis {

namespace {

// One sample in units of F: residual = factor * (model(r, h) / F - target).
struct Sample {
  double r;
  double h;
  double target;  // y / F
  double factor;  // sqrt(weight) / (error / F), or sqrt(weight) without error bars
};

// Residuals for Eigen's LevenbergMarquardt. Parameters: c', omega and, with a free amplitude,
// a = A / F (order one, so the LM step and its scaling see comparable parameters).
struct CwResiduals {
  const std::vector<Sample>& samples;
  bool free_amplitude;

  int values() const { return static_cast<int>(samples.size()); }

  // A non-finite parameter or omega = 0 is outside the model: -1 asks LM to stop ("UserAsked").
  static bool usable(const Eigen::VectorXd& p) { return p.allFinite() && p[1] != 0.0; }
  double amplitude(const Eigen::VectorXd& p) const { return free_amplitude ? p[2] : 1.0; }

  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& f) const {
    if (!usable(p) || amplitude(p) == 0.0) return -1;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Sample& s = samples[i];
      f[static_cast<Eigen::Index>(i)] =
          s.factor * (convection_wave_stress(s.r, s.h, amplitude(p), p[0], p[1]) - s.target);
    }
    return 0;
  }

  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& J) const {
    if (!usable(p) || amplitude(p) == 0.0) return -1;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Sample& s = samples[i];
      const auto k = static_cast<Eigen::Index>(i);
      const ConvectionWaveGradient g = convection_wave_gradient(s.r, s.h, amplitude(p), p[0], p[1]);
      J(k, 0) = s.factor * g.d_c_prime;
      J(k, 1) = s.factor * g.d_omega;
      if (free_amplitude) J(k, 2) = s.factor * g.d_amplitude;
    }
    return 0;
  }
};

std::vector<Sample> collect_samples(std::span<const DepthProfile> depths, double force,
                                    CwWeighting weighting) {
  if (depths.empty()) throw AnalysisError("convection-wave fit: no profiles given");
  const bool with_errors = !depths.front().profile.error.empty();
  std::vector<Sample> samples;
  for (const DepthProfile& d : depths) {
    validate_profile(d.profile, 5, "convection-wave fit");
    if (!(d.h > 0.0 && std::isfinite(d.h)))
      throw AnalysisError("convection-wave fit: depth h must be positive and finite");
    if (d.profile.error.empty() == with_errors)
      throw AnalysisError("convection-wave fit: either all profiles or none must carry errors");
    const double y_max = *std::max_element(d.profile.value.begin(), d.profile.value.end());
    if (!(y_max > 0.0))
      throw AnalysisError("convection-wave fit: the profile at h = " + std::to_string(d.h) +
                          " has no positive value, so there is no peak to fit");
    const Eigen::VectorXd inv_err = inverse_errors(d.profile.error, d.profile.x.size());
    for (std::size_t i = 0; i < d.profile.x.size(); ++i) {
      const double y = d.profile.value[i];
      const double sqrt_w = weighting == CwWeighting::peak ? std::max(y, 0.0) / y_max : 1.0;
      if (sqrt_w == 0.0) continue;
      const double scale = with_errors ? force * inv_err[static_cast<Eigen::Index>(i)] : 1.0;
      samples.push_back(Sample{d.profile.x[i], d.h, y / force, sqrt_w * scale});
    }
  }
  return samples;
}

bool is_converged(Eigen::LevenbergMarquardtSpace::Status status) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (status) {
    case RelativeReductionTooSmall:
    case RelativeErrorTooSmall:
    case RelativeErrorAndReductionTooSmall:
    case CosinusTooSmall:
    // Tolerances below machine precision: the optimum is reached to round-off.
    case FtolTooSmall:
    case XtolTooSmall:
    case GtolTooSmall: return true;
    default: return false;
  }
}

std::string describe(Eigen::LevenbergMarquardtSpace::Status status) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (status) {
    case ImproperInputParameters: return "improper input parameters";
    case RelativeReductionTooSmall:
      return "converged: relative reduction of the residual below ftol";
    case RelativeErrorTooSmall: return "converged: relative change of the parameters below xtol";
    case RelativeErrorAndReductionTooSmall:
      return "converged: residual and parameter changes below tolerance";
    case CosinusTooSmall: return "converged: residual orthogonal to the Jacobian columns";
    case TooManyFunctionEvaluation:
      return "not converged: maximum number of function evaluations reached";
    case FtolTooSmall:
      return "converged: no further reduction of the residual possible (ftol below round-off)";
    case XtolTooSmall:
      return "converged: no further change of the parameters possible (xtol below round-off)";
    case GtolTooSmall: return "converged: gradient below round-off";
    case UserAsked:
      return "not converged: the iteration left the model's domain (omega = 0, A = 0 or "
             "non-finite)";
    default: return "not converged: unexpected Levenberg-Marquardt status";
  }
}

}  // namespace

CwFit fit_convection_wave_global(std::span<const DepthProfile> depths, double force,
                                 const CwFitOptions& options) {
  if (!(force > 0.0 && std::isfinite(force)))
    throw AnalysisError("convection-wave fit: the source force F must be positive and finite");
  if (!(options.omega_start != 0.0 && std::isfinite(options.omega_start) &&
        std::isfinite(options.c_prime_start)))
    throw AnalysisError("convection-wave fit: start values must be finite, omega_start != 0");
  if (options.max_function_evaluations < 1 || !(options.tolerance > 0.0))
    throw AnalysisError("convection-wave fit: needs max_function_evaluations >= 1, tolerance > 0");

  const std::vector<Sample> samples = collect_samples(depths, force, options.weighting);
  const bool free_amplitude = options.amplitude == CwAmplitude::free;
  const Eigen::Index n = free_amplitude ? 3 : 2;
  if (static_cast<Eigen::Index>(samples.size()) <= n)
    throw AnalysisError("convection-wave fit: fewer samples than parameters + 1 after weighting");

  CwResiduals residuals{samples, free_amplitude};
  Eigen::VectorXd p(n);
  p[0] = options.c_prime_start;
  p[1] = options.omega_start;
  if (free_amplitude) p[2] = 1.0;

  Eigen::LevenbergMarquardt<CwResiduals> lm(residuals);
  lm.parameters.maxfev = options.max_function_evaluations;
  lm.parameters.ftol = options.tolerance;
  lm.parameters.xtol = options.tolerance;
  const auto status = lm.minimize(p);

  CwFit fit;
  fit.samples = samples.size();
  fit.iterations = lm.iter > 0 ? static_cast<std::size_t>(lm.iter - 1) : 0;
  fit.evaluations = static_cast<std::size_t>(lm.nfev);
  fit.converged = is_converged(status);
  fit.status = describe(status);
  fit.c_prime = std::abs(p[0]);
  fit.omega = std::abs(p[1]);
  fit.amplitude = force * (free_amplitude ? p[2] : 1.0);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  fit.c_prime_error = fit.omega_error = nan;
  fit.amplitude_error = free_amplitude ? nan : 0.0;
  fit.residual_norm = nan;
  if (!fit.converged) return fit;

  Eigen::VectorXd r(residuals.values());
  Eigen::MatrixXd J(residuals.values(), n);
  residuals(p, r);
  residuals.df(p, J);
  const bool with_errors = !depths.front().profile.error.empty();
  fit.residual_norm = r.norm() * (with_errors ? 1.0 : force);
  const auto se = standard_errors(J, r);
  if (!se) {
    fit.converged = false;
    fit.status =
        "not trusted: the Jacobian is rank-deficient at the end point, so the data do "
        "not determine the parameters";
    return fit;
  }
  fit.c_prime_error = (*se)[0];
  fit.omega_error = (*se)[1];
  if (free_amplitude) fit.amplitude_error = force * (*se)[2];
  return fit;
}

CwFit fit_convection_wave(const Profile& profile, double h, double force,
                          const CwFitOptions& options) {
  const DepthProfile depth{h, profile};
  return fit_convection_wave_global(std::span<const DepthProfile>(&depth, 1), force, options);
}

bool well_determined(const CwFit& fit) {
  auto bounded = [](double value, double error) {
    return error > 0 && error <= std::max(1.0, std::abs(value));  // false for NaN, too
  };
  return fit.converged && bounded(fit.c_prime, fit.c_prime_error) && bounded(fit.omega, fit.omega_error);
}

}  // namespace gp::analysis
