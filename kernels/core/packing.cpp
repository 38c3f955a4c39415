#include "kernels/core/packing.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gp {

double Packing::packing_fraction() const {
  double v = 0;
  for (double d : diameters) v += d * d * d;
  return std::numbers::pi / 6.0 * v / box.volume();
}

void validate(const Packing& p) {
  const std::size_t n = p.size();
  if (n == 0) throw std::invalid_argument("packing has no particles");
  if (p.positions.size() != 3 * n)
    throw std::invalid_argument("packing has " + std::to_string(p.positions.size()) +
                                " position components for " + std::to_string(n) + " particles");
  if (!(std::isfinite(p.box.L) && p.box.L > 0))
    throw std::invalid_argument("box side L must be finite and positive");
  double dmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = p.diameters[i];
    if (!(std::isfinite(d) && d > 0))
      throw std::invalid_argument("particle " + std::to_string(i) + " has diameter " +
                                  std::to_string(d) + " (must be finite and positive)");
    dmax = std::max(dmax, d);
    for (int a = 0; a < 3; ++a) {
      const double x = p.positions[3 * i + a];
      if (!(std::isfinite(x) && x >= 0 && x < p.box.L))
        throw std::invalid_argument("particle " + std::to_string(i) + " lies outside the box [0, L)");
    }
  }
  if (p.box.L <= 2 * dmax)
    throw std::invalid_argument("box side L = " + std::to_string(p.box.L) +
                                " is too small: the minimum image needs L > 2 d_max");
}

}  // namespace gp
