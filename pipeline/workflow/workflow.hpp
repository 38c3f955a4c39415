#pragma once
// Workflow files: one TOML file describes an ensemble study. Its keys are the parameter table's
// (workflow/parameters.hpp; the schema in workflows/README.md is generated from it). Parsing
// validates everything before any work starts: types, ranges (those relative to the box in
// the smallest box), names, the tolerances against the source force and the sizes of the maps.
// Every error names the file, the line and the key, e.g.
// "workflows/c2.toml:7:7: packing.phi: = 1.2 must lie in (0, 0.99]".
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "results/analysis_settings.hpp"
#include "stages/response_stage.hpp"

namespace gp {

struct WorkflowError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct ConfigSpec {
  std::string name;         // e.g. "C2": a safe name (workflow/names.hpp)
  std::size_t removed = 0;  // M sites removed
  bool operator==(const ConfigSpec&) const = default;
};

struct Workflow {
  std::string name;              // a safe name (workflow/names.hpp): the output folder results/<name>
  std::string source;            // file name (for messages)
  std::string text;              // the TOML as read
  std::string accuracy = "default";  // the solver preset (workflow/accuracy.hpp)
  PackingSpec packing;           // cells, phi, k, fire; remove/seed set per realisation
  std::string packing_file;      // packing.file as given ("": the FCC protocol); io/import_workflow_packing.hpp
  std::vector<ConfigSpec> configs;  // ascending M, then name
  std::size_t realisations = 1;
  std::uint64_t seed = 1;
  bool respond = true;           // false when [perturb] is absent: packings only
  ResponseSpec response;         // delta_d, methods, radius, depths, grid, solver settings
  AnalysisSettings analysis;     // baseline, linear-regime exclusion, bootstrap
  std::vector<std::string> figures;
};

// Throws WorkflowError (file:line:column: key: problem) for malformed TOML, unknown keys,
// wrong types, unsafe names, out-of-range values, tolerances not far below the source force
// and maps beyond the size limits (workflow/derived_sizes.hpp), and (naming the file) for a
// file that is not a regular file or is larger than 1 MiB (io/bounded_read.hpp).
//
// `overrides` are "section.key=value" strings (value in TOML syntax, e.g.
// "packing.cells=6", "ensemble.realisations=1", "stress.depths=[2.0, 3.0]") applied on top of
// the file before validation, for quick variants of a study; errors in them are reported
// against "--set section.key".
Workflow parse_workflow_file(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});
Workflow parse_workflow_text(const std::string& text, const std::string& source,
                             const std::vector<std::string>& overrides = {});

// The seed of realisation r of a configuration: a SplitMix64 hash of (workflow seed, M, r),
// so realisations and configurations get independent, reproducible streams.
std::uint64_t realisation_seed(std::uint64_t seed, std::size_t removed, std::size_t realisation);

}  // namespace gp
