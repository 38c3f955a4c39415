#pragma once
// The perturbation of PROTOCOL.md "Perturb": the source particles, their inflation, the
// first-order force it creates, the nonlinear re-relaxation, and the contact changes.
#include <cstddef>
#include <span>
#include <vector>

#include "kernels/minimise/fire.hpp"
#include "kernels/response/response_state.hpp"
#include "kernels/stress/stress.hpp"

namespace gp {

// The particle nearest the box centre (minimum image; ties: lowest index), skipping those
// flagged in `excluded` (if given): the response passes the rattlers, since a particle without
// load-bearing contacts transmits nothing at first order (docs/response.md).
std::size_t central_particle(const Packing& p, const std::vector<bool>& excluded = {});
// The central particle and, for radius > 0, every other non-excluded particle whose centre
// lies within `radius` of it (minimum image). Ascending indices.
std::vector<std::size_t> source_particles(const Packing& p, double radius, const std::vector<bool>& excluded = {});
// d(d_i)/d(delta_d): 1 for sources, 0 otherwise.
std::vector<double> inflation_rate(std::size_t n, const std::vector<std::size_t>& sources);

// g = dF/d(delta_d) at fixed positions (3N): for every contact, the contact distance grows by
// (rate_i + rate_j)/2 per unit delta_d, so the force on j grows by k_n (rate_i + rate_j)/2 n_ij,
// k_n the law's stiffness at the contact's overlap (Hookean: k).
// Only contacts between active particles count.
std::vector<double> source_force(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                 std::span<const double> rate, const std::vector<bool>& active);

// The force scale F of an inflation per unit delta_d (F = inflation_force_scale * delta_d):
// the first-order force change of a contact of `source` when its diameter grows by delta_d,
// k_n delta_d / 2, with k_n the law's stiffness at the mean overlap of the source's contacts
// (Hookean: F = k delta_d / 2, PROTOCOL.md). Throws std::invalid_argument if the source has no
// contact.
double inflation_force_scale(const Packing& p, const NeighbourList& nlist, const ContactLaw& law, std::size_t source);

struct ContactChanges {
  std::size_t broken = 0;  // in contact before, not after
  std::size_t made = 0;    // not in contact before, in contact after
};
// Compares the contact sets of two states of the same particles, each with a neighbour list
// built for it.
ContactChanges contact_changes(const Packing& before, const NeighbourList& before_nlist, const Packing& after,
                               const NeighbourList& after_nlist, const ContactLaw& law);

struct NonlinearResponse {
  Packing final;                       // relaxed with the inflated diameters
  FireResult relax;
  std::vector<double> displacement;    // 3N, minimum image of final - initial
  std::vector<SymTensor> stress_change;// sigma(final) - sigma(initial), per particle
  ContactChanges changes;
  double max_displacement = 0;         // d
};

// Inflates the sources by delta_d * rate and relaxes with FIRE from `relaxed` (same box), whose
// neighbour list `state` holds (for the initial stress and contact set). Does not throw on
// non-convergence: check relax.status (require_converged).
NonlinearResponse nonlinear_response(const Packing& relaxed, const ResponseState& state, std::span<const double> rate,
                                     double delta_d, const ContactLaw& law, const FireParams& fire);
// The same, building the state with the FIRE skin.
NonlinearResponse nonlinear_response(const Packing& relaxed, std::span<const double> rate, double delta_d,
                                     const ContactLaw& law, const FireParams& fire);

}  // namespace gp
