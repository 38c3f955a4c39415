#pragma once
// `greenpack respond`: the stress response of one packing file.
#include <CLI/CLI.hpp>
#include <string>

#include "cli/parameter_flags.hpp"
#include "stages/response_stage.hpp"

namespace gp::cli {

void add_respond_command(CLI::App& app);

// The response parameters the flags of `respond` ask for, for the packing `rp` (read from
// `packing_path`, named in messages): by the rules of a workflow's (workflows/README.md),
// checked against the packing's box. Shared with the Python module.
ResponseSpec response_spec(const ParameterFlags& flags, const RelaxedPacking& rp, const std::string& packing_path);

}  // namespace gp::cli
