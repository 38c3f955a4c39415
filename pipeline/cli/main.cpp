// greenpack command-line entry point: global options, subcommands, and the error policy: one
// clear line and the exit status of docs/exit-codes.md (cli/exit_codes.hpp).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <tbb/global_control.h>

#include "cli/common_options.hpp"
#include "cli/exit_codes.hpp"
#include "cli/export_command.hpp"
#include "cli/inspect_command.hpp"
#include "cli/packing_command.hpp"
#include "cli/render_command.hpp"
#include "cli/respond_command.hpp"
#include "cli/run_command.hpp"
#include "greenpack/version.hpp"
#include "io/hdf5_file.hpp"
#include "kernels/interaction/hessian.hpp"
#include "kernels/core/heap_reuse.hpp"
#include "run/interrupt.hpp"
#include "run/ranks.hpp"

namespace {

// One line on stderr, then the exit status.
int report(const char* kind, const std::string& what, int status) {
  std::cerr << "greenpack: " << kind << ": " << what << '\n';
  return status;
}

}  // namespace

static int run_cli(int argc, char** argv) {
  gp::retain_freed_memory();  // stages and realisations reuse their pages (kernels/core/heap_reuse.hpp)
  gp::install_interrupt_handlers();  // SIGINT, SIGTERM: stop within an iteration, exit 130
  CLI::App app{"greenpack: Green's-function stress response of soft-sphere packings"};
  app.set_version_flag("--version", std::string("greenpack ") + gp::version_string);
  app.require_subcommand(1);
  int threads = 0;
  std::string hessian = "auto";
  std::unique_ptr<tbb::global_control> thread_cap;
  app.parse_complete_callback([&] {
    gp::set_default_hessian_storage(gp::parse_hessian_storage(hessian));
    if (threads > 0) {
      thread_cap = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                         static_cast<std::size_t>(threads));
      // llvmpipe (the offscreen renderer) starts its own threads: same budget.
      ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    }
  });
  gp::cli::add_packing_command(app);
  gp::cli::add_respond_command(app);
  gp::cli::add_run_command(app);
  gp::cli::add_inspect_command(app);
  gp::cli::add_render_command(app);
  gp::cli::add_export_command(app);
  gp::cli::add_global_options(app, threads, hessian);

  using namespace gp::cli;
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {  // a command's own exit status
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_bad_input;
  } catch (const gp::Cancelled& e) {
    return report("interrupted", e.what(), exit_interrupted);
  } catch (const gp::io::WriteError& e) {
    return report("error", e.what(), exit_write_failed);
  } catch (const std::invalid_argument& e) {
    return report("error", e.what(), exit_bad_input);
  } catch (const gp::io::FileError& e) {
    return report("error", e.what(), exit_bad_input);
  } catch (const std::bad_alloc&) {
    return report("failed", "out of memory", exit_failed);
  } catch (const std::exception& e) {
    return report("failed", e.what(), exit_failed);
  } catch (const H5::Exception& e) {  // every reader turns these into FileError; a last resort
    return report("failed", "HDF5: " + e.getDetailMsg(), exit_failed);
  }
  return exit_done;
}

// An MPI job (run/ranks.hpp) is left once the command is over, whatever its outcome.
int main(int argc, char** argv) { return gp::leave_job(run_cli(argc, argv)); }
