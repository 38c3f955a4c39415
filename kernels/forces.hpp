#pragma once
// Forces, energy and virial of the Hookean packing, multithreaded and deterministic.
//
// Conventions: F_i is the total force on particle i (units k d); the virial is
// W^{ab} = sum over contacts of r_ij^a f_ij^b with r_ij = r_j - r_i and f_ij the force of i on
// j (positive trace in compression), stored xx, yy, zz, xy, xz, yz. For an affine strain eps
// of the box, dU/d eps_ab = -W^{ab}, and the global virial stress is W / L^3.
#include <array>
#include <span>
#include <vector>

#include "hookean.hpp"
#include "neighbour_list.hpp"
#include "packing.hpp"

namespace gp {

using SymTensor = std::array<double, 6>;  // xx, yy, zz, xy, xz, yz

// t += c a a^T
inline void add_outer(SymTensor& t, double c, const Vec3& a) {
  t[0] += c * a.x * a.x;
  t[1] += c * a.y * a.y;
  t[2] += c * a.z * a.z;
  t[3] += c * a.x * a.y;
  t[4] += c * a.x * a.z;
  t[5] += c * a.y * a.z;
}

struct ForceSummary {
  double energy = 0;        // U, units k d^2
  SymTensor virial{};       // W, units k d^2
  double max_force = 0;     // max_i |F_i|, units k d
  std::size_t contacts = 0; // pairs with r < d_ij
};

// Scratch memory of the kernels: one force vector per list pair (x, y, z of pair id m at 3 m),
// padded like the list's pairs (NeighbourList::pair_first), then the list's zero pair, kept at
// +0 (NeighbourList::zero_pair). Keep one across calls (as the minimiser does)
// to avoid an allocation per evaluation; one workspace must not be shared by concurrent calls.
struct ForceWorkspace {
  std::vector<double> pair_forces;
};

// Writes forces (3N) and returns the summary. `nlist` must be valid for `p`
// (NeighbourList::update). Results are bit-identical for any thread count.
//
// Method: each pair is evaluated once, from the half-list view of `nlist` (one sqrt and one
// division per pair), in two passes. Pass 1 computes the force vector g of every pair (i, j > i)
// into the pair's own slot of the workspace: with energy and virial, parallel over particles i
// (each sums its owned pairs' energy and virial in row order); without them, a flat vector
// map over pair ids (lanes.hpp: the same bits at any SIMD width). Pass 2, parallel over
// particles, sums F_i = -g over i's owned pairs plus g over the pairs (j < i, i), in row order,
// a vector of particles at a time from the list's sliced view (per lane the scalar sum's bits).
// No atomics, and each F_i is summed in an order fixed by the list alone.
ForceSummary compute_forces(const Packing& p, const NeighbourList& nlist,
                            const HookeanContact& contact, std::span<double> forces,
                            ForceWorkspace& work);
ForceSummary compute_forces(const Packing& p, const NeighbourList& nlist,
                            const HookeanContact& contact, std::span<double> forces);

// The minimiser's inner-loop variant: writes forces and returns max_i |F_i| only, skipping
// energy and virial. A NaN force does not show in the max (comparisons with NaN are false);
// callers detect it from a sum such as |F|^2.
// The forces are bit-identical to compute_forces'.
double compute_forces_only(const Packing& p, const NeighbourList& nlist,
                           const HookeanContact& contact, std::span<double> forces,
                           ForceWorkspace& work);
double compute_forces_only(const Packing& p, const NeighbourList& nlist,
                           const HookeanContact& contact, std::span<double> forces);

// The minimiser's per-step sums, fused into the force kernel's last pass so that FIRE makes
// one pass over the particles less per step. Sums over particles in the deterministic tree of
// reduce_particles, each particle's terms in component order x, y, z.
struct ForcePowers {
  double max_force = 0;  // max_i |F_i|, units k d
  double fv = 0;         // sum_i F_i . v_i
  double ff = 0;         // sum_i |F_i|^2
  double vv = 0;         // sum_i |v_i|^2
};
// compute_forces_only (the same forces to the bit) plus the sums with `velocities` (3N).
ForcePowers compute_forces_and_powers(const Packing& p, const NeighbourList& nlist,
                                      const HookeanContact& contact, std::span<double> forces,
                                      std::span<const double> velocities, ForceWorkspace& work);

}  // namespace gp
