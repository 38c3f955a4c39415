#include "kernels/response/linear_response.hpp"

#include <stdexcept>
#include <string>

namespace gp {

LinearResponse linear_response(const Packing& relaxed, const ResponseState& state, const Source& source,
                               const ContactLaw& law, const CgParams& cg) {
  const ContactNetwork& net = state.network;
  LinearResponse out;
  for (std::size_t i = 0; i < relaxed.size(); ++i) out.rattlers += net.rattler[i];
  for (std::size_t i : source.particles)
    if (net.rattler[i])
      throw std::invalid_argument("source particle " + std::to_string(i) + " is a rattler (" +
                                  std::to_string(net.degree[i]) + " contacts): nothing to perturb");
  const std::vector<bool> active = state.active();
  const HessianOperator h(relaxed, state.nlist, law, active);
  std::vector<double> g = source_force(relaxed, state.nlist, law, source.diameter_rate, active);
  if (source.has_load())
    for (std::size_t c = 0; c < g.size(); ++c) g[c] += source.load[c];
  out.displacement_rate.assign(g.size(), 0.0);
  out.solve = solve_cg(h, g, out.displacement_rate, cg);
  out.stress_rate = stress_rate(relaxed, state.nlist, law, out.displacement_rate, source.diameter_rate, active,
                                volume_per_particle(relaxed));
  return out;
}

LinearResponse linear_response(const Packing& relaxed, const Source& source, const ContactLaw& law,
                               const CgParams& cg) {
  return linear_response(relaxed, response_state(relaxed, law), source, law, cg);
}

}  // namespace gp
