#pragma once
// Response files: the stress response of one packing. Format: docs/FORMAT.md.
#include <filesystem>

#include "stages/response_stage.hpp"

namespace gp::io {

inline constexpr const char* response_format = "greenpack-response/2";

// Atomic write. `packing_path` is recorded for provenance.
void write_response_file(const std::filesystem::path& path, const ResponseResult& result,
                         const ResponseSpec& spec, const RelaxedPacking& packing,
                         const std::string& packing_path);

// What the ensemble stage needs back from a cached response: sources, slab and, per run,
// its figures, the six-face mean map, central cut and azimuthal mean of every depth and the
// side view. Per-particle displacements and stresses and the single-face maps stay in the
// file (left empty here). FileError naming what is missing.
ResponseResult read_response_summary(const std::filesystem::path& path);

}  // namespace gp::io
