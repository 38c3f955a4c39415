#include "kernels/generation/lattice.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "kernels/core/random.hpp"

namespace gp {

double box_side_for(std::size_t n, double phi) {
  return std::cbrt(static_cast<double>(n) * std::numbers::pi / (6.0 * phi));
}

Packing make_fcc(const FccParams& params) {
  if (params.cells < 1) throw std::invalid_argument("cells must be at least 1");
  if (!(params.phi > 0 && params.phi < 1)) throw std::invalid_argument("phi must lie in (0, 1)");
  const std::size_t n = static_cast<std::size_t>(params.cells);
  const std::size_t count = 4 * n * n * n;
  Packing p;
  p.box.L = box_side_for(count, params.phi);
  const double a = p.box.L / static_cast<double>(n);
  static constexpr double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  p.positions.reserve(3 * count);
  for (std::size_t cz = 0; cz < n; ++cz)
    for (std::size_t cy = 0; cy < n; ++cy)
      for (std::size_t cx = 0; cx < n; ++cx)
        for (const auto& b : basis) {
          p.positions.push_back(a * (static_cast<double>(cx) + b[0]));
          p.positions.push_back(a * (static_cast<double>(cy) + b[1]));
          p.positions.push_back(a * (static_cast<double>(cz) + b[2]));
        }
  p.diameters.assign(count, 1.0);
  return p;
}

Packing remove_sites(const Packing& lattice, std::size_t remove, std::uint64_t seed, double phi) {
  const std::size_t n = lattice.size();
  if (remove >= n)
    throw std::invalid_argument("cannot remove " + std::to_string(remove) + " of " +
                                std::to_string(n) + " sites");
  if (!(phi > 0 && phi < 1)) throw std::invalid_argument("phi must lie in (0, 1)");
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  Rng rng(seed);
  std::vector<bool> removed(n, false);
  for (std::size_t k = 0; k < remove; ++k) {
    const std::size_t j = k + uniform_index(rng, n - k);
    std::swap(order[k], order[j]);
    removed[order[k]] = true;
  }
  Packing out;
  double volume = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!removed[i]) volume += std::pow(lattice.diameters[i], 3);
  out.box.L = std::cbrt(volume * std::numbers::pi / (6.0 * phi));
  const double scale = out.box.L / lattice.box.L;
  out.positions.reserve(3 * (n - remove));
  out.diameters.reserve(n - remove);
  for (std::size_t i = 0; i < n; ++i) {
    if (removed[i]) continue;
    for (int a = 0; a < 3; ++a) out.positions.push_back(out.box.wrap(scale * lattice.positions[3 * i + a]));
    out.diameters.push_back(lattice.diameters[i]);
  }
  return out;
}

}  // namespace gp
