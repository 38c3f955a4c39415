#pragma once
// The nonlinear response of docs/protocol.md "Perturb": the source applied at a finite
// amplitude, the re-relaxation, and the contact changes. The source itself is source.hpp's.
#include <cstddef>
#include <span>
#include <vector>

#include "kernels/minimise/fire.hpp"
#include "kernels/response/response_state.hpp"
#include "kernels/response/source.hpp"
#include "kernels/stress/stress.hpp"

namespace gp {

struct ContactChanges {
  std::size_t broken = 0;  // in contact before, not after
  std::size_t made = 0;    // not in contact before, in contact after
};
// Compares the contact sets of two states of the same particles, each with a neighbour list
// built for it.
ContactChanges contact_changes(const Packing& before, const NeighbourList& before_nlist, const Packing& after,
                               const NeighbourList& after_nlist, const ContactLaw& law);

// The contacts the linear response would break and make at amplitude delta_d: every pair of
// active particles in the list (contacts and near misses within its skin) whose overlap
// d_ij - r_ij (d_ij the law's contact distance) changes sign when the positions move by
// delta_d u and the diameters by delta_d diameter_rate (u and diameter_rate per unit amplitude,
// source.hpp), to first order in delta_d. Pairs with a rattler are left out: the linear
// model holds rattlers still, while in the packing they rearrange freely. The list's skin
// bounds the gaps it sees: contact_list_skin = 0.01 d covers every closing for relative
// displacements below 0.01 d (delta_d <= 1e-2 moves neighbours by a few 1e-3 d at most).
ContactChanges linear_contact_changes(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                      std::span<const double> u, std::span<const double> diameter_rate,
                                      const std::vector<bool>& active, double delta_d);

struct NonlinearResponse {
  Packing final;                       // relaxed with the source applied
  FireResult relax;
  std::vector<double> displacement;    // 3N, minimum image of final - initial
  std::vector<SymTensor> stress_change;// sigma(final) - sigma(initial), per particle
  ContactChanges changes;
  double max_displacement = 0;         // d
};

// Applies the source at `amplitude` (the diameters grow by amplitude * diameter_rate, the
// constant forces amplitude * load are added) and relaxes with FIRE from `relaxed` (same box),
// whose neighbour list `state` holds (for the initial stress and contact set). The stress is
// the contact stress of both states (stress.hpp); the external forces enter no particle's
// stress (docs/response.md, "Sources"). Does not throw on non-convergence: check relax.status
// (require_converged).
NonlinearResponse nonlinear_response(const Packing& relaxed, const ResponseState& state, const Source& source,
                                     double amplitude, const ContactLaw& law, const FireParams& fire);
// The same, building the state.
NonlinearResponse nonlinear_response(const Packing& relaxed, const Source& source, double amplitude,
                                     const ContactLaw& law, const FireParams& fire);

}  // namespace gp
