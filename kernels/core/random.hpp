#pragma once
// Seeded random numbers that give the same sequence with every compiler and standard library:
// std::mt19937_64 is fully specified, the std:: distributions are not, so the mapping to a
// range is written here.
#include <cstdint>
#include <random>

namespace gp {

using Rng = std::mt19937_64;

// Uniform integer in [0, n), n > 0, by rejection (no modulo bias).
inline std::uint64_t uniform_index(Rng& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do x = rng(); while (x >= limit);
  return x % n;
}

// Uniform double in [0, 1) from the top 53 bits.
inline double uniform_unit(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace gp
