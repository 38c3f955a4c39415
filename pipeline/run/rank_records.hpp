#pragma once
// What a rank tells rank 0 about the realisations it computed (run/ranks.hpp): per realisation
// its stage outcomes, stage timings and failure; for the rank, whether it was interrupted. The
// results themselves are not sent: they are in the shared cache, and rank 0 reads them there,
// as a rerun of the same workflow would, so its outputs have the bits of a one-process run.
#include <string>
#include <vector>

#include "run/realisation.hpp"

namespace gp {

// `mine` are positions in `planned` (the realisations to compute, in (config, index) order).
std::string rank_records(const std::vector<RealisationPtr>& planned, const std::vector<std::size_t>& mine,
                         bool interrupted);

// Applies the records rank `from` sent to the realisations of `planned` they name (setting
// their rank, outcomes, timings and failure); returns whether that rank was interrupted.
// Throws std::runtime_error for records that do not fit the plan (ranks given different
// workflows).
bool apply_rank_records(const std::string& text, int from, const std::vector<RealisationPtr>& planned);

}  // namespace gp
