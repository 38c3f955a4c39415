#pragma once
// The workflow key packing.file (workflows/README.md, "A packing from a file"): a workflow whose
// one packing is a file, read through read_any_packing (io/import_packing.hpp), so any format
// `respond` reads is accepted.
//
// The packing is given the workflow's packing settings (k, law, the relax.* keys) and the marks
// of a packing that is not from the FCC protocol (mark_imported: cells = 1, all 4 sites
// removed, phi measured, so maps use slab 1 d), and its seed is the file's content checksum:
// the packing cache key (run/stage_keys.hpp) follows the file's bytes, not its path or mtime,
// and the key of every FCC packing stays as it was.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "io/file_errors.hpp"
#include "io/import_packing.hpp"

namespace gp::io {

// FNV-1a (io/fnv1a_hash.hpp) of the file's bytes; FileError naming the file if
// it cannot be read.
std::uint64_t content_checksum(const std::filesystem::path& path);

// What the workflow reader needs of the file: its particles (for L, N and phi), its checksum
// and the configuration name (the file's stem).
struct WorkflowPacking {
  Packing packing;
  std::uint64_t checksum = 0;
  std::string name;
  std::optional<PackingSpec> recorded;  // a greenpack packing file's parameter record
};

// Reads and checks the file (FileError naming it: missing, not a packing any reader takes,
// malformed); equilibrium is not required here, the workflow's relax stage brings the packing
// to relax.f_tol (a packing already below it is kept bit for bit, FIRE takes no step).
WorkflowPacking read_workflow_packing(const std::filesystem::path& path);

// Empty, or why the workflow's contact law and stiffness (`settings`) may not be used on the
// file: a greenpack packing file records the law and k it is an equilibrium of, and relaxing it
// under others would silently make another packing.
std::string recorded_law_problem(const PackingSpec& settings, const WorkflowPacking& file);

// The packing spec of a workflow with this file: `settings` (the workflow's k, law and FIRE
// settings) marked as imported, seed = checksum.
PackingSpec workflow_packing_spec(PackingSpec settings, const WorkflowPacking& file);

// The particles for the generate stage: FileError if the file's content is no longer the one
// whose checksum keys the packing (`checksum`, the spec's seed), e.g. edited since the workflow
// was read.
Packing read_workflow_particles(const std::filesystem::path& path, std::uint64_t checksum);

}  // namespace gp::io
