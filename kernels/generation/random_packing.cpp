#include "kernels/generation/random_packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "kernels/core/random.hpp"

namespace gp {

const char* to_string(Dispersity dispersity) {
  return dispersity == Dispersity::mono ? "mono" : "bidisperse";
}

Dispersity parse_dispersity(const std::string& word) {
  if (word == "mono") return Dispersity::mono;
  if (word == "bidisperse") return Dispersity::bidisperse;
  throw std::invalid_argument("dispersity '" + word + "' must be one of mono, bidisperse");
}

std::vector<double> dispersity_diameters(std::size_t n, Dispersity dispersity) {
  if (n == 0) throw std::invalid_argument("a random packing needs at least one particle");
  std::vector<double> d(n, 1.0);
  if (dispersity == Dispersity::bidisperse) {
    if (n % 2 != 0)
      throw std::invalid_argument("a bidisperse packing has equal numbers of both sizes: " + std::to_string(n) +
                                  " particles is odd");
    std::fill(d.begin() + static_cast<std::ptrdiff_t>(n / 2), d.end(), bidisperse_large_diameter);
  }
  return d;
}

double box_side_for(const std::vector<double>& diameters, double phi) {
  double volume = 0;  // sum of d^3, in particle order (the same sum as Packing::packing_fraction)
  for (double d : diameters) volume += d * d * d;
  return std::cbrt(volume * std::numbers::pi / (6.0 * phi));
}

Packing make_random_packing(std::size_t particles, double phi, Dispersity dispersity, std::uint64_t seed) {
  if (!(phi > 0 && phi <= random_packing_max_phi))
    throw std::invalid_argument("phi must lie in (0, " + std::to_string(random_packing_max_phi) +
                                "] for the random protocol");
  Packing p;
  p.diameters = dispersity_diameters(particles, dispersity);
  p.box.L = box_side_for(p.diameters, phi);
  const double d_max = *std::max_element(p.diameters.begin(), p.diameters.end());
  if (!(p.box.L > 2 * d_max))
    throw std::invalid_argument(std::to_string(particles) + " particles give a box of side " +
                                std::to_string(p.box.L) + " d, too small for the minimum image (L > 2 d_max)");
  Rng rng(seed);
  p.positions.resize(3 * particles);
  // L * u with u in [0, 1) can round up to L itself: wrap folds it back to 0.
  for (double& x : p.positions) x = p.box.wrap(p.box.L * uniform_unit(rng));
  return p;
}

bool is_jammed(const ContactStats& stats) {
  const double stable = static_cast<double>(stats.particles - stats.rattlers);
  return stats.particles > 0 && stable >= min_non_rattler_fraction * static_cast<double>(stats.particles) &&
         stats.z_nr >= z_isostatic;
}

}  // namespace gp
