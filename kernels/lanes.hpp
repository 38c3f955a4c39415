#pragma once
// SIMD lanes for the pair kernels: std::experimental::simd (libstdc++'s Parallelism TS 2), as
// wide as the build's instruction set (2 doubles with SSE, 4 with AVX2, 8 with AVX-512).
//
// Bits: each lane does the IEEE operations the scalar code does, in the same order, and the
// build never contracts a * b + c into an FMA (-ffp-contract=off in CMakeLists.txt). So a
// vector kernel gives the scalar kernel's results to the bit, whatever the lane count: the
// instruction set changes the speed, never the numbers.
//
// The helpers below are overloaded for double and Lanes, so one template body serves both.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <experimental/simd>

namespace gp {

namespace stdx = std::experimental;
using Lanes = stdx::native_simd<double>;
inline constexpr std::size_t lane_count = Lanes::size();

// Lane k holds base[stride * index[k] + offset].
inline Lanes gather(const double* base, const std::uint32_t* index, std::size_t stride,
                    std::size_t offset) {
  return Lanes([&](auto k) { return base[stride * index[k] + offset]; });
}

inline double floor_each(double x) { return std::floor(x); }
inline Lanes floor_each(const Lanes& x) { return stdx::floor(x); }
inline double sqrt_each(double x) { return std::sqrt(x); }
inline Lanes sqrt_each(const Lanes& x) { return stdx::sqrt(x); }

// max(0, x) with std::max(0.0, x)'s semantics: x if 0 < x, else +0 (also for NaN and -0).
inline double positive_part(double x) { return std::max(0.0, x); }
inline Lanes positive_part(const Lanes& x) {
  Lanes r = 0.0;
  where(Lanes(0.0) < x, r) = x;
  return r;
}

}  // namespace gp
