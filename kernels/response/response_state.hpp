#pragma once
// The relaxed state's neighbour list and contact network, which the response needs in several
// places: the source choice (rattlers are passed over), the linear solve (Hessian, source
// force and stress rate, all over the contacts among non-rattlers), and each nonlinear
// re-relaxation's initial stress and contact set. Built once per packing and shared, so the
// perturb stage pays for one neighbour-list build however many methods and delta_d it runs.
#include <vector>

#include "kernels/interaction/contacts.hpp"

namespace gp {

struct ResponseState {
  NeighbourList nlist;
  ContactNetwork network;
  // The non-rattlers: the particles the linear response moves.
  std::vector<bool> active() const;
};

// The lists here serve contacts only (r < d_ij, a pair inside any skin), so they are built with
// a small skin, contact_list_skin: half the cell candidates of the relax stage's 0.3, and the
// same contacts in the same (sorted) order, so the same bits. Throws as NeighbourList::build.
inline constexpr double contact_list_skin = 0.01;  // d
ResponseState response_state(const Packing& relaxed, const ContactLaw& law);

}  // namespace gp
