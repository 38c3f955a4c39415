#pragma once
// The one pair loop: the set-up of a pair (minimum image, r^2, contact distance) and the
// contact test, written once for every kernel that visits contacts: forces, Hessian, stress,
// the source force and the contact statistics.
//
// pair_setup is templated on the number type, so the vector force kernel runs the same
// operations in SIMD lanes (kernels/core/lanes.hpp) and gets the scalar kernels' bits.
// for_each_contact is the scalar loop over a particle's neighbour row.
//
// Bits: r_ij = image(r_j - r_i) component by component and r^2 = x x + y y + z z in that
// order; FastImage gives the periodic box's own bits for every pair in a neighbour list's
// reach (kernels/core/fast_image.hpp), so the loop agrees with PeriodicBox::separation.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "kernels/core/fast_image.hpp"
#include "kernels/core/packing.hpp"
#include "kernels/interaction/contact_law.hpp"
#include "kernels/neighbours/neighbour_list.hpp"

namespace gp {

template <class T>
struct PairSetup {
  T x, y, z;  // r_ij = r_j - r_i, minimum image, d
  T r2;       // |r_ij|^2, d^2
  T dij;      // contact distance, d
};

template <ContactEvaluator Law, class T>
PairSetup<T> pair_setup(const FastImage& image, const T& xi, const T& yi, const T& zi, const T& di,
                        const T& xj, const T& yj, const T& zj, const T& dj) {
  PairSetup<T> s;
  s.x = image(xj - xi);
  s.y = image(yj - yi);
  s.z = image(zj - zi);
  s.r2 = s.x * s.x + s.y * s.y + s.z * s.z;
  s.dij = Law::contact_distance(di, dj);
  return s;
}

// One contact of particle i, as the scalar kernels see it.
struct Contact {
  std::uint32_t j;  // the partner
  Vec3 rij;         // r_j - r_i, minimum image, d
  double r2;        // |r_ij|^2
  double dij;       // contact distance
  double distance() const { return std::sqrt(r2); }
  double overlap() const { return dij - distance(); }  // delta > 0
};

// The pair (i, j) of p: whether it touches (r_ij < d_ij), and if so its contact in `out`.
template <ContactEvaluator Law>
bool touching(const Packing& p, const FastImage& image, std::size_t i, std::size_t j, Contact& out) {
  const double* x = p.positions.data();
  const PairSetup<double> s = pair_setup<Law>(image, x[3 * i], x[3 * i + 1], x[3 * i + 2], p.diameters[i],
                                              x[3 * j], x[3 * j + 1], x[3 * j + 2], p.diameters[j]);
  if (!(s.r2 < s.dij * s.dij)) return false;
  out = {static_cast<std::uint32_t>(j), {s.x, s.y, s.z}, s.r2, s.dij};
  return true;
}

enum class Partners {
  all,    // every neighbour of i, in row order
  owned,  // only j > i (the row from upper_begin(i)): each pair once over all i
};

// body(const Contact&) for each neighbour j of particle i (in row order) that touches it,
// passing over, before any arithmetic, every j with skip(j) true.
template <ContactEvaluator Law, class Skip, class Body>
void for_each_contact(const Packing& p, const NeighbourList& nlist, const FastImage& image, std::size_t i,
                      Partners partners, const Skip& skip, const Body& body) {
  const auto row = nlist.neighbours(i);
  Contact c;
  for (std::size_t m = partners == Partners::owned ? nlist.upper_begin(i) : 0; m < row.size(); ++m) {
    const std::uint32_t j = row[m];
    if (skip(j) || !touching<Law>(p, image, i, j, c)) continue;
    body(c);
  }
}

// The same without a filter.
template <ContactEvaluator Law, class Body>
void for_each_contact(const Packing& p, const NeighbourList& nlist, const FastImage& image, std::size_t i,
                      Partners partners, const Body& body) {
  for_each_contact<Law>(p, nlist, image, i, partners, [](std::uint32_t) { return false; }, body);
}

}  // namespace gp
