#include "analysis/student_t.hpp"

#include <cmath>

#include <unsupported/Eigen/SpecialFunctions>

#include "analysis/error.hpp"

namespace gp::analysis {

double student_t_two_sided_p(double t, std::size_t nu) {
  if (nu == 0) throw AnalysisError("t distribution: needs at least one degree of freedom");
  if (std::isnan(t)) throw AnalysisError("t distribution: t is NaN");
  if (std::isinf(t)) return 0.0;
  const double n = static_cast<double>(nu);
  return Eigen::numext::betainc(0.5 * n, 0.5, n / (n + t * t));
}

double student_t_quantile(double confidence, std::size_t nu) {
  if (!(confidence > 0.0 && confidence < 1.0)) throw AnalysisError("t quantile: confidence must lie in (0, 1)");
  const double tail = 1.0 - confidence;
  // P(|T| >= t) falls monotonically from 1 at t = 0; bracket, then bisect to round-off.
  double lo = 0.0, hi = 1.0;
  while (student_t_two_sided_p(hi, nu) > tail) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_two_sided_p(mid, nu) > tail ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace gp::analysis
