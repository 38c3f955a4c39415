#pragma once
// What a render leaves in its output folder: figures/manifest.json lists the files of each
// figure family drawn there, and files of a drawn family's own naming that this render did not
// make (an earlier run's, or a crashed write's temporary files) are removed, so that a folder
// never mixes figures of two results unannounced.
#include <filesystem>
#include <string>
#include <vector>

namespace gp::figures::detail {

// Whether a file name is of the family's naming: fig2 owns "fig2.png", "fig2_pixels.svg" (not
// "fig20.png"); maps owns "maps_*.{png,pdf,svg}"; table owns "table1.{md,png,pdf,svg}"; each
// also owns its temporary files ("<name>.<pid>-<n>.tmp").
bool owned_by(const std::string& family, const std::string& file_name);

// The regular files of out_dir (not recursing) owned by one of `families` and not in `written`,
// removed; returns them.
std::vector<std::filesystem::path> remove_stale(const std::filesystem::path& out_dir,
                                                const std::vector<std::string>& families,
                                                const std::vector<std::filesystem::path>& written);

struct ManifestEntry {
  std::string family;
  std::vector<std::string> files;  // names in the folder
  double seconds = 0;               // wall time of this render's pages of the family, s
};
// Rewrites out_dir/manifest.json,
// {"figures": {family: {"results", "written_by", "files", "render_seconds"}}}:
// the entries of the families drawn now replace theirs, the others' are kept. `source` names
// the results drawn from.
void write_manifest(const std::filesystem::path& out_dir, const std::string& source,
                    const std::vector<ManifestEntry>& drawn);

}  // namespace gp::figures::detail
