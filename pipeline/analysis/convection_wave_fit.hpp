#pragma once
// Least-squares fits of the convection-wave profile (convection_wave.hpp) to measured stress
// profiles, with Eigen's Levenberg-Marquardt (unsupported/Eigen/NonLinearOptimization) and an
// analytic Jacobian.
//
// - Per depth: c', omega (and optionally A) from one profile at depth h.
// - Global: c' and omega shared by profiles at several depths (the CW form predicts both to be
//   depth independent).
// - Amplitude: fixed at A = F (the paper's normalisation), free (one A for all depths; its
//   ratio to F says how much of the source force the CW form accounts for), or per depth (one
//   A_k each: c', omega then come from the positions and widths of the peaks alone, not from
//   how their heights fall with depth).
// - Scale of the residuals without error bars: raw sigma (which falls as 1/h^2 and weights the
//   depths as h^-4, letting the shallowest decide: the previous global fit), the rescaled
//   profile sigma h^2 / F, or per depth normalised by its own peak height. Per-depth scale with
//   per-depth amplitudes puts the depths on an exactly equal footing: multiplying one depth's
//   data by a constant changes no c', omega.
// - Smoothing: kernel_width w fits the smoothed form (convection_wave.hpp) of a profile
//   coarse-grained with a Gaussian of width w, so that c', omega, A are those of the field.
// - Weighting: residuals are divided by the profile's error bars when it has them (all profiles
//   of a global fit must agree on having them or not), which is per-depth normalised by
//   itself. The positive option keeps the samples above zero (the peaks above the baseline)
//   with weight 1 and drops the rest (tension regions the CW form cannot describe). The peak
//   option multiplies each squared
//   residual by w = (max(y, 0) / y_max)^2, y_max the maximum of that depth's profile: samples near
//   the peak tops dominate, the tails and the negative side dips (which the CW form cannot
//   describe, as the paper notes) count little or nothing. This realises the paper's criterion of
//   matching the peak positions; samples with w = 0 are left out of the fit.
// - Errors: sqrt(diag(s^2 (J^T J)^{-1})) at the optimum, J the Jacobian of the weighted
//   residuals, s^2 = |r|^2 / (m - n) (least_squares.hpp). With peak weights, which are not
//   inverse variances, they are indicative only.
// - Failure: input that cannot be fitted (invalid profile, h <= 0, no positive sample, F <= 0)
//   throws AnalysisError. A fit that stops without meeting a convergence test, or ends where the
//   Jacobian is rank-deficient, returns converged = false, a status naming the reason, NaN
//   standard errors (and a NaN residual norm if LM itself failed); its parameter values are the
//   last iterate, for diagnosis only.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "analysis/profile.hpp"

namespace gp::analysis {

struct DepthProfile {
  double h = 0.0;   // depth below the source, d
  Profile profile;  // x: in-plane distance along the cut, d; value: sigma, k/d
};

enum class CwAmplitude { fixed_by_force, free, per_depth };
enum class CwScale { raw, rescaled, per_depth };
enum class CwWeighting { uniform, peak, positive };

struct CwFitOptions {
  // Start values. FCC bonds leave the source at 45 degrees, putting the peaks near r = h.
  double c_prime_start = 1.0;
  double omega_start = 0.3;  // != 0
  CwAmplitude amplitude = CwAmplitude::fixed_by_force;
  CwWeighting weighting = CwWeighting::uniform;
  CwScale scale = CwScale::raw;  // of the residuals without error bars
  double kernel_width = 0.0;   // d: the Gaussian the profiles were smoothed with, >= 0
  int max_function_evaluations = 2000;  // LM budget; each accepted step costs >= 1 evaluation
  double tolerance = 1e-12;             // LM ftol and xtol (relative)
};

struct CwFit {
  double c_prime = 0.0;        // |c'|: the form is even in c'
  double omega = 0.0;          // |omega|: the form is even in omega
  double amplitude = 0.0;      // A, k d (= F when fixed; NaN with per-depth amplitudes)
  double c_prime_error = 0.0;  // standard errors (dimensionless); NaN when not converged
  double omega_error = 0.0;
  double amplitude_error = 0.0;  // k d; 0 when the amplitude is fixed
  std::vector<double> depth_amplitudes;        // A_k, k d, per-depth amplitudes only
  std::vector<double> depth_amplitude_errors;  // their standard errors
  double residual_norm = 0.0;    // |weighted residual|: k/d without error bars and raw scale,
                                 // else in the residuals' own unit (rescaled, per-depth, chi);
                                 // NaN when the LM iteration did not converge
  std::size_t samples = 0;       // samples entering the fit (after dropping zero weights)
  std::size_t iterations = 0;    // accepted LM steps
  std::size_t evaluations = 0;   // residual evaluations
  bool converged = false;
  std::string status;  // the LM stopping reason, or why the fit is not trusted
};

// One profile at depth h (d), source force F (k d).
CwFit fit_convection_wave(const Profile& profile, double h, double force,
                          const CwFitOptions& options = {});

// Several depths with c', omega (and A, if free) shared.
CwFit fit_convection_wave_global(std::span<const DepthProfile> depths, double force,
                                 const CwFitOptions& options = {});

// Whether the data determine the fit: converged, and both standard errors positive, finite and
// no larger than max(1, |parameter|). A single-peaked cut drives c' -> 0 where omega is free
// (errors of 1e5..1e10, or exactly 0 from a degenerate Jacobian, in the paper run): such a fit
// converges but says nothing, and figures and tables show it as ill-conditioned, not as a value.
bool well_determined(const CwFit& fit);

}  // namespace gp::analysis
