#pragma once
// Exact linear response (docs/protocol.md "Perturb", beyond the paper): at the relaxed state solve
// H u = g for the displacement per unit of the source's amplitude, with rattlers excluded and
// translations projected out, then the first-order stress change. g is the first-order force
// change at fixed positions, source_force(diameter_rate) + load (source.hpp). Being linear,
// one solve serves every amplitude: the response to amplitude a is a times these rates. It is
// the a -> 0 limit of nonlinear_response.
#include <vector>

#include "kernels/minimise/conjugate_gradient.hpp"
#include "kernels/interaction/contacts.hpp"
#include "kernels/response/perturbation.hpp"
#include "kernels/response/response_state.hpp"
#include "kernels/response/source.hpp"

namespace gp {

struct LinearResponse {
  std::vector<double> displacement_rate;  // du/da, 3N, d per unit amplitude
  std::vector<SymTensor> stress_rate;     // d sigma_i/da, (k/d) per unit amplitude
  CgResult solve;
  std::size_t rattlers = 0;
};

// At `relaxed`, whose neighbour list and contact network `state` holds. Throws
// std::invalid_argument if the source acts on a rattler (it carries no load to perturb). Does
// not throw on solver failure: check solve.status (require_converged).
LinearResponse linear_response(const Packing& relaxed, const ResponseState& state, const Source& source,
                               const ContactLaw& law, const CgParams& cg);
// The same, building the state.
LinearResponse linear_response(const Packing& relaxed, const Source& source, const ContactLaw& law,
                               const CgParams& cg);

}  // namespace gp
