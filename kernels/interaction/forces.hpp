#pragma once
// Forces, energy and virial of a packing under a contact law (contact_law.hpp),
// multithreaded and deterministic.
//
// Conventions: F_i is the total force on particle i (units k d): the contact forces plus, where
// a caller gives them, constant external forces (3N, k d; empty: none), as a force source adds
// (kernels/response/source.hpp). Energy and virial are the contacts' only. The virial is
// W^{ab} = sum over contacts of r_ij^a f_ij^b with r_ij = r_j - r_i and f_ij the force of i on
// j (positive trace in compression), stored xx, yy, zz, xy, xz, yz. For an affine strain eps
// of the box, dU/d eps_ab = -W^{ab}, and the global virial stress is W / L^3.
#include <array>
#include <span>

#include "kernels/interaction/contact_law.hpp"
#include "kernels/neighbours/neighbour_list.hpp"
#include "kernels/core/packing.hpp"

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

// Writes forces (3N) and returns the summary. `nlist` must be valid for `p`
// (NeighbourList::update). Results are bit-identical for any thread count.
//
// Method: one pass, parallel over particles, a vector of slice_width particles at a time from
// the list's sliced view: each lane sums its particle's pairs from its own row, so each pair
// is evaluated from both ends (one sqrt and one division per end) and nothing is written that
// another thread reads. Both ends of a pair get its force to the bit, negated (Newton's third
// law holds exactly pair by pair). No atomics, and each F_i is summed in an order fixed by the
// list alone. With energy and virial, a first pass evaluates each pair once, from the
// owned half of each row (j > i).
ForceSummary compute_forces(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                            std::span<double> forces, std::span<const double> external = {});

// The minimiser's inner-loop variant: writes forces and returns max_i |F_i| only, skipping
// energy and virial. A NaN force does not show in the max (comparisons with NaN are false);
// callers detect it from a sum such as |F|^2.
// The forces are bit-identical to compute_forces'.
double compute_forces_only(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                           std::span<double> forces, std::span<const double> external = {});

// The minimiser's per-step sums, fused into the force pass so that FIRE makes one pass over
// the particles less per step. Sums over particles in the deterministic tree of
// reduce_particles, each particle's terms in component order x, y, z.
struct ForcePowers {
  double max_force = 0;  // max_i |F_i|, units k d
  double fv = 0;         // sum_i F_i . v_i
  double ff = 0;         // sum_i |F_i|^2
  double vv = 0;         // sum_i |v_i|^2
};
// compute_forces_only (the same forces to the bit) plus the sums with `velocities` (3N).
ForcePowers compute_forces_and_powers(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                      std::span<double> forces, std::span<const double> velocities,
                                      std::span<const double> external = {});

}  // namespace gp
