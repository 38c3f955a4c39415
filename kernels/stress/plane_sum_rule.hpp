#pragma once
// The plane sum rule (docs/protocol.md "Stress", docs/analysis.md "Plane sum rule"): in a periodic
// box in equilibrium, the total normal force transmitted through any plane normal to axis e is
// the same for every plane, T_e = W_ee / L (W the global virial). Integrating T_e(X) over the
// plane position X counts each bond f |n^e| over its extent |r^e| along e, which gives W_ee;
// and T_e(X2) - T_e(X1) is the net force on the particles between the planes, zero at
// equilibrium. So comparing T_e through several planes, computed from the bond forces, with the
// global virial change is an exact check of a response, to the solvers' tolerances.
//
// Conventions: a plane at coordinate X (mod L) splits the particles by their own coordinate
// (above: periodic offset from X in [0, L/2)); a bond i-j with separation r_ij = r_j - r_i
// (minimum image) and force magnitude f (compression positive) whose ends lie on opposite
// sides near X carries f |r^e| / r through it. Forces in k d. Serial over the bonds in a fixed
// order: deterministic.
#include <array>
#include <span>
#include <vector>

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
PlaneForces plane_forces(const Packing& p, const NeighbourList& nlist, const HookeanContact& contact,
                         const Vec3& source, std::span<const double> offsets);

// T_e(after) - T_e(before) through the same planes, each state's T from its own bonds and
// neighbour list: the nonlinear response's change, contacts made and broken included.
PlaneForces plane_force_change(const Packing& before, const NeighbourList& before_nlist, const Packing& after,
                               const NeighbourList& after_nlist, const HookeanContact& contact, const Vec3& source,
                               std::span<const double> offsets);

// dT_e / d(delta_d) for displacements u (3N) and diameter changes diameter_rate (N), both per
// unit delta_d, at the state p: the exact first-order change of every bond's f |r^e| / r,
// including the change of the contact distance of the source's bonds. As stress_rate, only
// bonds between active particles change; which bonds cross a plane is decided at p.
PlaneForces plane_force_rates(const Packing& p, const NeighbourList& nlist, const HookeanContact& contact,
                              std::span<const double> u, std::span<const double> diameter_rate,
                              const std::vector<bool>& active, const Vec3& source, std::span<const double> offsets);

struct PlaneSumRule {
  std::array<double, 3> delta_T{};         // Delta T_e, mean over the planes, k d
  std::array<double, 3> delta_W_over_L{};  // Delta W_ee / L from the per-particle stress, k d
  // max over axes and planes of |Delta T_e(plane) - Delta W_ee / L| / F, F the source force.
  double max_relative_residual = 0;
};

// Relative residual above which a response breaks the sum rule (an error, docs/analysis.md):
// far above the residual the solvers leave at their tolerances (measured up to 1e-4 at the
// default presets), far below any physical signal (Delta T ~ 0.1 F).
inline constexpr double sum_rule_tolerance = 1e-2;

// The sum rule of a response: delta the plane-force change, stress_change the per-particle
// stress change (its mean over particles is Delta W / L^3, stress.hpp), force F > 0 in k d.
PlaneSumRule plane_sum_rule(const PlaneForces& delta, const std::vector<SymTensor>& stress_change, double L,
                            double force);

}  // namespace gp
