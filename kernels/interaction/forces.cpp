#include "kernels/interaction/forces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kernels/core/fast_image.hpp"
#include "kernels/core/lanes.hpp"
#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contact_loop.hpp"

namespace gp {
namespace {

// (f / r) of one pair at squared distance r2 and contact distance dij: zero out of contact
// (the skin shell) without a branch. One body for double and Lanes, so the vector and scalar
// passes give the same bits (lanes.hpp).
//
// The division is by max(r, r_floor): a padding slot of the sliced view (the particle itself,
// r_ij = 0) then gets a finite f / r, times r_ij = 0, and subtracts +0 with no mask. A pair at
// r > r_floor = 1e-150 d keeps the bits of f / r. Closer centres have no physical meaning
// here: the list build rejects coincident ones, and two centres that met exactly during a
// minimisation would push each other with +0 instead of the 0/0 of the bare formula.
constexpr double r_floor = 1e-150;
template <ContactEvaluator Law, class T>
T force_over_distance(const Law& law, const T& r2, const T& dij) {
  const T r = sqrt_each(r2);
  return law.force(positive_part(dij - r)) / max_each(r, T(r_floor));
}

// Energy, virial and contacts of particle i's owned pairs (i, j > i), in row order: each
// pair once.
template <ContactEvaluator Law>
void owned_pairs_energy(const Packing& p, const NeighbourList& nlist, const Law& law, const FastImage& image,
                        std::size_t i, ForceSummary& acc) {
  double energy = 0;
  SymTensor w{};
  std::size_t contacts = 0;
  for_each_contact<Law>(p, nlist, image, i, Partners::owned, [&](const Contact& c) {
    energy += law.energy(c.overlap());
    add_outer(w, force_over_distance(law, c.r2, c.dij), c.rij);
    ++contacts;
  });
  acc.energy += energy;
  for (int c = 0; c < 6; ++c) acc.virial[c] += w[c];
  acc.contacts += contacts;
}

// What the force pass accumulates besides F: max |F_i|^2 always, FIRE's power sums on request.
struct ParticleSums {
  double max_f2 = 0, fv = 0, ff = 0, vv = 0;
};

// The forces of slice s's lanes into f[c][lane], from the positions: down each lane the
// particle's neighbours j in the sliced view's order, each subtracting (f / r) r_ij with
// r_ij = r_j - r_i. A padding slot (the particle itself, r_ij = 0) subtracts +0, which leaves
// every F's bits unchanged (force_over_distance).
//
// Each pair is evaluated from both ends, and both ends get the same bits, negated: the minimum
// image and the products are odd in r_ij and d_ij is symmetric. So Newton's third law holds
// pair by pair, as in a half-list kernel, and F_i has the bits of the half-list sum in the
// same order (owned pairs negated, then the others). No pass writes what another thread reads
// in the same pass, and no pair scratch is needed: on 2 threads this one pass beat a
// half-list pair pass plus a summing pass by 1.5-1.9x (docs/benchmarks.md).
constexpr std::size_t W = NeighbourList::slice_width;
static_assert(W == lane_count, "a slice is one vector of lanes");

template <ContactEvaluator Law>
void slice_forces(const Packing& p, const NeighbourList& nlist, const Law& law, const FastImage& image,
                  std::size_t s, double (&f)[3][W]) {
  const std::uint32_t* js = nlist.slice_neighbours(s).data();
  const std::size_t rows = nlist.slice_rows(s);
  const double* x = p.positions.data();
  const double* d = p.diameters.data();
  std::uint32_t self[W];
  for (std::size_t l = 0; l < W; ++l) self[l] = static_cast<std::uint32_t>(std::min(s * W + l, p.size() - 1));
  Lanes xi, yi, zi, xj, yj, zj;
  gather_xyz(x, self, xi, yi, zi);
  const Lanes di = gather(d, self, 1, 0);
  Lanes fx = 0.0, fy = 0.0, fz = 0.0;
  // Rows in blocks: first every row's r_ij and f / r into a buffer, then the sums. The first
  // loop carries no dependence from row to row, and only the buffer's store waits for a
  // row's division, so many rows' square roots and divisions run at once; summed in one
  // loop, the products and sums waiting for each division filled the scheduler and the rows
  // ran nearly one at a time (docs/benchmarks.md). The sums are in row order either way.
  constexpr std::size_t block = 16;
  alignas(64) double buffer[4][block][W];  // r_ij x, y, z and f / r per row
  for (std::size_t m0 = 0; m0 < rows; m0 += block, js += block * W) {
    const std::size_t count = std::min(block, rows - m0);
    for (std::size_t m = 0; m < count; ++m) {
      gather_xyz(x, js + m * W, xj, yj, zj);
      const PairSetup<Lanes> pair = pair_setup<Law>(image, xi, yi, zi, di, xj, yj, zj, gather(d, js + m * W, 1, 0));
      const Lanes f_over_r = force_over_distance(law, pair.r2, pair.dij);
      pair.x.copy_to(buffer[0][m], stdx::vector_aligned);
      pair.y.copy_to(buffer[1][m], stdx::vector_aligned);
      pair.z.copy_to(buffer[2][m], stdx::vector_aligned);
      f_over_r.copy_to(buffer[3][m], stdx::vector_aligned);
    }
    for (std::size_t m = 0; m < count; ++m) {
      const Lanes f_over_r(buffer[3][m], stdx::vector_aligned);
      fx -= f_over_r * Lanes(buffer[0][m], stdx::vector_aligned);
      fy -= f_over_r * Lanes(buffer[1][m], stdx::vector_aligned);
      fz -= f_over_r * Lanes(buffer[2][m], stdx::vector_aligned);
    }
  }
  fx.copy_to(f[0], stdx::element_aligned);
  fy.copy_to(f[1], stdx::element_aligned);
  fz.copy_to(f[2], stdx::element_aligned);
}

// Particles [begin, end): F_i (plus the external force, if any), stored, and i's terms of
// the sums (component order x, y, z), added to total in index order. A slice that straddles a
// chunk boundary is computed by both chunks, each keeping its own particles.
template <ContactEvaluator Law>
void sum_range(const Packing& p, const NeighbourList& nlist, const Law& law, const FastImage& image,
               std::size_t begin, std::size_t end, std::span<double> forces, const double* external,
               const double* velocities, ParticleSums& total) {
  ParticleSums acc = total;  // in registers: the stores to forces could alias total
  for (std::size_t s = begin / W; s * W < end; ++s) {
    double f[3][W];
    slice_forces(p, nlist, law, image, s, f);
    for (std::size_t l = 0; l < W; ++l) {
      const std::size_t i = s * W + l;
      if (i < begin || i >= end) continue;
      Vec3 fi{f[0][l], f[1][l], f[2][l]};
      if (external) fi += Vec3{external[3 * i], external[3 * i + 1], external[3 * i + 2]};
      store3(forces, i, fi);
      acc.max_f2 = std::max(acc.max_f2, dot(fi, fi));
      if (velocities) {
        for (std::size_t c = 0; c < 3; ++c) {
          const double v = velocities[3 * i + c];
          acc.fv += fi[c] * v;
          acc.ff += fi[c] * fi[c];
          acc.vv += v * v;
        }
      }
    }
  }
  total = acc;
}

ParticleSums sum_forces(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                        std::span<double> forces, std::span<const double> external, const double* velocities) {
  if (!external.empty() && external.size() != p.positions.size())
    throw std::invalid_argument("external forces: " + std::to_string(external.size()) + " components for " +
                                std::to_string(p.size()) + " particles");
  const FastImage image(p.box.L);
  const double* ext = external.empty() ? nullptr : external.data();
  return with_law(law, [&](const auto& l) {
    return reduce_particle_ranges(
        p.size(), ParticleSums{},
        [&](std::size_t begin, std::size_t end, ParticleSums& acc) {
          sum_range(p, nlist, l, image, begin, end, forces, ext, velocities, acc);
        },
        [](ParticleSums& a, const ParticleSums& b) {
          a.max_f2 = std::max(a.max_f2, b.max_f2);
          a.fv += b.fv;
          a.ff += b.ff;
          a.vv += b.vv;
        });
  });
}

}  // namespace

ForceSummary compute_forces(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                            std::span<double> forces, std::span<const double> external) {
  const FastImage image(p.box.L);
  ForceSummary total = with_law(law, [&](const auto& l) {
    return reduce_particles(
        p.size(), ForceSummary{},
        [&](std::size_t i, ForceSummary& acc) { owned_pairs_energy(p, nlist, l, image, i, acc); },
        [](ForceSummary& a, const ForceSummary& b) {
          a.energy += b.energy;
          for (int c = 0; c < 6; ++c) a.virial[c] += b.virial[c];
          a.contacts += b.contacts;
        });
  });
  total.max_force = std::sqrt(sum_forces(p, nlist, law, forces, external, nullptr).max_f2);
  return total;
}

double compute_forces_only(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                           std::span<double> forces, std::span<const double> external) {
  return std::sqrt(sum_forces(p, nlist, law, forces, external, nullptr).max_f2);
}

ForcePowers compute_forces_and_powers(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                      std::span<double> forces, std::span<const double> velocities,
                                      std::span<const double> external) {
  const ParticleSums s = sum_forces(p, nlist, law, forces, external, velocities.data());
  return {std::sqrt(s.max_f2), s.fv, s.ff, s.vv};
}

}  // namespace gp
