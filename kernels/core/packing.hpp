#pragma once
// A packing of soft spheres in structure-of-arrays form.
// Units: lengths in the undeformed diameter d; positions are box coordinates in [0, L).
#include <cstddef>
#include <span>
#include <vector>

#include "kernels/core/box.hpp"

namespace gp {

struct Packing {
  PeriodicBox box;
  std::vector<double> positions;  // 3N, flat (x0, y0, z0, x1, ...)
  std::vector<double> diameters;  // N

  std::size_t size() const { return diameters.size(); }
  Vec3 position(std::size_t i) const { return load3(positions, i); }
  // Volume fraction sum_i pi d_i^3 / 6 / L^3.
  double packing_fraction() const;
};

// Throws std::invalid_argument naming the first broken invariant: sizes, finite positions in
// [0, L), finite positive diameters, and L large enough for a unique minimum image of every
// possible contact (L > 2 max d).
void validate(const Packing& p);

}  // namespace gp
