#pragma once
// The plane sum rule (docs/protocol.md "Stress", docs/analysis.md "Plane sum rule"): in a periodic
// box in equilibrium, the total normal force transmitted through any plane normal to axis e is
// the same for every plane, T_e = W_ee / L (W the global virial). Integrating T_e(X) over the
// plane position X counts each bond f |n^e| over its extent |r^e| along e, which gives W_ee;
// and T_e(X2) - T_e(X1) is the net force on the particles between the planes, zero at
// equilibrium. So comparing T_e through several planes, computed from the bond forces, with the
// global virial change is an exact check of a response, to the solvers' tolerances.
//
// Under constant external forces F_i (a force source's load, kernels/response/source.hpp) the
// planes no longer agree: T_e(X2) - T_e(X1) = sum of F_i,e over the particles between X1 and X2
// (their contact forces balance the load), while the integral over X still gives W_ee. So
// T_e(X) = W_ee / L + Phi_e(X) - <Phi_e>, with Phi_e(X) the load between a reference plane X1
// and X and <Phi_e> = sum_i F_i,e (1 - q_i,e / L) its mean over X, q_i,e the offset of x_i,e
// above X1 in [0, L) (docs/analysis.md, "Plane sum rule"). For a point force F e on s balanced
// by -F e / (N_nr - 1) on the other non-rattlers this is the sawtooth F (1/2 - o / L) along e at
// offset o from s (F/4, 0, -F/4 at the three planes); for a dipole a constant F n_e r_e / L,
// its moment over the box. plane_load_offsets computes it exactly, particle by particle.
//
// Conventions: a plane at coordinate X (mod L) splits the particles by their own coordinate
// (above: periodic offset from X in [0, L/2)); a bond i-j with separation r_ij = r_j - r_i
// (minimum image) and force magnitude f (compression positive) whose ends lie on opposite
// sides near X carries f |r^e| / r through it, f the contact law's force. Forces in k d. Serial
// over the bonds (for_each_contact) in a fixed order: deterministic.
#include <array>
#include <span>
#include <vector>

#include "kernels/interaction/contact_law.hpp"
#include "kernels/interaction/forces.hpp"

namespace gp {

// T_e through planes X = x_s,e + offset (wrapped into the box), for each axis e; k d.
struct PlaneForces {
  std::array<std::vector<double>, 3> through;  // [axis][plane]
};

// The planes the response stage uses: x_s + L/4, x_s + L/2, x_s + 3L/4 on each axis (the
// source's own plane carries the same force, but its bonds are the largest; these three sample
// the whole box). Offsets in d.
std::vector<double> sum_rule_offsets(double L);

// T_e of the state p (every contact), through the planes at source + offsets.
PlaneForces plane_forces(const Packing& p, const NeighbourList& nlist, const ContactLaw& law, const Vec3& source,
                         std::span<const double> offsets);

// T_e(after) - T_e(before) through the same planes, each state's T from its own bonds and
// neighbour list: the nonlinear response's change, contacts made and broken included.
PlaneForces plane_force_change(const Packing& before, const NeighbourList& before_nlist, const Packing& after,
                               const NeighbourList& after_nlist, const ContactLaw& law, const Vec3& source,
                               std::span<const double> offsets);

// dT_e / da for displacements u (3N) and diameter changes diameter_rate (N), both per unit
// amplitude a, at the state p: the exact first-order change of every bond's f |r^e| / r (df =
// k_n d(delta), k_n the law's stiffness at the bond's overlap), including the change of the
// contact distance of the source's bonds. As stress_rate, only bonds between active particles
// change; which bonds cross a plane is decided at p.
PlaneForces plane_force_rates(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                              std::span<const double> u, std::span<const double> diameter_rate,
                              const std::vector<bool>& active, const Vec3& source, std::span<const double> offsets);

// What constant external forces `load` (3N, k d; empty: none) add to T_e through the planes at
// source + offsets beyond W_ee / L: Phi_e(X) - <Phi_e> above, each particle's side of a plane
// decided as the bond crossings decide it, at p's positions: the relaxed state's for a linear
// response, the final state's for a re-relaxation (whose T(final) sides are the final
// positions'; the two differ at second order, F^2 u / L). Linear in the load. The offsets must ascend in steps
// below L/2 (as sum_rule_offsets').
PlaneForces plane_load_offsets(const Packing& p, std::span<const double> load, const Vec3& source,
                               std::span<const double> offsets);

struct PlaneSumRule {
  std::array<double, 3> delta_T{};         // Delta T_e, mean over the planes, k d
  std::array<double, 3> delta_W_over_L{};  // Delta W_ee / L from the per-particle stress, k d
  // max over axes and planes of |Delta T_e(plane) - Delta W_ee / L - load offset| / F, F the
  // source force.
  double max_relative_residual = 0;
};

// Relative residual above which a response breaks the sum rule (an error, docs/analysis.md):
// far above the residual the solvers leave at their tolerances (measured up to 1e-4 at the
// default presets), far below any physical signal (Delta T ~ 0.1 F).
inline constexpr double sum_rule_tolerance = 1e-2;

// The sum rule of a response: delta the plane-force change, stress_change the per-particle
// stress change (its mean over particles is Delta W / L^3, stress.hpp), force F > 0 in k d,
// load_offsets the source load's plane_load_offsets at the response's amplitude (empty
// vectors: no load, as for an inflation).
PlaneSumRule plane_sum_rule(const PlaneForces& delta, const std::vector<SymTensor>& stress_change, double L,
                            double force, const PlaneForces& load_offsets = {});

}  // namespace gp
