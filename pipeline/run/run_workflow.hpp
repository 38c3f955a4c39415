#pragma once
// `greenpack run`: the TBB flow graph over realisations,
//
//   generate -> defect -> relax -> perturb -> stress -> fit -> ensemble (join)
//
// Realisations flow through concurrently and each stage's kernels are parallel inside; TBB
// nests both in one thread pool, so the process never runs more threads than its budget
// (--threads). A realisation is the unit of work, keyed by (config, index): nothing in a stage
// depends on another realisation, so the units are spread over the ranks of an MPI job
// (run/ranks.hpp, docs/scaling.md) with the same results.
//
// Caching and resume: the relax stage stores its packing, and the stress stage its response,
// in the cache directory under a key of all parameters that determine them (stage_keys.hpp),
// written atomically and checked when read (stage_cache.hpp: a damaged or mismatched file is
// computed again). A stage whose file is intact is loaded instead of computed, so a rerun, an
// interrupted run (Ctrl-C, SIGTERM, kill -9) or another workflow sharing the packings resumes
// where it stopped with the same results; concurrent runs sharing the cache compute each entry
// once (docs/concurrency.md). Two configurations with the same M are computed once.
// An interrupt (run/interrupt.hpp) stops the solvers within an iteration; the stages it cut
// short are not stored and are reported as interrupted.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "results/ensemble_results.hpp"
#include "workflow/workflow.hpp"

namespace gp {

struct RunOptions {
  std::filesystem::path out_dir;    // results, summary, figures
  std::filesystem::path cache_dir;  // stage files, shared between workflows
  bool quiet = false;
};

struct RunReport {
  EnsembleResults results;
  std::map<std::string, std::map<std::string, std::size_t>> outcomes;  // stage -> outcome -> count
  std::size_t failed = 0;           // realisations with a failed stage
  bool interrupted = false;
  double wall_seconds = 0;
  int ranks = 1;                    // MPI ranks of the job (run/ranks.hpp)
  std::vector<std::vector<int>> realisation_ranks;  // per config, per realisation: the rank that computed it
  // A rank other than 0 of a multi-rank job: its realisations went to rank 0, which summarises
  // and writes the outputs; nothing else here is set.
  bool summarised_elsewhere = false;
};

// Runs every realisation of the workflow and summarises them; in an MPI job (run/ranks.hpp)
// this rank's share, rank 0 then reading the others' from the cache and summarising all. Never throws for a failing
// realisation: it is reported in results.failures and counted in `failed`. Throws
// io::WriteError if the output folder cannot be created; a cache that cannot be written is
// only warned about (stage_cache.hpp).
RunReport run_workflow(const Workflow& workflow, const RunOptions& options);

}  // namespace gp
