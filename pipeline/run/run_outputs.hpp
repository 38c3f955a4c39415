#pragma once
// The outputs of a run in its folder: summary.json (the numbers a reader wants first),
// profiles.csv (every ensemble-mean profile, one row per point) and results.h5 (everything,
// io/results_file.hpp).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "run/run_workflow.hpp"

namespace gp {

nlohmann::json summary_json(const RunReport& report);
std::string profiles_csv(const EnsembleResults& results);

// Writes summary.json, profiles.csv and results.h5 into `dir` as one change: all three go to
// temporaries that are written and synced first, and are renamed over the old files only once
// every write succeeded (io/atomic_file.hpp). A failure throws io::WriteError and leaves the
// previous three as they were, so they always belong to one run.
void write_run_outputs(const std::filesystem::path& dir, const RunReport& report);

}  // namespace gp
