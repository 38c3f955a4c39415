#pragma once
// Response files: the stress response of one packing. Format: docs/FORMAT.md.
#include <filesystem>

#include "stages/response_stage.hpp"
#include "workflow/workflow.hpp"

namespace gp::io {

inline constexpr const char* response_format = "greenpack-response/2";

// Atomic write. `packing_path` is recorded for provenance; the parameter records of the
// response stage (in /response) and of the packing it responds to (in /response/packing) let
// the stage cache recompute the file's key (io/parameter_record.hpp).
void write_response_file(const std::filesystem::path& path, const ResponseResult& result,
                         const ResponseSpec& spec, const RelaxedPacking& packing,
                         const std::string& packing_path);

// What the ensemble stage needs back from a cached response: sources, slab and, per run,
// its figures, the six-face mean map, central cut and azimuthal mean of every depth and the
// side view. Per-particle displacements and stresses and the single-face maps stay in the
// file (left empty here). With `parameters`, its packing and response are set from the
// file's parameter records (a parameter the file lacks keeps its value there). FileError
// naming what is missing or damaged.
ResponseResult read_response_summary(const std::filesystem::path& path, Workflow* parameters = nullptr);

}  // namespace gp::io
