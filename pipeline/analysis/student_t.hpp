#pragma once
// The Student t distribution, for the significance of fitted exponents against their targets
// with the fit's degrees of freedom (a normal rule on a fit with 1 or 2 degrees of freedom
// overstates the significance several-fold: t = 3.9 is p = 6e-5 for a normal, 0.06 for t_2).
//
// CDF from the regularised incomplete beta function, P(|T| >= t) = I_{nu / (nu + t^2)}(nu/2,
// 1/2), with Eigen's betainc (unsupported/Eigen/SpecialFunctions, a port of Cephes' incbet,
// already a dependency); quantiles by bisection of that CDF. Tested against tabulated values.
#include <cstddef>

namespace gp::analysis {

// Two-sided tail probability P(|T| >= |t|) for nu >= 1 degrees of freedom; 0 for |t| = inf.
// Throws AnalysisError for nu = 0 or a NaN t.
double student_t_two_sided_p(double t, std::size_t nu);

// The t with P(|T| >= t) = 1 - confidence, i.e. the two-sided quantile (confidence in (0, 1)).
double student_t_quantile(double confidence, std::size_t nu);

}  // namespace gp::analysis
