#pragma once
// The one-sided Hookean contact (docs/protocol.md "Interaction"), a contact law of the seam in
// contact_law.hpp.
//
// Units: k in k (force per length), lengths in d, forces in k d, energies in k d^2.
// For particles i, j with contact distance d_ij = (d_i + d_j)/2 at centre distance r:
//   overlap   delta = d_ij - r            (contact when delta > 0, i.e. r < d_ij)
//   force     f     = k delta             (repulsive magnitude, along the line of centres)
//   energy    U     = k delta^2 / 2
//   stiffness k_n   = df/d(delta) = k     (normal; the bond Hessian adds -f/r tangentially)
#include <string_view>

#include "kernels/interaction/sphere_contact.hpp"

namespace gp {

struct HookeanContact {
  static constexpr std::string_view name = "hooke";
  double k = 1.0;

  template <class T>
  static T contact_distance(const T& di, const T& dj) { return sphere_contact_distance(di, dj); }
  // Templated on the number type so that the vector force kernel (kernels/core/lanes.hpp)
  // evaluates the same expressions as the scalar kernels.
  template <class T>
  T force(const T& overlap) const { return k * overlap; }
  double energy(double overlap) const { return 0.5 * k * overlap * overlap; }
  double stiffness(double /*overlap*/) const { return k; }
};

}  // namespace gp
