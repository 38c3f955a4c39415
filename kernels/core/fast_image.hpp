#pragma once
// Minimum image for the hot loops: PeriodicBox::minimum_image, dx - L floor(dx / L + 0.5), as
// dx - L rint(dx / L), with the division replaced by a multiplication by 1/L (a division per
// component dominated the force kernel and the neighbour-list build) and the + 0.5 dropped
// (rint rounds to nearest; one add fewer per component in every pair kernel).
//
// The image index can differ from the box's only where dx / L lies within an ulp of a half
// integer, i.e. |dx| ~ L/2 (the box rounds that tie up, rint to even). The neighbour list
// requires L > 2 (d_max + skin), so such a pair is beyond the cut-off either way: for every
// pair in reach the result has the box's bits (test: FastImage.HasTheBoxBitsInReach).
// Templated on double or Lanes (lanes.hpp): the same operations, the same bits, per lane.
#include "kernels/core/lanes.hpp"
#include "kernels/core/vec3.hpp"

namespace gp {

struct FastImage {
  double L, inv_L;
  explicit FastImage(double side) : L(side), inv_L(1.0 / side) {}

  template <class T>
  T operator()(const T& dx) const {
    return dx - L * rint_each(dx * inv_L);
  }
  Vec3 operator()(const Vec3& d) const { return {(*this)(d.x), (*this)(d.y), (*this)(d.z)}; }
  // r_j - r_i to the nearest image of j.
  Vec3 separation(const Vec3& ri, const Vec3& rj) const { return (*this)(rj - ri); }
};

}  // namespace gp
