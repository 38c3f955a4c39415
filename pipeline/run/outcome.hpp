#pragma once
// What a stage of the run graph (run/stage.hpp) did for one realisation.
#include <optional>
#include <string_view>

namespace gp {

// `deferred` is never recorded: the stage waits for another process's cache entry and runs
// again (run/stage_cache.hpp). summary.json and the MPI records carry the names.
enum class Outcome { computed, cached, skipped, failed, deferred };
std::string_view to_string(Outcome o);
// The inverse of to_string (MPI records carry names); nullopt for another word.
std::optional<Outcome> parse_outcome(std::string_view name);

}  // namespace gp
