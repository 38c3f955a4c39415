#pragma once
// One realisation flowing through the run graph: its identity, cache paths, the data each
// stage hands to the next, and what happened (timings, cache hits, failure).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "results/ensemble_results.hpp"
#include "run/stage_keys.hpp"

namespace gp {

struct Realisation {
  std::size_t config = 0;        // index into Workflow::configs
  std::size_t index = 0;         // realisation number within the config
  std::string label;             // "C2, realisation 3" for messages (the seed is in the packing file)
  PackingSpec spec;              // with remove and seed set
  StageKey packing_key, response_key;
  std::filesystem::path packing_path, response_path;  // in the cache

  Packing lattice, defected;     // generate -> defect -> relax (dropped when used)
  RelaxedPacking relaxed;
  ResponseResult response;
  std::vector<std::vector<CutFeatures>> features;  // fit: per run, per depth

  std::map<std::string, double> seconds;        // per stage
  std::map<std::string, std::string> outcome;   // per stage: computed | cached | failed | skipped
  std::string failure;                          // empty unless a stage failed
};

using RealisationPtr = std::shared_ptr<Realisation>;

}  // namespace gp
