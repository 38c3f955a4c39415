#pragma once
// Packing files: one relaxed packing with its provenance. Format: docs/FORMAT.md.
#include <filesystem>
#include <string>

#include "stages/packing_stages.hpp"

namespace gp::io {

inline constexpr const char* packing_format = "greenpack-packing/1";

// Atomic write (atomic_file.hpp), with the packing stage's parameter record
// (io/parameter_record.hpp), from which the stage cache recomputes the file's key.
void write_packing_file(const std::filesystem::path& path, const RelaxedPacking& packing);

struct PackingReadOptions {
  // Refuse a packing whose measured max|F| is not below its own f_tol (packing_checks.hpp).
  bool require_equilibrium = true;
};

// Reads and checks a packing file: format, types (float64), shapes, the recorded parameters
// (PackingSpec::validate: k finite and positive, ...), finite positions in [0, L), positive
// diameters, no coincident centres, and then the forces: rp.relax.final.max_force is the
// max|F| recomputed from the stored state, not the stored `residual`. Throws FileError naming
// the file and what is missing, malformed or out of equilibrium.
RelaxedPacking read_packing_file(const std::filesystem::path& path, const PackingReadOptions& options = {});

}  // namespace gp::io
