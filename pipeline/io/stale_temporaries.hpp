#pragma once
// Temporary files left by a writer that was killed before it could remove them (kill -9, a
// power cut): NAME.tmp.<pid>[.<n>] (atomic_file.hpp) whose process no longer exists. A run
// removes them from its output and cache folders when it starts, so they never accumulate.
#include <cstddef>
#include <filesystem>

namespace gp::io {

// Removes, in `folder` (not below it), every NAME.tmp.<pid> and NAME.tmp.<pid>.<n> whose pid is
// not a live process; with `unnamed_too`, also NAME.tmp (a writer that put no pid in the
// name), for a folder no other process writes (one whose lock the caller holds). Returns the
// number removed; a missing folder has none. NAME.tmp is removed only where NAME ends in an
// extension greenpack writes (.png, .pdf, .svg, .md, .json, .csv, .h5, and PLplot's .plplot).
std::size_t remove_stale_temporaries(const std::filesystem::path& folder, bool unnamed_too);

}  // namespace gp::io
