#pragma once
// `greenpack respond`: the stress response of one packing file.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "cli/parameter_flags.hpp"
#include "stages/response_stage.hpp"
#include "workflow/workflow.hpp"

namespace gp::cli {

void add_respond_command(CLI::App& app);

// The parameters the flags of `respond` ask for, for the packing `rp` (read from `packing_path`,
// named in messages): by the rules of a workflow's (workflows/README.md), checked against the
// packing's box. Of the result, .response and .analysis are the response's parameters and
// .packing the packing's: with `relax`, its f_tol is the tighter of its own and --f-tol, the
// target of relax_first. Shared with the Python module.
Workflow respond_workflow(const ParameterFlags& flags, const RelaxedPacking& rp, const std::string& packing_path,
                          bool relax);

// The packing as the response sees it, `target` being respond_workflow's .packing: read with
// --law's contact law when it differs from its own (io::use_contact_law; without `relax`, refused
// unless in equilibrium under that law), then with `relax` (--relax) relaxed with FIRE to
// `target`'s f_tol unless it meets it already, said on stderr naming `path`.
void prepare_packing(RelaxedPacking& rp, const PackingSpec& target, const std::string& path, bool relax);

// Where --relax --out OUT keeps the relaxed packing: beside OUT, named OUT with .packing.h5 in
// place of its extension (r.h5 -> r.packing.h5).
std::filesystem::path relaxed_packing_path(const std::filesystem::path& out);

// Writes the response file `out` (io::write_response_file). With `relaxed` (respond --relax,
// Python's relax=True), the packing the response is of is not the file it was read from: it is
// written to relaxed_packing_path(out) and the response names that as its packing_file, so that
// `greenpack export OUT` pairs the displacements with the positions they start from. Else the
// response names `packing_path`.
void save_response(const std::filesystem::path& out, const ResponseResult& result, const ResponseSpec& spec,
                   const RelaxedPacking& rp, const std::string& packing_path, bool relaxed);

}  // namespace gp::cli
