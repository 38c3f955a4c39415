#pragma once
// Per-particle contact stress, and its exact first-order change.
//
// sigma_i = (1 / (2 V)) sum_j r_ij (x) f_ij, V = L^3 / N, with r_ij = r_j - r_i and f_ij the
// force of i on j (positive trace in compression). Each contact's tensor is split evenly
// between its two particles, so sum_i sigma_i V = W (the virial of forces.hpp) and the MEAN
// of sigma_i over particles is the global virial stress W / L^3. (docs/protocol.md says "the sum";
// with V = L^3/N it is the mean, see docs/response.md.) Units k/d.
#include <span>
#include <vector>

#include "kernels/interaction/forces.hpp"

namespace gp {

// V = L^3 / N, the volume per particle used to normalise sigma_i.
double volume_per_particle(const Packing& p);

std::vector<SymTensor> per_particle_stress(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                           double volume);

// d sigma_i / d(delta_d) at the state p, for displacements u (3N) and diameter changes
// diameter_rate (N), both per unit of the source's amplitude (delta_d for an inflation).
// Only contacts between active particles change (rattlers do not move in the linear model).
// Exact derivative of per_particle_stress for the law: a contact's force changes by
// k_n (d d_ij - d r).
std::vector<SymTensor> stress_rate(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                   std::span<const double> u, std::span<const double> diameter_rate,
                                   const std::vector<bool>& active, double volume);

}  // namespace gp
