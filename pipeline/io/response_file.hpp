#pragma once
// Response files: the stress response of one packing. Format: docs/FORMAT.md.
#include <filesystem>

#include "stages/response_stage.hpp"
#include "workflow/workflow.hpp"

namespace gp::io {

inline constexpr const char* response_format = "greenpack-response/3";

// Atomic write. `packing_path` is recorded for provenance, relative to the response file's
// folder (the stage cache stores both side by side); the parameter records of the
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

// The figures' readers (below) read only datasets whose layout greenpack-response/2 shares with
// this format (/3 changed the maps alone), so that a run made before /3 still draws its
// per-particle maps and Fig. 4's error bars.

// Each run's method, delta_d and F with, per depth, its depth, central cut (headline width) and
// background: what Fig. 4's per-realisation error bars need, without the maps. FileError naming
// what is missing or damaged.
ResponseResult read_response_cuts(const std::filesystem::path& path);

// The per-particle stress change of one run (method, delta_d) of a response file, with the
// central source and the slab: what a per-particle map needs, and no more of the file.
struct ResponseParticles {
  std::size_t source = 0;  // ResponseResult::centre
  double slab = 0;
  double force = 0;        // F of the run
  std::vector<SymTensor> stress;
};
// FileError naming the file when it has no run of that method and delta_d (equal to 1e-12
// relative) or the run is malformed.
ResponseParticles read_response_particles(const std::filesystem::path& path, const std::string& method,
                                          double delta_d);

}  // namespace gp::io
