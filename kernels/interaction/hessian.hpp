#pragma once
// Hessian of the contact energy at a given state, for any contact law (contact_law.hpp),
//   (H u)_i = sum_j K_ij (u_i - u_j),   K_ij = k_n n n^T - (f/r) (I - n n^T)
// over the contacts (r < d_ij) among `active` particles, n the unit vector between the centres,
// f = f(delta) >= 0 and k_n = df/d(delta) > 0 at the overlap delta = d_ij - r (Hookean: f = k delta,
// k_n = k). Rattlers are excluded by passing them as inactive: their rows are zero and their bonds
// are dropped (they carry no load at equilibrium). Units: H in k (force per length); u in d; H u in k d.
// A bond is 4 numbers, m = sqrt(k_n + f/r) n and b = f/r, since K_ij = m m^T - b I (k_n + f/r > 0),
// applied as K v = (m . v) m - b v. m is odd in r_ij, so rows i and j use the same K_ij to the bit.
// Storage (HessianStorage, chosen at construction), the same bits either way (HessianStorageOf.*):
// - stored: the bonds are computed once at construction, 36 B a row entry (partner + bond), so
//   apply() is one pass over them, bound by memory traffic (docs/response-benchmarks.md).
// - matrix_free: apply() recomputes each bond from the positions, diameters and neighbour list
//   by the same expressions, for the same contacts in the same order; only the diagonal blocks
//   (48 B a particle, for the preconditioner) are kept. Slower per product (two square roots and
//   two divisions an entry), ~430 B a particle less (docs/performance.md, "Large N").
// - automatic: matrix-free if the stored bonds would exceed automatic_stored_bytes, else stored.
// Lifetime: the operator keeps references to the packing and the neighbour list it is built
// from, read by every matrix-free product: both must outlive it, unchanged (positions, diameters,
// list) while it is used. The law and the active mask are copied.
// Layout (stored): SELL-C (sliced ELLPACK), C = lane_count (kernels/core/lanes.hpp). The rows of C
// consecutive particles form a slice, padded to its longest row; a slice's entries are stored
// column by column, as C partner indices and the 4 bond components as C-wide runs (padding: zero
// bond, partner = the row's own particle). The product does a slice's C rows in the C SIMD lanes,
// column after column, skipping each lane's padding with a mask, so every lane does exactly
//   acc = 0; for each contact j of i in list order: v = u_i - u_j, acc += (m_ij . v) m_ij - b_ij v,
// and the result has that scalar loop's bits for any lane count, thread count and input. The
// matrix-free product runs the same loop in the same lanes, each lane walking its list row in
// order and adding nothing (a mask) for a non-contact, an inactive partner or the row's end.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "kernels/interaction/contact_law.hpp"
#include "kernels/neighbours/neighbour_list.hpp"
#include "kernels/core/packing.hpp"
#include "kernels/core/sliced_layout.hpp"

namespace gp {

using Block3 = std::array<double, 6>;  // symmetric 3x3: xx, yy, zz, xy, xz, yz
using Bond = std::array<double, 4>;    // m_x, m_y, m_z, b: K = m m^T - b I

// std::allocator whose resize() leaves arithmetic elements uninitialised, for arrays that a
// parallel pass fills completely anyway (no serial zeroing pass first).
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
  using std::allocator<T>::allocator;
  template <class U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};

enum class HessianStorage { stored, matrix_free, automatic };
// automatic: matrix-free when the stored bonds (36 B a row entry with the SELL padding, about
// 430 B a particle for a C2-like packing) would take more than this: a quarter of the
// machine's physical memory (256 MiB where the system does not say), so that the faster
// stored product is used wherever it fits beside the rest (6 GiB, ~14M particles, on 24 GiB).
std::size_t automatic_stored_bytes();

// The storage a HessianOperator built with `automatic` uses, for the whole process, as the
// thread count (the CLI's --hessian); the results never depend on it. Initially automatic.
void set_default_hessian_storage(HessianStorage storage);
HessianStorage default_hessian_storage();
// "stored", "matrix-free", "auto"; parse_hessian_storage throws std::invalid_argument naming
// the known names for any other.
std::string_view hessian_storage_name(HessianStorage storage);
HessianStorage parse_hessian_storage(std::string_view name);

class HessianOperator {
 public:
  // p and nlist must outlive the operator, unchanged (Lifetime, above).
  HessianOperator(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                  const std::vector<bool>& active, HessianStorage storage = HessianStorage::automatic);

  // out = H u (both 3N). Deterministic for any thread count.
  void apply(std::span<const double> u, std::span<double> out) const;
  // out = H u, and returns u . H u from the same pass (CG's curvature). The sum runs over
  // reduce_particles' fixed tree, so it has the bits of a separate particle-wise dot product.
  double apply_and_dot(std::span<const double> u, std::span<double> out) const;
  // The 3x3 diagonal block of particle i, sum_j K_ij (for block-Jacobi preconditioning).
  const Block3& diagonal_block(std::size_t i) const { return diagonal_[i]; }
  std::size_t dimension() const { return 3 * n_; }
  std::size_t bonds() const { return entries_ / 2; }
  // Row entries as stored, with the slices' padding (>= 2 bonds(); 0 when matrix-free; for
  // memory accounting).
  std::size_t stored_entries() const { return partner_.size(); }
  const std::vector<bool>& active() const { return active_; }
  // The storage in use: stored or matrix_free (automatic resolved at construction).
  HessianStorage storage() const { return matrix_free_ ? HessianStorage::matrix_free : HessianStorage::stored; }

 private:
  // The diagonal blocks, and the bonds unless the storage (resolved here) is matrix-free,
  // for one law (hessian.cpp).
  template <ContactEvaluator Law>
  void assemble(const Packing& p, const NeighbourList& nlist, const Law& law, HessianStorage storage);
  // Rows [C s, C s + C) of H u, written to hu[3 k + a] for row C s + k, component a (rows
  // past the last particle: zero).
  void slice_product(const double* u, std::size_t s, double* hu) const;
  // The same rows, the bonds evaluated from the positions (hessian.cpp).
  template <ContactEvaluator Law>
  void free_slice_product(const Law& law, const double* u, std::size_t s, double* hu) const;
  // slice_product or free_slice_product, by the storage.
  void rows_product(const double* u, std::size_t s, double* hu) const;

  const Packing& packing_;
  const NeighbourList& nlist_;
  ContactLaw law_;
  bool matrix_free_ = false;
  std::size_t n_ = 0, entries_ = 0;
  std::vector<bool> active_;
  std::vector<std::uint32_t> length_;  // entries of each row, padded to whole slices
  std::vector<std::size_t> column_;    // first column of each slice (slices + 1, sliced_layout.hpp)
  std::vector<std::uint32_t, UninitialisedAllocator<std::uint32_t>> partner_;  // [column][lane]
  static constexpr std::size_t bond_components = std::tuple_size_v<Bond>;
  std::vector<double, UninitialisedAllocator<double>> value_;  // Bond, [column][component][lane]
  std::vector<Block3> diagonal_;
};

// Applies a symmetric block to a vector.
inline Vec3 apply_block(const Block3& k, const Vec3& v) {
  return {k[0] * v.x + k[3] * v.y + k[4] * v.z, k[3] * v.x + k[1] * v.y + k[5] * v.z,
          k[4] * v.x + k[5] * v.y + k[2] * v.z};
}

}  // namespace gp
