#pragma once
// `greenpack packing`: generate, defect and relax one packing, write it, print its statistics.
#include <CLI/CLI.hpp>
#include <string>

#include "cli/parameter_flags.hpp"
#include "stages/packing_stages.hpp"

namespace gp::cli {

void add_packing_command(CLI::App& app);

// The packing the flags of `packing` ask for (given values, else the preset's or the defaults),
// checked; and the context that names it in messages. Shared with the Python module.
PackingSpec packing_spec(const ParameterFlags& flags);
std::string packing_context(const PackingSpec& spec);

}  // namespace gp::cli
