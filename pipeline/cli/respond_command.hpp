#pragma once
// `greenpack respond`: the stress response of one packing file.
#include <CLI/CLI.hpp>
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

// --relax: relaxes `rp` with FIRE to `target`'s f_tol unless it meets it already, and says so on
// stderr, naming `path`.
void relax_first(RelaxedPacking& rp, const PackingSpec& target, const std::string& path);

}  // namespace gp::cli
