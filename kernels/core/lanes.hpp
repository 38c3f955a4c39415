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

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace gp {

namespace stdx = std::experimental;
using Lanes = stdx::native_simd<double>;
inline constexpr std::size_t lane_count = Lanes::size();

// Lane k holds base[stride * index[k] + offset].
inline Lanes gather(const double* base, const std::uint32_t* index, std::size_t stride,
                    std::size_t offset) {
  return Lanes([&](auto k) { return base[stride * index[k] + offset]; });
}

// Lanes of the 3-vectors at base + 3 index[k]: x, y and z. With AVX2 (4 lanes) each vector's
// x and y come in one 16-byte load and a transpose, rather than 12 scalar loads and inserts
// (10-15 % of the force and Hessian passes, which are gathers; hardware gathers were 1.8x
// slower still). The same values either way.
inline void gather_xyz(const double* base, const std::uint32_t* index, Lanes& x, Lanes& y, Lanes& z) {
#if defined(__AVX2__) && !defined(__AVX512F__)
  static_assert(lane_count == 4, "AVX2: 4 doubles a vector");
  const double* a = base + 3 * static_cast<std::size_t>(index[0]);
  const double* b = base + 3 * static_cast<std::size_t>(index[1]);
  const double* c = base + 3 * static_cast<std::size_t>(index[2]);
  const double* e = base + 3 * static_cast<std::size_t>(index[3]);
  const __m256d ac = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(a)), _mm_loadu_pd(c), 1);
  const __m256d be = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(b)), _mm_loadu_pd(e), 1);
  x = Lanes(_mm256_unpacklo_pd(ac, be));  // a0 b0 c0 e0
  y = Lanes(_mm256_unpackhi_pd(ac, be));
  z = Lanes(_mm256_set_pd(e[2], c[2], b[2], a[2]));
#else
  x = gather(base, index, 3, 0);
  y = gather(base, index, 3, 1);
  z = gather(base, index, 3, 2);
#endif
}

inline double rint_each(double x) { return std::rint(x); }  // to nearest, ties to even
inline Lanes rint_each(const Lanes& x) { return stdx::rint(x); }
// std::max(a, b)'s semantics, lane by lane: b if a < b, else a (also for NaN).
inline double max_each(double a, double b) { return std::max(a, b); }
inline Lanes max_each(const Lanes& a, const Lanes& b) {
  Lanes r = a;
  where(a < b, r) = b;
  return r;
}
inline double sqrt_each(double x) { return std::sqrt(x); }
inline Lanes sqrt_each(const Lanes& x) { return stdx::sqrt(x); }

// max(0, x) with std::max(0.0, x)'s semantics: x if 0 < x, else +0 (also for NaN and -0).
inline double positive_part(double x) { return max_each(0.0, x); }
inline Lanes positive_part(const Lanes& x) { return max_each(Lanes(0.0), x); }

}  // namespace gp
