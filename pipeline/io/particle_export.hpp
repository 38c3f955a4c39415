#pragma once
// The per-particle table that the visualiser exports write (extended XYZ, XDMF + HDF5, LAMMPS
// dump; docs/FORMAT.md "Exports"): one packing, and optionally one response run of it.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "stages/response_stage.hpp"

namespace gp::io {

// One per-particle quantity: `columns` values per particle (row-major N x columns), each
// column named (x, y, z; sxx ... syz), integer-valued or real, with its unit.
struct ParticleField {
  std::string name;                  // "position", "diameter", "displacement", "stress", ...
  std::vector<std::string> columns;  // one name per component
  bool integer = false;              // counts and 0/1 flags
  std::string unit;                  // "d", "k/d", "1" (dimensionless)
  std::string meaning;
  std::vector<double> values;

  std::size_t width() const { return columns.size(); }
  // Component c of particle i as text: an integer, or the shortest digits that read back to
  // the same double.
  std::string text(std::size_t i, std::size_t c) const;
};

struct ParticleTable {
  double L = 0;           // periodic cube [0, L)^3, d
  std::size_t N = 0;
  std::string origin;     // what the table was made from, for the files' comments
  std::vector<ParticleField> fields;  // position first
};

// The table of a relaxed packing: position, diameter, contact count and rattler flag (from its
// own contact network), and, given a response run of it, displacement, the six components of
// the per-particle stress change (xx, yy, zz, xy, xz, yz) and the source flag. Without a run the
// stress is the packing's own per-particle stress and there is no displacement.
ParticleTable particle_table(const RelaxedPacking& rp, const ResponseRun* run,
                             const std::vector<std::size_t>& sources, const std::string& origin);

// The table of a packing file, or of run `run` of a response file, whose packing is read from
// `packing` if given, else from the response file's packing_file attribute (relative to the
// response file's folder, then to the working directory). FileError naming the file.
ParticleTable particle_table_of_file(const std::filesystem::path& file, std::size_t run,
                                     const std::filesystem::path& packing);

}  // namespace gp::io
