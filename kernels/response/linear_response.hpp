#pragma once
// Exact linear response (PROTOCOL.md "Perturb", beyond the paper): at the relaxed state solve
// H u = g for the displacement per unit delta_d, with rattlers excluded and translations
// projected out, then the first-order stress change. Being linear, one solve serves every
// delta_d: the response to delta_d is delta_d times these rates. It is the delta_d -> 0 limit
// of nonlinear_response.
#include <vector>

#include "kernels/minimise/conjugate_gradient.hpp"
#include "kernels/interaction/contacts.hpp"
#include "kernels/response/perturbation.hpp"
#include "kernels/response/response_state.hpp"

namespace gp {

struct LinearResponse {
  std::vector<double> displacement_rate;  // du/d(delta_d), 3N, d per d
  std::vector<SymTensor> stress_rate;     // d sigma_i/d(delta_d), (k/d) per d
  CgResult solve;
  std::size_t rattlers = 0;
};

// At `relaxed`, whose neighbour list and contact network `state` holds. Throws
// std::invalid_argument if a source is a rattler (it carries no load to perturb). Does not
// throw on solver failure: check solve.status (require_converged).
LinearResponse linear_response(const Packing& relaxed, const ResponseState& state, std::span<const double> rate,
                               const ContactLaw& law, const CgParams& cg);
// The same, building the state.
LinearResponse linear_response(const Packing& relaxed, std::span<const double> rate,
                               const ContactLaw& law, const CgParams& cg);

}  // namespace gp
