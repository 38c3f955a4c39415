#pragma once
// Periodic cubic box of side L (units of d), coordinates in [0, L).
#include <cmath>

#include "kernels/core/vec3.hpp"

namespace gp {

struct PeriodicBox {
  double L = 0;

  // Nearest periodic image of a separation component: result in [-L/2, L/2).
  double minimum_image(double dx) const { return dx - L * std::floor(dx / L + 0.5); }
  Vec3 minimum_image(const Vec3& d) const {
    return {minimum_image(d.x), minimum_image(d.y), minimum_image(d.z)};
  }
  // Separation r_j - r_i to the nearest image of j.
  Vec3 separation(const Vec3& ri, const Vec3& rj) const { return minimum_image(rj - ri); }
  // Coordinate folded into [0, L).
  double wrap(double x) const {
    double w = x - L * std::floor(x / L);
    return w >= L ? w - L : w;  // floor can round x/L up to exactly 1 for x just below L
  }
  Vec3 wrap(const Vec3& r) const { return {wrap(r.x), wrap(r.y), wrap(r.z)}; }
  double volume() const { return L * L * L; }
};

}  // namespace gp
