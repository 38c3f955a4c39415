#pragma once
// Results files: what a workflow run produced (gp::EnsembleResults), written by `greenpack run`
// as DIR/results.h5 and read back by `greenpack render`. Format: docs/FORMAT.md, "Results file".
#include <filesystem>

#include "results/ensemble_results.hpp"

namespace gp::io {

inline constexpr const char* results_format = "greenpack-results/2";

// Atomic write (temporary file, then rename). Throws FileError naming the file, e.g. for a
// configuration name that cannot be an HDF5 group name (empty, '.', or containing '/'), or
// two configurations with the same name.
void write_results_file(const std::filesystem::path& path, const EnsembleResults& results);
// The bytes write_results_file writes, for a caller that commits several files together
// (run/run_outputs.hpp); `path` names the file in messages.
std::string results_file_image(const std::filesystem::path& path, const EnsembleResults& results);

// Reads every field back as written (NaN stays NaN, absent optionals stay absent). Throws
// FileError naming the file, the group and the missing or malformed item; an empty or foreign
// HDF5 file is reported as "no /results group (not a greenpack results file)".
EnsembleResults read_results_file(const std::filesystem::path& path);

}  // namespace gp::io
