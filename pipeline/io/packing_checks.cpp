#include "io/packing_checks.hpp"

#include <cmath>
#include <sstream>
#include <type_traits>
#include <vector>

#include "io/file_errors.hpp"
#include "kernels/interaction/forces.hpp"

namespace gp::io {

double measure_residual(const RelaxedPacking& rp, const std::string& where) {
  const Packing& p = rp.packing;
  try {
    const ContactLaw law = rp.spec.contact_law();
    NeighbourList nlist(rp.spec.fire.skin);
    nlist.build(p);
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t j : nlist.neighbours(i)) {
        if (j <= i) continue;
        const double r = norm(p.box.separation(p.position(i), p.position(j)));
        const double contact = with_law(law, [&](const auto& l) {
          return std::decay_t<decltype(l)>::contact_distance(p.diameters[i], p.diameters[j]);
        });
        if (r < coincident_fraction * contact) {
          std::ostringstream s;
          s << where << ": particles " << i << " and " << j << " are " << r << " d apart (coincident centres)";
          throw FileError(s.str());
        }
      }
    std::vector<double> forces(p.positions.size());
    return compute_forces(p, nlist, law, forces).max_force;
  } catch (const std::invalid_argument& e) {
    throw FileError(where + ": " + e.what());
  }
}

void require_equilibrium(const RelaxedPacking& rp, std::optional<double> recorded_residual, const std::string& where) {
  const double measured = rp.relax.final.max_force;
  if (measured < rp.spec.fire.f_tol) return;
  std::ostringstream s;
  s.precision(3);
  s << where << ": the packing is not in equilibrium: max|F| = " << measured << " measured from its positions";
  if (recorded_residual) s << " (the file records " << *recorded_residual << ")";
  s << " is not below its f_tol = " << rp.spec.fire.f_tol;
  if (!std::isfinite(measured)) s << " (non-finite forces)";
  throw FileError(s.str());
}

}  // namespace gp::io
