#include "stages/packing_stages.hpp"

#include <stdexcept>

#include "kernels/generation/lattice.hpp"
#include "kernels/generation/random_packing.hpp"

namespace gp {

Packing generate_lattice(const PackingSpec& spec) {
  if (spec.random()) return make_random_packing(spec.particles, spec.phi, parse_dispersity(spec.dispersity), spec.seed);
  return make_fcc({spec.cells, spec.phi});
}

Packing add_defects(const Packing& lattice, const PackingSpec& spec) {
  if (spec.remove == 0) return lattice;
  return remove_sites(lattice, spec.remove, spec.seed, spec.phi);
}

RelaxedPacking relax_packing(Packing packing, const PackingSpec& spec, const std::string& context) {
  validate(packing);
  RelaxedPacking out;
  out.spec = spec;
  const ContactLaw contact = spec.contact_law();
  out.relax = minimise_fire(packing, contact, spec.fire);
  require_converged(out.relax, spec.fire, "relax (" + context + ")");
  NeighbourList nlist(spec.fire.skin);
  nlist.build(packing);
  out.stats = contact_statistics(packing, nlist, contact);
  out.packing = std::move(packing);
  return out;
}

RelaxedPacking make_relaxed_packing(const PackingSpec& spec, const std::string& context) {
  return relax_packing(add_defects(generate_lattice(spec), spec), spec, context);
}

}  // namespace gp
