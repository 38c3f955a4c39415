#pragma once
// Extended XYZ (one frame) as a packing: Lattice="L 0 0 0 L 0 0 0 L" (a cube), pbc all true
// if given, Properties with pos:R:3 and diameter:R:1 or radius:R:1 (else diameter 1 d); other
// columns are skipped. Lengths in d; positions wrapped into [0, L) (an Origin is subtracted).
#include <filesystem>

#include "kernels/core/packing.hpp"

namespace gp::io {

// FileError "file:line: ..." for a malformed count, comment or particle line, a cell that is
// not a cube, a non-periodic axis, and everything imported_packing checks.
Packing read_extxyz(const std::filesystem::path& path);

}  // namespace gp::io
