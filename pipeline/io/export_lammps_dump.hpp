#pragma once
// LAMMPS text dump (one snapshot, `ITEM: ATOMS id type ...`), read by LAMMPS's read_dump and by
// OVITO. Box 0..L periodic on all axes; id = particle index + 1, type 1.
#include <filesystem>

#include "io/particle_export.hpp"

namespace gp::io {

// Columns: id type, then every column of every field in the table's order (x y z diameter dx
// dy dz sxx syy szz sxy sxz syz contacts rattler source). Written atomically.
void write_lammps_dump(const std::filesystem::path& path, const ParticleTable& table);

}  // namespace gp::io
