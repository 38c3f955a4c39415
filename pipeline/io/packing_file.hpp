#pragma once
// Packing files: one relaxed packing with its provenance. Format: docs/FORMAT.md.
#include <filesystem>
#include <string>

#include "stages/packing_stages.hpp"

namespace gp::io {

inline constexpr const char* packing_format = "greenpack-packing/1";

// Atomic write (atomic_file.hpp). A non-empty `cache_key` (the stage key's text,
// run/stage_keys.hpp) is stored as the attribute `cache_key`, for the stage cache.
void write_packing_file(const std::filesystem::path& path, const RelaxedPacking& packing,
                        const std::string& cache_key = {});

struct PackingReadOptions {
  // Refuse a packing whose measured max|F| is not below its own f_tol (packing_checks.hpp).
  bool require_equilibrium = true;
  // Non-empty: the file's `cache_key` must be exactly this (CacheMismatch otherwise).
  std::string cache_key;
};

// Reads and checks a packing file: format, types (float64), shapes, the recorded parameters
// (PackingSpec::validate: k finite and positive, ...), finite positions in [0, L), positive
// diameters, no coincident centres, and then the forces: rp.relax.final.max_force is the
// max|F| recomputed from the stored state, not the stored `residual`. Throws FileError naming
// the file and what is missing, malformed or out of equilibrium.
RelaxedPacking read_packing_file(const std::filesystem::path& path, const PackingReadOptions& options = {});

}  // namespace gp::io
