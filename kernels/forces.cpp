#include "forces.hpp"

#include <algorithm>
#include <cmath>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "fast_image.hpp"
#include "lanes.hpp"
#include "parallel.hpp"

namespace gp {
namespace {

static_assert(NeighbourList::pair_padding % lane_count == 0,
              "the list's pair padding must hold whole vectors");

// (f / r) of one pair at squared distance r2 and contact distance dij: zero out of contact
// (the skin shell) without a branch. One body for double and Lanes, so the vector and scalar
// passes give the same bits (lanes.hpp).
template <class T>
T force_over_distance(const HookeanContact& contact, const T& r2, const T& dij) {
  const T r = sqrt_each(r2);
  return contact.force(positive_part(dij - r)) / r;
}

// Pass 1, forces only: g = (f / r) r_ij (the force of i on j) for every pair id, a flat map
// over the list's pairs in vectors of lane_count, into the workspace's slot of each pair.
void pair_forces(const Packing& p, const NeighbourList& nlist, const HookeanContact& contact,
                 const FastImage& image, ForceWorkspace& work) {
  const std::uint32_t* first = nlist.pair_first().data();
  const std::uint32_t* second = nlist.pair_second().data();
  const double* x = p.positions.data();
  const double* d = p.diameters.data();
  double* g = work.pair_forces.data();
  const std::size_t vectors = nlist.pair_first().size() / lane_count;
  for_each_particle(vectors, [&](std::size_t v) {  // "particle" v: the v-th vector of pairs
    const std::size_t m = v * lane_count;
    Lanes r[3], r2 = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
      r[c] = image(gather(x, second + m, 3, c) - gather(x, first + m, 3, c));
      r2 += r[c] * r[c];
    }
    const Lanes dij = HookeanContact::contact_distance(gather(d, first + m, 1, 0), gather(d, second + m, 1, 0));
    const Lanes f_over_r = force_over_distance(contact, r2, dij);
    const Lanes gx = f_over_r * r[0], gy = f_over_r * r[1], gz = f_over_r * r[2];
    double* out = g + 3 * m;
    for (std::size_t k = 0; k < lane_count; ++k, out += 3) {  // interleave: one slot per pair
      out[0] = gx[k];
      out[1] = gy[k];
      out[2] = gz[k];
    }
  });
}

// Pass 1 with energy and virial: particle i's owned pairs (i, j > i), in row order, the
// same g as pair_forces to the bit, plus each pair's energy and virial once.
void owned_pairs_with_energy(const Packing& p, const NeighbourList& nlist,
                             const HookeanContact& contact, const FastImage& image,
                             std::size_t i, ForceWorkspace& work, ForceSummary& acc) {
  const Vec3 ri = p.position(i);
  const double di = p.diameters[i];
  const auto row = nlist.neighbours(i);
  double energy = 0;
  SymTensor w{};
  std::size_t contacts = 0;
  std::size_t id = nlist.owned_pairs_begin(i);
  for (std::size_t m = nlist.upper_begin(i); m < row.size(); ++m, ++id) {
    const std::uint32_t j = row[m];
    const Vec3 rij = image.separation(ri, p.position(j));
    const double r2 = dot(rij, rij);
    const double dij = HookeanContact::contact_distance(di, p.diameters[j]);
    const double f_over_r = force_over_distance(contact, r2, dij);
    double* out = work.pair_forces.data() + 3 * id;
    out[0] = f_over_r * rij.x;
    out[1] = f_over_r * rij.y;
    out[2] = f_over_r * rij.z;
    if (!(r2 < dij * dij)) continue;
    energy += contact.energy(dij - std::sqrt(r2));
    add_outer(w, f_over_r, rij);
    ++contacts;
  }
  acc.energy += energy;
  for (int c = 0; c < 6; ++c) acc.virial[c] += w[c];
  acc.contacts += contacts;
}

// What pass 2 accumulates besides F: max |F_i|^2 always, FIRE's power sums on request.
struct ParticleSums {
  double max_f2 = 0, fv = 0, ff = 0, vv = 0;
};

// Pass 2, particles [begin, end): F_i = -sum of g over i's owned pairs (row order), then + g
// over the pairs (j < i, i) (row order); with velocities, also i's terms of F.v, |F|^2, |v|^2
// (component order x, y, z), added to acc in index order. The order is fixed by the list, so
// F_i does not depend on the threads.
//
// The forces are summed for slice_width particles at once, one per lane, from the list's
// sliced view: down each lane the particle's owned pairs, then its other pairs, then padding.
// An owned pair's g is negated before it is added (F + (-g) is F - g to the bit), and the
// padding adds the zero pair's g = +0, which leaves F's bits unchanged for every F but -0,
// which F never is: it starts at +0, and a rounded sum is -0 only from (-0) + (-0). So the
// bits are those of the plain sum per particle, whatever the lane count. A slice that
// straddles a chunk boundary is summed by both chunks, each keeping its own particles.
constexpr std::size_t W = NeighbourList::slice_width;
static_assert(W == lane_count, "a slice is one vector of lanes");

// The forces of slice s's lanes into f[c][lane].
#if defined(__AVX2__) && !defined(__AVX512F__)
static_assert(W == 4, "AVX2: 4 doubles a vector");
// AVX2: the three components of 4 pair slots as 4 loads of 4 doubles (x, y, z and the next
// slot's x) and a transpose, rather than 12 loads into lanes; the owned pairs' g negated by
// flipping the sign bit. The same IEEE operations as the generic version.
void slice_forces(const NeighbourList& nlist, const double* g, std::size_t s, double (&f)[3][W]) {
  const std::uint32_t* ids = nlist.slice_ids(s).data();
  const std::size_t rows = nlist.slice_rows(s);
  const __m256d owned = _mm256_loadu_pd(nlist.slice_owned(s).data());
  const __m256d sign = _mm256_set1_pd(-0.0);
  __m256d fx = _mm256_setzero_pd(), fy = fx, fz = fx;
  for (std::size_t m = 0; m < rows; ++m, ids += W) {
    const __m256d flip = _mm256_and_pd(_mm256_cmp_pd(_mm256_set1_pd(static_cast<double>(m)), owned, _CMP_LT_OQ), sign);
    const __m256d a = _mm256_loadu_pd(g + 3 * static_cast<std::size_t>(ids[0]));
    const __m256d b = _mm256_loadu_pd(g + 3 * static_cast<std::size_t>(ids[1]));
    const __m256d c = _mm256_loadu_pd(g + 3 * static_cast<std::size_t>(ids[2]));
    const __m256d d = _mm256_loadu_pd(g + 3 * static_cast<std::size_t>(ids[3]));
    const __m256d ab_even = _mm256_unpacklo_pd(a, b), ab_odd = _mm256_unpackhi_pd(a, b);  // a0 b0 a2 b2, a1 b1 a3 b3
    const __m256d cd_even = _mm256_unpacklo_pd(c, d), cd_odd = _mm256_unpackhi_pd(c, d);
    fx = _mm256_add_pd(fx, _mm256_xor_pd(_mm256_permute2f128_pd(ab_even, cd_even, 0x20), flip));
    fy = _mm256_add_pd(fy, _mm256_xor_pd(_mm256_permute2f128_pd(ab_odd, cd_odd, 0x20), flip));
    fz = _mm256_add_pd(fz, _mm256_xor_pd(_mm256_permute2f128_pd(ab_even, cd_even, 0x31), flip));
  }
  _mm256_storeu_pd(f[0], fx);
  _mm256_storeu_pd(f[1], fy);
  _mm256_storeu_pd(f[2], fz);
}
#else
void slice_forces(const NeighbourList& nlist, const double* g, std::size_t s, double (&f)[3][W]) {
  const std::uint32_t* ids = nlist.slice_ids(s).data();
  const std::size_t rows = nlist.slice_rows(s);
  const Lanes owned(nlist.slice_owned(s).data(), stdx::element_aligned);
  Lanes fx = 0.0, fy = 0.0, fz = 0.0;
  for (std::size_t m = 0; m < rows; ++m, ids += W) {
    const auto negate = Lanes(static_cast<double>(m)) < owned;
    Lanes gx = gather(g, ids, 3, 0), gy = gather(g, ids, 3, 1), gz = gather(g, ids, 3, 2);
    where(negate, gx) = -gx;
    where(negate, gy) = -gy;
    where(negate, gz) = -gz;
    fx += gx;
    fy += gy;
    fz += gz;
  }
  fx.copy_to(f[0], stdx::element_aligned);
  fy.copy_to(f[1], stdx::element_aligned);
  fz.copy_to(f[2], stdx::element_aligned);
}
#endif

void sum_range(const NeighbourList& nlist, const ForceWorkspace& work, std::size_t begin,
               std::size_t end, std::span<double> forces, const double* velocities, ParticleSums& total) {
  ParticleSums acc = total;  // in registers: the stores to forces could alias total
  const double* g = work.pair_forces.data();
  for (std::size_t s = begin / W; s * W < end; ++s) {
    double f[3][W];
    slice_forces(nlist, g, s, f);
    for (std::size_t l = 0; l < W; ++l) {
      const std::size_t i = s * W + l;
      if (i < begin || i >= end) continue;
      const Vec3 fi{f[0][l], f[1][l], f[2][l]};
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

ParticleSums sum_forces(const Packing& p, const NeighbourList& nlist, const ForceWorkspace& work,
                        std::span<double> forces, const double* velocities) {
  return reduce_particle_ranges(
      p.size(), ParticleSums{},
      [&](std::size_t begin, std::size_t end, ParticleSums& acc) {
        sum_range(nlist, work, begin, end, forces, velocities, acc);
      },
      [](ParticleSums& a, const ParticleSums& b) {
        a.max_f2 = std::max(a.max_f2, b.max_f2);
        a.fv += b.fv;
        a.ff += b.ff;
        a.vv += b.vv;
      });
}

// The pair slots of the list plus its zero pair, which stays +0, and one double more (a slot
// is read as 4 doubles by the AVX2 summing pass).
void size_workspace(const NeighbourList& nlist, ForceWorkspace& work) {
  const std::size_t slots = nlist.zero_pair() + 1;
  work.pair_forces.resize(3 * slots + 1);
  std::fill(work.pair_forces.end() - 4, work.pair_forces.end(), 0.0);
}

ParticleSums forces_only(const Packing& p, const NeighbourList& nlist, const HookeanContact& contact,
                         std::span<double> forces, ForceWorkspace& work, const double* velocities) {
  size_workspace(nlist, work);
  pair_forces(p, nlist, contact, FastImage(p.box.L), work);
  return sum_forces(p, nlist, work, forces, velocities);
}

}  // namespace

ForceSummary compute_forces(const Packing& p, const NeighbourList& nlist,
                            const HookeanContact& contact, std::span<double> forces,
                            ForceWorkspace& work) {
  size_workspace(nlist, work);
  const FastImage image(p.box.L);
  ForceSummary total = reduce_particles(
      p.size(), ForceSummary{},
      [&](std::size_t i, ForceSummary& acc) { owned_pairs_with_energy(p, nlist, contact, image, i, work, acc); },
      [](ForceSummary& a, const ForceSummary& b) {
        a.energy += b.energy;
        for (int c = 0; c < 6; ++c) a.virial[c] += b.virial[c];
        a.contacts += b.contacts;
      });
  total.max_force = std::sqrt(sum_forces(p, nlist, work, forces, nullptr).max_f2);
  return total;
}

ForceSummary compute_forces(const Packing& p, const NeighbourList& nlist,
                            const HookeanContact& contact, std::span<double> forces) {
  ForceWorkspace work;
  return compute_forces(p, nlist, contact, forces, work);
}

double compute_forces_only(const Packing& p, const NeighbourList& nlist,
                           const HookeanContact& contact, std::span<double> forces,
                           ForceWorkspace& work) {
  return std::sqrt(forces_only(p, nlist, contact, forces, work, nullptr).max_f2);
}

double compute_forces_only(const Packing& p, const NeighbourList& nlist,
                           const HookeanContact& contact, std::span<double> forces) {
  ForceWorkspace work;
  return compute_forces_only(p, nlist, contact, forces, work);
}

ForcePowers compute_forces_and_powers(const Packing& p, const NeighbourList& nlist,
                                      const HookeanContact& contact, std::span<double> forces,
                                      std::span<const double> velocities, ForceWorkspace& work) {
  const ParticleSums s = forces_only(p, nlist, contact, forces, work, velocities.data());
  return {std::sqrt(s.max_f2), s.fv, s.ff, s.vv};
}

}  // namespace gp
