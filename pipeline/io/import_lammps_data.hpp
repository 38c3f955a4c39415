#pragma once
// LAMMPS data files (read_data's format) as a packing: a cubic periodic box and an Atoms section
// in atom_style sphere (id type diameter density x y z [ix iy iz]) or atomic (id type x y z
// [ix iy iz], diameter 1 d; or id type x y z diameter [ix iy iz], the diameter column of a
// polydisperse atomic file). The style is the section's "# style" comment, else told by the
// column count (7 or 10: sphere). Lengths in d; positions wrapped into [0, L).
#include <filesystem>

#include "kernels/core/packing.hpp"

namespace gp::io {

// FileError "file:line: ..." for a malformed header or line, a box that is not a cube,
// a tilted box, a missing or repeated atom id, and everything imported_packing checks.
Packing read_lammps_data(const std::filesystem::path& path);

}  // namespace gp::io
