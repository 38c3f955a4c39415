#pragma once
// The Hertzian contact of elastic spheres, a contact law of the seam in contact_law.hpp.
//
// Units: lengths in d, forces in k d, energies in k d^2; k is the prefactor of the force law
// (units force per length^(3/2), i.e. k when d = 1). For a contact of overlap
// delta = d_ij - r > 0:
//   force     f   = k delta^(3/2)
//   energy    U   = (2/5) k delta^(5/2)            (dU/d(delta) = f)
//   stiffness k_n = df/d(delta) = (3/2) k delta^(1/2)
// Unlike the Hookean spring, k_n vanishes with the overlap, so weak contacts are soft: the
// relaxation and the response of a Hertzian packing depend on its overlaps, not only on k.
#include <cmath>
#include <string_view>

#include "kernels/core/lanes.hpp"
#include "kernels/interaction/sphere_contact.hpp"

namespace gp {

struct HertzianContact {
  static constexpr std::string_view name = "hertz";
  double k = 1.0;

  template <class T>
  static T contact_distance(const T& di, const T& dj) { return sphere_contact_distance(di, dj); }
  // delta^(3/2) as delta sqrt(delta): one square root, for double and Lanes alike.
  template <class T>
  T force(const T& overlap) const { return k * (overlap * sqrt_each(overlap)); }
  double energy(double overlap) const { return 0.4 * k * (overlap * overlap * std::sqrt(overlap)); }
  double stiffness(double overlap) const { return 1.5 * k * std::sqrt(overlap); }
};

}  // namespace gp
