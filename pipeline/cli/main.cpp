// greenpack command-line entry point: global options, subcommands, and the error policy
// (bad input exits 2 with one clear line; a failed computation exits 1).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <tbb/global_control.h>

#include "cli/common_options.hpp"
#include "cli/inspect_command.hpp"
#include "cli/packing_command.hpp"
#include "cli/render_command.hpp"
#include "cli/respond_command.hpp"
#include "cli/run_command.hpp"
#include "greenpack/version.hpp"
#include "io/hdf5_file.hpp"
#include "kernels/core/heap_reuse.hpp"

int main(int argc, char** argv) {
  gp::retain_freed_memory();  // stages and realisations reuse their pages (kernels/core/heap_reuse.hpp)
  CLI::App app{"greenpack: Green's-function stress response of soft-sphere packings"};
  app.set_version_flag("--version", std::string("greenpack ") + gp::version_string);
  app.require_subcommand(1);
  int threads = 0;
  std::unique_ptr<tbb::global_control> thread_cap;
  app.parse_complete_callback([&] {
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
  gp::cli::add_global_options(app, threads);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {  // a command's own exit status
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "greenpack: error: " << e.what() << '\n';
    return 2;
  } catch (const gp::io::FileError& e) {
    std::cerr << "greenpack: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "greenpack: failed: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
