#pragma once
// Results files: what a workflow run produced (gp::EnsembleResults), written by `greenpack run`
// as DIR/results.h5 and read back by `greenpack render`. Format: docs/FORMAT.md, "Results file".
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "results/ensemble_results.hpp"

namespace gp::io {

inline constexpr const char* results_format = "greenpack-results/3";
// The previous format: the same layout without units and with fixed-length ASCII attribute
// strings; still read.
inline constexpr const char* results_format_without_units = "greenpack-results/2";

// The labels of results.h5's groups (docs/FORMAT.md, "Index"), derived from the results: one
// row per depth of every response, and one per realisation. Written as /results/index and
// /results/realisations; the reader checks a stored index against the groups it reads.
struct ResultsIndexRow {
  std::string config, method;
  double delta_d = 0, depth = 0;         // d
  std::size_t response = 0, depth_index = 0;
  std::string group;                     // "configs/C2/response_0/depth_1", relative to /results
  bool operator==(const ResultsIndexRow&) const = default;
};
struct RealisationRow {
  std::string config;
  std::optional<std::uint64_t> seed;        // absent in files written before the index
  std::string packing_file, response_file;  // relative to the results folder ("" without response)
  bool operator==(const RealisationRow&) const = default;
};
std::vector<ResultsIndexRow> results_index(const EnsembleResults& results);
std::vector<RealisationRow> realisation_index(const EnsembleResults& results);

// Atomic write (temporary file, then rename). Throws FileError naming the file, e.g. for a
// configuration name that cannot be an HDF5 group name (empty, '.', or containing '/'), or
// two configurations with the same name.
void write_results_file(const std::filesystem::path& path, const EnsembleResults& results);
// The bytes write_results_file writes, for a caller that commits several files together
// (run/run_outputs.hpp); `path` names the file in messages.
std::string results_file_image(const std::filesystem::path& path, const EnsembleResults& results);

// Reads every field back as written (NaN stays NaN, absent optionals stay absent), except that
// a packing or response file that is not at its path relative to the file's folder (the
// results folder was moved, and the cache is elsewhere) but is in the recorded cache_dir under
// its name is given as that path instead, so a moved folder still renders. Throws
// FileError naming the file, the group and the missing or malformed item; an empty or foreign
// HDF5 file is reported as "no /results group (not a greenpack results file)".
EnsembleResults read_results_file(const std::filesystem::path& path);

}  // namespace gp::io
