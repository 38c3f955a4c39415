#pragma once
// Contact network statistics of a packing (docs/protocol.md "Packings" 4).
//
// Two particles are in contact when r_ij < d_ij (the law's contact distance; the test is
// for_each_contact's, contact_loop.hpp). Rattlers are found iteratively: a particle
// with fewer than 4 contacts (the minimum for a frictionless sphere to be stable in 3D) is
// removed together with its contacts, and the count is repeated until no particle changes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernels/interaction/contact_law.hpp"
#include "kernels/neighbours/neighbour_list.hpp"
#include "kernels/core/packing.hpp"

namespace gp {

struct ContactStats {
  std::size_t particles = 0;
  std::size_t contacts = 0;             // N_c
  double z = 0;                         // 2 N_c / N
  std::size_t rattlers = 0;             // N_r
  std::size_t contacts_non_rattler = 0; // N_c' (both ends non-rattlers)
  double z_nr = 0;                      // 2 N_c' / (N - N_r); 0 if every particle rattles
  double f_av = 0;                      // mean contact force f(delta) over contacts, k d
  double mean_overlap = 0;              // mean of d_ij - r_ij over contacts, d
  double max_overlap = 0;               // d
  double pressure = 0;                  // tr(W) / (3 L^3), W the contact virial (forces.hpp), k/d
};

// Per-particle contact counts and rattler flags, shared by the statistics and the response
// solver (which must exclude rattlers).
struct ContactNetwork {
  std::vector<std::uint32_t> degree;  // contacts of each particle
  std::vector<bool> rattler;
  // The complement of rattler: the particles a Hessian keeps (hessian.hpp's active mask).
  std::vector<bool> non_rattlers() const;
};

ContactNetwork contact_network(const Packing& p, const NeighbourList& nlist, const ContactLaw& law);
ContactStats contact_statistics(const Packing& p, const NeighbourList& nlist, const ContactLaw& law);

}  // namespace gp
