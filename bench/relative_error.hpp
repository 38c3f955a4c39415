#pragma once
// Relative L2 errors of maps and profiles against a reference, |a - r| / |r| over the pixels
// or points present and finite in both, the norms the benchmark programs report
// (docs/response-benchmarks.md, docs/stability.md, docs/performance.md "Accuracy").
#include <cmath>
#include <cstddef>
#include <map>

#include "kernels/stress/profiles.hpp"
#include "kernels/stress/stress_maps.hpp"

namespace gp::bench {

// Over the pixels of two maps on the same grid; empty (NaN) pixels are skipped.
inline double rel_l2(const StressMap& a, const StressMap& ref) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < ref.value.size(); ++k) {
    if (!std::isfinite(ref.value[k]) || !std::isfinite(a.value[k])) continue;
    const double d = a.value[k] - ref.value[k];
    num += d * d;
    den += ref.value[k] * ref.value[k];
  }
  return std::sqrt(num / den);
}

// Over the points with weight of both profiles, matched by pixel index (centres are integer
// multiples of the pixel, so profiles from boxes of other sizes share them). NaN if none match.
inline double rel_l2(const Profile1D& a, const Profile1D& ref, double pixel) {
  std::map<long, double> r;
  for (std::size_t i = 0; i < ref.x.size(); ++i)
    if (ref.weight[i] > 0 && std::isfinite(ref.value[i])) r[std::lround(ref.x[i] / pixel)] = ref.value[i];
  double num = 0, den = 0;
  std::size_t common = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    if (!(a.weight[i] > 0 && std::isfinite(a.value[i]))) continue;
    const auto it = r.find(std::lround(a.x[i] / pixel));
    if (it == r.end()) continue;
    num += (a.value[i] - it->second) * (a.value[i] - it->second);
    den += it->second * it->second;
    ++common;
  }
  return common == 0 || den == 0 ? NAN : std::sqrt(num / den);
}

}  // namespace gp::bench
