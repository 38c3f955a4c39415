#pragma once
// Wall-clock helpers of the benchmark harnesses that time whole calls themselves rather than
// through Google Benchmark (bench_response, stability_sweep, accuracy_study).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace gp::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Median of repeated timings (NaN for none): robust to the other tenants' bursts.
inline double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace gp::bench
