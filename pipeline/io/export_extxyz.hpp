#pragma once
// Extended XYZ (the format of OVITO, ASE and QUIP): one frame, the comment line carrying the
// periodic cell (Lattice, Origin, pbc), the column layout (Properties) and the units.
#include <filesystem>

#include "io/particle_export.hpp"

namespace gp::io {

// Columns: species (X: a sphere, no element), then every field of the table in its order, as
// name:R:width or name:I:width. Written atomically.
void write_extxyz(const std::filesystem::path& path, const ParticleTable& table);

}  // namespace gp::io
