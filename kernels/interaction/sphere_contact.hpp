#pragma once
// The contact distance of two spheres, d_ij = (d_i + d_j) / 2 (docs/protocol.md "Interaction"),
// shared by every law of spheres (the laws' contact_distance forward here). Templated on the
// number type: double, or Lanes in the vector force kernel (kernels/core/lanes.hpp).
namespace gp {

template <class T>
T sphere_contact_distance(const T& di, const T& dj) {
  return 0.5 * (di + dj);
}

}  // namespace gp
