#pragma once
// Options every command shares.
#include <CLI/CLI.hpp>
#include <string>

namespace gp::cli {

// Rejects an empty argument ("--out ''" would otherwise write nothing and exit 0).
CLI::Validator non_empty_path();

// The global options, accepted before and after the subcommand alike:
// `greenpack --threads 2 run W` and `greenpack run W --threads 2`. Adds them to `app` and to
// each of its subcommands (call after the subcommands are added), storing into `threads` and
// `hessian` (the Hessian storage's name, kernels/interaction/hessian.hpp). Neither changes a
// result, so neither enters a cache key.
void add_global_options(CLI::App& app, int& threads, std::string& hessian);

}  // namespace gp::cli
