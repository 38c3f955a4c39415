#pragma once
// What the Hessian tests share: bit-for-bit comparison and the seeded random vectors the
// products are applied to.
#include <cstdint>
#include <cstring>
#include <vector>

#include "kernels/core/random.hpp"

namespace gp::test {

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Components uniform in [-1/2, 1/2).
inline std::vector<double> random_vector(std::size_t size, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> u(size);
  for (double& x : u) x = uniform_unit(rng) - 0.5;
  return u;
}

}  // namespace gp::test
