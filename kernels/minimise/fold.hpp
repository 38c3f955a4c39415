#pragma once
// The minimisers' fold of a moved coordinate back into the box (FIRE and L-BFGS).
#include "kernels/core/box.hpp"

namespace gp {

// x folded into [0, L); a coordinate already inside is returned as it is, without wrap's floor
// (most coordinates of a step stay inside, and their bits must not change).
inline double fold_into_box(const PeriodicBox& box, double x) {
  return (x < 0 || x >= box.L) ? box.wrap(x) : x;
}

}  // namespace gp
