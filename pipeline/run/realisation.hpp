#pragma once
// One realisation flowing through the run graph: its identity, cache paths, the data each
// stage hands to the next, and what happened (timings, cache hits, failure).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/file_lock.hpp"
#include "results/ensemble_results.hpp"
#include "run/stage_keys.hpp"

namespace gp {

struct Realisation {
  std::size_t config = 0;        // index into Workflow::configs
  std::size_t index = 0;         // realisation number within the config
  int rank = 0;                  // the MPI rank that computes it (run/ranks.hpp); 0 in one process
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

  // The earlier realisation with the same parameters (another configuration with the same M):
  // this one is not computed but takes its results. Null for the first.
  std::shared_ptr<const Realisation> same_as;
  bool packing_loaded = false;                  // the relaxed packing came from the cache
  // Cache entries this realisation is computing (run/stage_cache.hpp), held from the stage that
  // computes an entry to the one that stores it.
  std::optional<io::FileLock> packing_lock, response_lock;
  // Non-empty: the stage at which it stopped because another process holds its entry's lock;
  // it is resumed there once the lock is free.
  std::string deferred;
};

using RealisationPtr = std::shared_ptr<Realisation>;

}  // namespace gp
