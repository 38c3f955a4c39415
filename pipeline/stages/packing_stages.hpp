#pragma once
// The first three pipeline stages: generate (FCC, or random positions) -> defect (remove sites,
// rescale; FCC only) -> relax (FIRE 2.0), with the parameters that determine them in one struct.
#include <cstddef>
#include <cstdint>
#include <string>

#include "kernels/interaction/contacts.hpp"
#include "kernels/minimise/fire.hpp"
#include "kernels/core/packing.hpp"

namespace gp {

struct PackingSpec {
  std::string protocol = "fcc-vacancies";  // fcc-vacancies, random (docs/jamming.md)
  int cells = 16;          // FCC cells a side, N = 4 cells^3 sites
  double phi = 0.742;      // volume fraction, kept through the defect step
  double k = 1.0;          // stiffness prefactor of the contact law
  std::string law = "hooke";  // contact law by registered name (contact_law.hpp): hooke, ...
  std::size_t remove = 0;  // sites removed (M); 0 keeps the perfect crystal
  std::uint64_t seed = 1;  // seeds the choice of removed sites
  FireParams fire;         // relaxation; fire.f_tol is the packing's f_tol
  // The random protocol (kernels/generation/random_packing.hpp): N particles of this size
  // distribution at uniform random positions, seeded by `seed`; cells and remove unused.
  std::size_t particles = 1000;
  std::string dispersity = "mono";  // mono, bidisperse

  bool random() const { return protocol == "random"; }

  std::size_t sites() const { return 4 * static_cast<std::size_t>(cells) * cells * cells; }
  // The law with its stiffness; throws std::invalid_argument for an unknown law name.
  ContactLaw contact_law() const { return make_contact_law(law, k); }
  // Ranges are the parameter table's (workflow/parameters.hpp), checked where the values are
  // read; the kernels guard what they need themselves.
};

struct RelaxedPacking {
  PackingSpec spec;
  Packing packing;
  FireResult relax;
  ContactStats stats;
};

Packing generate_lattice(const PackingSpec& spec);
Packing add_defects(const Packing& lattice, const PackingSpec& spec);
// Relaxes and measures; throws ConvergenceError("relax (<context>): ...") unless converged.
RelaxedPacking relax_packing(Packing packing, const PackingSpec& spec, const std::string& context);
// generate -> defect -> relax.
RelaxedPacking make_relaxed_packing(const PackingSpec& spec, const std::string& context);

}  // namespace gp
