#include "stages/packing_stages.hpp"

#include <cmath>
#include <stdexcept>

#include "kernels/core/format.hpp"
#include "kernels/generation/lattice.hpp"

namespace gp {

void PackingSpec::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (cells < 1 || cells > 128) bad("cells = " + std::to_string(cells) + " must lie in [1, 128]");
  if (!(phi > 0 && phi < 1)) bad("phi = " + format_number(phi) + " must lie in (0, 1)");
  if (!(std::isfinite(k) && k > 0)) bad("k must be finite and positive");
  contact_law();  // names the known laws if `law` is not one
  if (remove >= sites())
    bad("remove = " + std::to_string(remove) + " must be below the number of sites N = " +
        std::to_string(sites()));
  fire.validate();
}

Packing generate_lattice(const PackingSpec& spec) { return make_fcc({spec.cells, spec.phi}); }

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
  spec.validate();
  return relax_packing(add_defects(generate_lattice(spec), spec), spec, context);
}

}  // namespace gp
