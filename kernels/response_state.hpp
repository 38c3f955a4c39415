#pragma once
// The relaxed state's neighbour list and contact network, which the response needs in several
// places: the source choice (rattlers are passed over), the linear solve (Hessian, source
// force and stress rate, all over the contacts among non-rattlers), and each nonlinear
// re-relaxation's initial stress and contact set. Built once per packing and shared, so the
// perturb stage pays for one neighbour-list build however many methods and delta_d it runs.
#include <vector>

#include "contacts.hpp"

namespace gp {

struct ResponseState {
  NeighbourList nlist;
  ContactNetwork network;
  // The non-rattlers: the particles the linear response moves.
  std::vector<bool> active() const;
};

// Throws as NeighbourList::build.
ResponseState response_state(const Packing& relaxed, double skin);

}  // namespace gp
