#pragma once
// Least-squares fits of the convection-wave profile (convection_wave.hpp) to measured stress
// profiles, with Eigen's Levenberg-Marquardt (unsupported/Eigen/NonLinearOptimization) and an
// analytic Jacobian.
//
// - Per depth: c', omega (and optionally A) from one profile at depth h.
// - Global: c' and omega shared by profiles at several depths (the CW form predicts both to be
//   depth independent), with one amplitude for all depths since the same F drives them.
// - Amplitude: fixed at A = F (the paper's normalisation) or free (A fitted; its ratio to F then
//   says how much of the source force the CW form accounts for).
// - Weighting: residuals are divided by the profile's error bars when it has them (all profiles
//   of a global fit must agree on having them or not). The peak option multiplies each squared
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

#include "analysis/profile.hpp"

namespace gp::analysis {

struct DepthProfile {
  double h = 0.0;   // depth below the source, d
  Profile profile;  // x: in-plane distance along the cut, d; value: sigma, k/d
};

enum class CwAmplitude { fixed_by_force, free };
enum class CwWeighting { uniform, peak };

struct CwFitOptions {
  // Start values. FCC bonds leave the source at 45 degrees, putting the peaks near r = h.
  double c_prime_start = 1.0;
  double omega_start = 0.3;  // != 0
  CwAmplitude amplitude = CwAmplitude::fixed_by_force;
  CwWeighting weighting = CwWeighting::uniform;
  int max_function_evaluations = 2000;  // LM budget; each accepted step costs >= 1 evaluation
  double tolerance = 1e-12;             // LM ftol and xtol (relative)
};

struct CwFit {
  double c_prime = 0.0;        // |c'|: the form is even in c'
  double omega = 0.0;          // |omega|: the form is even in omega
  double amplitude = 0.0;      // A, k d (= F when fixed)
  double c_prime_error = 0.0;  // standard errors (dimensionless); NaN when not converged
  double omega_error = 0.0;
  double amplitude_error = 0.0;  // k d; 0 when the amplitude is fixed
  double residual_norm = 0.0;    // |weighted residual|: k/d without error bars, chi with them;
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
