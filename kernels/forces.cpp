#include "forces.hpp"

#include <algorithm>
#include <cmath>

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

// Pass 2, particle i: F_i = -sum of g over its owned pairs (row order), then + g over the
// pairs (j < i, i) (row order). The order is fixed by the list, so F_i does not depend on the
// threads; with velocities, also i's terms of F.v, |F|^2, |v|^2 (component order x, y, z).
void sum_particle(const NeighbourList& nlist, const ForceWorkspace& work, std::size_t i,
                  std::span<double> forces, const double* velocities, ParticleSums& acc) {
  const auto ids = nlist.entry_pairs(i);
  const std::size_t upper = nlist.upper_begin(i);
  Vec3 fi;
  for (std::size_t m = upper; m < ids.size(); ++m) {
    const std::size_t id = ids[m];
    fi -= load3(work.pair_forces, id);
  }
  for (std::size_t m = 0; m < upper; ++m) {
    const std::size_t id = ids[m];
    fi += load3(work.pair_forces, id);
  }
  store3(forces, i, fi);
  acc.max_f2 = std::max(acc.max_f2, dot(fi, fi));
  if (velocities) {
    const double f[3] = {fi.x, fi.y, fi.z};
    for (std::size_t c = 0; c < 3; ++c) {
      const double v = velocities[3 * i + c];
      acc.fv += f[c] * v;
      acc.ff += f[c] * f[c];
      acc.vv += v * v;
    }
  }
}

ParticleSums sum_forces(const Packing& p, const NeighbourList& nlist, const ForceWorkspace& work,
                        std::span<double> forces, const double* velocities) {
  return reduce_particles(
      p.size(), ParticleSums{},
      [&](std::size_t i, ParticleSums& acc) { sum_particle(nlist, work, i, forces, velocities, acc); },
      [](ParticleSums& a, const ParticleSums& b) {
        a.max_f2 = std::max(a.max_f2, b.max_f2);
        a.fv += b.fv;
        a.ff += b.ff;
        a.vv += b.vv;
      });
}

void size_workspace(const NeighbourList& nlist, ForceWorkspace& work) {
  const std::size_t padded = nlist.pair_first().size();
  work.pair_forces.resize(3 * padded);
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
