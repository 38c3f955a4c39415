#pragma once
// Matrix-free Hessian of the Hookean energy at a given state.
//
//   (H u)_i = sum_j K_ij (u_i - u_j),   K_ij = k n n^T - (f/r) (I - n n^T)
//
// over the contacts (r < d_ij) among `active` particles, n the unit vector between the
// centres, f = k (d_ij - r) >= 0. Rattlers are excluded by passing them as inactive: their
// rows are zero and their bonds are dropped (they carry no load at equilibrium). The bond
// blocks are computed once at construction, so apply() is one pass over the contacts.
// Units: H in k (force per length); u in d; H u in k d.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "hookean.hpp"
#include "neighbour_list.hpp"
#include "packing.hpp"

namespace gp {

using Block3 = std::array<double, 6>;  // symmetric 3x3: xx, yy, zz, xy, xz, yz

class HessianOperator {
 public:
  HessianOperator(const Packing& p, const NeighbourList& nlist, const HookeanContact& contact,
                  const std::vector<bool>& active);

  // out = H u (both 3N). Deterministic for any thread count.
  void apply(std::span<const double> u, std::span<double> out) const;
  // out = H u, and returns u . H u from the same pass (CG's curvature). The sum runs over
  // reduce_particles' fixed tree, so it has the bits of a separate particle-wise dot product.
  double apply_and_dot(std::span<const double> u, std::span<double> out) const;
  // The 3x3 diagonal block of particle i, sum_j K_ij (for block-Jacobi preconditioning).
  const Block3& diagonal_block(std::size_t i) const { return diagonal_[i]; }
  std::size_t dimension() const { return 3 * (offsets_.size() - 1); }
  std::size_t bonds() const { return partner_.size() / 2; }
  const std::vector<bool>& active() const { return active_; }

 private:
  Vec3 row_product(std::span<const double> u, std::size_t i) const;  // (H u)_i

  std::vector<bool> active_;
  std::vector<std::size_t> offsets_;   // CSR rows over active contacts
  std::vector<std::uint32_t> partner_;
  std::vector<Block3> block_;          // K_ij per row entry
  std::vector<Block3> diagonal_;
};

// Applies a symmetric block to a vector.
inline Vec3 apply_block(const Block3& k, const Vec3& v) {
  return {k[0] * v.x + k[3] * v.y + k[4] * v.z, k[3] * v.x + k[1] * v.y + k[5] * v.z,
          k[4] * v.x + k[5] * v.y + k[2] * v.z};
}

}  // namespace gp
