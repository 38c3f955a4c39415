#pragma once
// The stages a realisation flows through, in order (run/stage.hpp):
//
//   generate -> defect -> relax -> perturb -> stress -> fit
//
// then the ensemble stage joins them (stages/ensemble_stage.hpp). Cache entries: relax stores
// the relaxed packing and generate finds it (then defect and relax report `cached`); perturb
// finds or claims the response and stress stores it. Their serialisers are
// io/packing_file.hpp and io/response_file.hpp, their keys run/stage_keys.hpp.
#include <vector>

#include "run/stage.hpp"
#include "run/stage_cache.hpp"
#include "workflow/workflow.hpp"

namespace gp {

// The stages of `workflow`; `response` is its response spec with the interrupt flag set.
// The stages refer to both arguments, which must outlive them.
std::vector<Stage> realisation_stages(const Workflow& workflow, const ResponseSpec& response);

// The file and the lock of a realisation's cache entry (Entry::none is a logic_error).
const std::filesystem::path& entry_path(const Realisation& u, Entry e);
std::optional<io::FileLock>& entry_lock(Realisation& u, Entry e);

}  // namespace gp
