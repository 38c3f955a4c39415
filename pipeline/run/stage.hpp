#pragma once
// A stage of the run graph (run/run_workflow.hpp): a name, the cache entry it claims before
// computing (the parameters of that entry's key are in run/stage_keys.hpp), and a body that
// loads the stage's result through its serialiser or computes and stores it, returning what
// it did. The graph is the list of stages in order (run/realisation_stages.hpp); adding a
// stage is one entry there, plus its kernel call in stages/ and, if it caches, its serialiser.
#include <functional>
#include <string>

#include "run/realisation.hpp"
#include "run/stage_cache.hpp"

namespace gp {

// The cache entries of a realisation (run/realisation.hpp): its relaxed packing and its response.
enum class Entry { none, packing, response };

struct Stage {
  std::string name;
  // The entry whose lock the stage claims before computing: when another process holds it,
  // the stage returns `deferred` and is resumed once the lock is free. none: never defers.
  Entry claims = Entry::none;
  // Runs for a realisation that has not failed, loading and storing through the cache;
  // exceptions become failures (run_workflow.cpp).
  std::function<Outcome(Realisation&, StageCache&)> run;
};

}  // namespace gp
