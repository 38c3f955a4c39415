#pragma once
// Scaling fits of peak features against depth (the paper's Fig. 4): a line y = a + b h and a
// power law y = A h^p, and a verdict on p: 1 means peak widths and separations grow linearly with
// depth (anisotropic elasticity), 1/2 means diffusive widths (the hyperbolic / convection-
// diffusion picture).
//
// Data come as a Profile with x = depth h (d, strictly ascending), value = the measured quantity
// (W or Delta r_peak, in d) and optional one-sigma errors used as weights 1/error^2. At least 3
// points, so that the residual variance has a degree of freedom. Standard errors follow
// least_squares.hpp: covariance scaled by the residual variance.
#include <cmath>
#include <cstddef>
#include <string>

#include "analysis/profile.hpp"

namespace gp::analysis {

struct LineFit {
  double intercept = 0.0;        // a, unit of value
  double slope = 0.0;            // b, unit of value per d
  double intercept_error = 0.0;  // standard error of a
  double slope_error = 0.0;      // standard error of b
  double residual_norm = 0.0;    // |weighted residual|: unit of value, or chi when errors are given
  std::size_t dof = 0;           // samples - 2
};

// Weighted linear least squares, y = a + b h.
LineFit fit_line(const Profile& data);

struct PowerLawFit {
  double prefactor = 0.0;        // A, unit of value per d^p
  double exponent = 0.0;         // p
  double prefactor_error = 0.0;  // standard error of A (from that of ln A: A * se(ln A))
  double exponent_error = 0.0;   // standard error of p
  double residual_norm = 0.0;    // |weighted residual| of ln y
  std::size_t dof = 0;           // samples - 2
};

// y = A h^p by weighted least squares in log space: ln y = ln A + p ln h, with the error of ln y
// propagated as error / y. Linear in the parameters, so exact data give exact p with no start
// value and no iteration. Requires h > 0 and y > 0.
PowerLawFit fit_power_law(const Profile& data);

// The significance of an exponent against a target (1: elastic-anisotropic, 1/2: hyperbolic):
// t = (p - target) / se(p) against the Student t distribution with the fit's degrees of
// freedom, two-sided. Verdict words, exactly:
//   "consistent with"      p-value >= 0.05;
//   "excluded (p < 0.05)"  p-value < 0.05;
//   "undetermined"         no degree of freedom or no finite standard error.
// An exact fit (se = 0) is consistent when |p - target| <= 1e-9 (a round-off floor), else excluded.
inline constexpr double exponent_significance = 0.05;

struct ExponentTest {
  double target = 0.0;
  double t = NAN;        // (p - target) / se(p)
  double p_value = NAN;  // two-sided, t distribution with dof degrees of freedom
  std::size_t dof = 0;
  std::string verdict = "undetermined";
};

ExponentTest test_exponent(const PowerLawFit& fit, double target);

}  // namespace gp::analysis
