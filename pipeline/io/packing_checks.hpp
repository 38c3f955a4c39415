#pragma once
// What a packing file claims, checked against its contents: the stored `residual` attribute is
// never trusted, the forces are recomputed from the stored positions, diameters and box.
#include <string>

#include "stages/packing_stages.hpp"

namespace gp::io {

// Centres closer than this fraction of their contact distance are refused as coincident: no
// relaxed soft-sphere packing has overlaps near a diameter, and the force direction of such a
// pair is set by round-off.
inline constexpr double coincident_fraction = 1e-6;

// max_i |F_i| of the packing as stored, with its own k and skin. Throws FileError naming
// `where` for coincident centres (with the pair and its distance) or a packing the kernels
// refuse.
double measure_residual(const RelaxedPacking& rp, const std::string& where);

// Throws FileError unless rp.relax.final.max_force (the measured one) is below the packing's
// own f_tol: "not in equilibrium: max|F| = X measured (the file records Y) is not below its
// f_tol = Z".
void require_equilibrium(const RelaxedPacking& rp, double recorded_residual, const std::string& where);

}  // namespace gp::io
