#pragma once
// The exit status of every greenpack command, one table (docs/exit-codes.md, kept equal to
// this by tests/hostile/exit_codes.sh).
namespace gp::cli {

enum ExitCode : int {
  exit_done = 0,           // everything asked for was done
  exit_failed = 1,         // a computation failed (non-convergence, NaN, stagnation, a figure)
  exit_bad_input = 2,      // flags, values, workflow or input files, or a refused output path
  exit_write_failed = 3,   // an output or the output folder could not be written
  exit_interrupted = 130,  // SIGINT or SIGTERM; finished stages are kept
};

}  // namespace gp::cli
