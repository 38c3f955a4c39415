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
  std::size_t depth;  // index of its profile, for per-depth amplitudes
  double target;      // y / F
  double factor;      // sqrt(weight) / (scale / F): the error bar, or the depth's scale (raw:
                      // F, rescaled: F / h^2, per-depth: its peak height)
};

// Residuals for Eigen's LevenbergMarquardt. Parameters: c', omega, then the amplitudes as
// a = A / F (order one, so the LM step and its scaling see comparable parameters): none
// (fixed by F), one (free) or one per depth.
struct CwResiduals {
  const std::vector<Sample>& samples;
  CwAmplitude mode;
  double kernel_width;

  int values() const { return static_cast<int>(samples.size()); }

  // The column of sample s's amplitude, or -1 when it is fixed.
  Eigen::Index amplitude_column(const Sample& s) const {
    if (mode == CwAmplitude::fixed_by_force) return -1;
    return mode == CwAmplitude::free ? 2 : 2 + static_cast<Eigen::Index>(s.depth);
  }
  double amplitude(const Eigen::VectorXd& p, const Sample& s) const {
    const Eigen::Index c = amplitude_column(s);
    return c < 0 ? 1.0 : p[c];
  }
  // A non-finite parameter, omega = 0 or a zero amplitude is outside the model: -1 asks LM to
  // stop ("UserAsked").
  bool usable(const Eigen::VectorXd& p) const {
    if (!p.allFinite() || p[1] == 0.0) return false;
    for (Eigen::Index c = 2; c < p.size(); ++c)
      if (p[c] == 0.0) return false;
    return true;
  }

  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& f) const {
    if (!usable(p)) return -1;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Sample& s = samples[i];
      f[static_cast<Eigen::Index>(i)] =
          s.factor * (convection_wave_stress(s.r, s.h, amplitude(p, s), p[0], p[1], kernel_width) - s.target);
    }
    return 0;
  }

  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& J) const {
    if (!usable(p)) return -1;
    J.setZero();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Sample& s = samples[i];
      const auto k = static_cast<Eigen::Index>(i);
      const ConvectionWaveGradient g = convection_wave_gradient(s.r, s.h, amplitude(p, s), p[0], p[1], kernel_width);
      J(k, 0) = s.factor * g.d_c_prime;
      J(k, 1) = s.factor * g.d_omega;
      if (const Eigen::Index c = amplitude_column(s); c >= 0) J(k, c) = s.factor * g.d_amplitude;
    }
    return 0;
  }
};

std::vector<Sample> collect_samples(std::span<const DepthProfile> depths, double force, const CwFitOptions& o) {
  if (depths.empty()) throw AnalysisError("convection-wave fit: no profiles given");
  const bool with_errors = !depths.front().profile.error.empty();
  std::vector<Sample> samples;
  for (std::size_t k = 0; k < depths.size(); ++k) {
    const DepthProfile& d = depths[k];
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
    // Without error bars the residual is in units of F (raw sigma), of F / h^2 (the rescaled
    // profile) or of the depth's own peak height (per-depth normalised); with them, in units
    // of the error, which is per-depth normalised by itself.
    const double scale = o.scale == CwScale::raw ? 1.0 : o.scale == CwScale::rescaled ? d.h * d.h : force / y_max;
    for (std::size_t i = 0; i < d.profile.x.size(); ++i) {
      const double y = d.profile.value[i];
      const double sqrt_w = o.weighting == CwWeighting::peak       ? std::max(y, 0.0) / y_max
                            : o.weighting == CwWeighting::positive ? (y > 0.0 ? 1.0 : 0.0)
                                                                   : 1.0;
      if (sqrt_w == 0.0) continue;
      const double factor = with_errors ? force * inv_err[static_cast<Eigen::Index>(i)] : scale;
      samples.push_back(Sample{d.profile.x[i], d.h, k, y / force, sqrt_w * factor});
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

  if (!(options.kernel_width >= 0.0 && std::isfinite(options.kernel_width)))
    throw AnalysisError("convection-wave fit: the kernel width must be finite and >= 0");
  const std::vector<Sample> samples = collect_samples(depths, force, options);
  const Eigen::Index amplitudes = options.amplitude == CwAmplitude::fixed_by_force ? 0
                                  : options.amplitude == CwAmplitude::free
                                      ? 1
                                      : static_cast<Eigen::Index>(depths.size());
  const Eigen::Index n = 2 + amplitudes;
  if (static_cast<Eigen::Index>(samples.size()) <= n)
    throw AnalysisError("convection-wave fit: fewer samples than parameters + 1 after weighting");

  CwResiduals residuals{samples, options.amplitude, options.kernel_width};
  Eigen::VectorXd p = Eigen::VectorXd::Ones(n);
  p[0] = options.c_prime_start;
  p[1] = options.omega_start;

  Eigen::LevenbergMarquardt<CwResiduals> lm(residuals);
  lm.parameters.maxfev = options.max_function_evaluations;
  lm.parameters.ftol = options.tolerance;
  lm.parameters.xtol = options.tolerance;
  const auto status = lm.minimize(p);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  CwFit fit;
  fit.samples = samples.size();
  fit.iterations = lm.iter > 0 ? static_cast<std::size_t>(lm.iter - 1) : 0;
  fit.evaluations = static_cast<std::size_t>(lm.nfev);
  fit.converged = is_converged(status);
  fit.status = describe(status);
  fit.c_prime = std::abs(p[0]);
  fit.omega = std::abs(p[1]);
  fit.amplitude = options.amplitude == CwAmplitude::per_depth ? nan : force * (amplitudes ? p[2] : 1.0);
  if (options.amplitude == CwAmplitude::per_depth)
    for (Eigen::Index c = 2; c < n; ++c) fit.depth_amplitudes.push_back(force * p[c]);

  fit.c_prime_error = fit.omega_error = nan;
  fit.amplitude_error = options.amplitude == CwAmplitude::fixed_by_force ? 0.0 : nan;
  fit.depth_amplitude_errors.assign(fit.depth_amplitudes.size(), nan);
  fit.residual_norm = nan;
  if (!fit.converged) return fit;

  Eigen::VectorXd r(residuals.values());
  Eigen::MatrixXd J(residuals.values(), n);
  residuals(p, r);
  residuals.df(p, J);
  const bool with_errors = !depths.front().profile.error.empty();
  fit.residual_norm = r.norm() * (with_errors || options.scale != CwScale::raw ? 1.0 : force);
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
  if (options.amplitude == CwAmplitude::free) fit.amplitude_error = force * (*se)[2];
  for (std::size_t k = 0; k < fit.depth_amplitude_errors.size(); ++k)
    fit.depth_amplitude_errors[k] = force * (*se)[2 + static_cast<Eigen::Index>(k)];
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
