#include "cli/run_command.hpp"

#include <iostream>
#include <memory>
#include <optional>

#include "cli/common_options.hpp"
#include "cli/exit_codes.hpp"
#include "cli/parameter_flags.hpp"
#include "figures/figures.hpp"
#include "io/file_lock.hpp"
#include "io/output_path.hpp"
#include "io/results_file.hpp"
#include "io/stale_temporaries.hpp"
#include "run/cache_dir.hpp"
#include "run/interrupt.hpp"
#include "run/progress.hpp"
#include "run/ranks.hpp"
#include "run/run_outputs.hpp"
#include "run/run_workflow.hpp"

namespace gp::cli {
namespace {

struct RunCommandOptions {
  std::string workflow;
  std::string out;    // default results/<name>
  std::string cache;  // default default_cache_dir()
  std::vector<std::string> overrides;
  std::unique_ptr<ParameterFlags> flags;  // workflow keys as flags (--accuracy), applied as overrides
  bool quiet = false;
};

// The output folder's lock (docs/concurrency.md): one run at a time writes a folder; a second
// one waits here, then finds every stage in the cache.
io::FileLock lock_output(const std::filesystem::path& out) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw io::WriteError(out.string() + ": cannot create the output folder: " + ec.message());
  return io::FileLock::take(out / ".greenpack.lock", &interrupt_flag(), [&] {
    std::cerr << "greenpack: waiting for another greenpack run that writes " << out.string() << '\n';
  });
}

// Figures the workflow asks for, in the formats and style `render` uses by default; one the
// results cannot support (e.g. peaks without a double-peaked depth) is noted and skipped, any
// other error fails the run. An interrupt stops the phase after the figure being drawn.
// Returns whether one failed.
bool draw_figures(const Workflow& w, const RunReport& report, const RunOptions& ro, bool quiet) {
  if (w.figures.empty()) return false;
  struct Interrupted {};
  try {
    Progress progress({}, 0, quiet);
    const figures::RenderReport fr = figures::render_figures(
        w.figures, report.results, ro.out_dir, ro.out_dir / "figures", {}, [&progress](std::size_t done, std::size_t total) {
          progress.figures(done, total);
          if (interrupt_requested()) throw Interrupted{};
        });
    progress.finish();
    for (const auto& s : fr.skipped) std::cerr << "greenpack: note: figure " << s << '\n';
    for (const auto& p : fr.removed) std::cerr << "greenpack: removed stale figure " << p.string() << '\n';
  } catch (const Interrupted&) {
    return false;
  } catch (const figures::NothingToDraw& e) {
    std::cerr << "greenpack: note: " << e.what() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "greenpack: failed: figures: " << e.what() << '\n';
    return true;
  }
  return false;
}

// Exit status: docs/exit-codes.md.
int run(const RunCommandOptions& o) {
  // A flag such as --accuracy replaces the file's value; keys set explicitly still win over a preset.
  std::vector<std::string> overrides = o.overrides;
  for (const std::string& f : o.flags->overrides()) overrides.push_back(f);
  const Workflow w = parse_workflow_file(o.workflow, overrides);
  RunOptions ro;
  ro.out_dir = o.out.empty() ? std::filesystem::path("results") / w.name : std::filesystem::path(o.out);
  ro.cache_dir = o.cache.empty() ? default_cache_dir() : std::filesystem::path(o.cache);
  ro.quiet = o.quiet;
  for (const char* name : {"summary.json", "profiles.csv", "results.h5"})
    io::check_output_path(ro.out_dir / name, {o.workflow});
  // In an MPI job (run/ranks.hpp) rank 0 alone writes the output folder.
  const bool writes_outputs = join_job().rank == 0;
  std::optional<io::FileLock> output_lock;
  if (writes_outputs) {
    output_lock = lock_output(ro.out_dir);
    std::size_t stale = 0;
    for (const auto& folder : {ro.out_dir, ro.out_dir / "figures"}) stale += io::remove_stale_temporaries(folder, true);
    if (stale && !o.quiet)
      std::cerr << "greenpack: removed " << stale << " temporary files of ended runs from " << ro.out_dir.string()
                << '\n';
  }

  const RunReport report = run_workflow(w, ro);
  if (report.summarised_elsewhere) return report.interrupted ? exit_interrupted : exit_done;
  if (report.interrupted) {  // the previous outputs, if any, stay as they were
    std::cerr << "greenpack: interrupted; finished stages are kept, rerun the same command to resume\n";
    return exit_interrupted;
  }
  write_run_outputs(ro.out_dir, report);
  const bool figure_failed = draw_figures(w, report, ro, o.quiet);
  if (interrupt_requested()) {
    std::cerr << "greenpack: interrupted while drawing figures; rerun the same command to draw them\n";
    return exit_interrupted;
  }
  if (!o.quiet) {
    std::cerr << "greenpack: " << w.name << ": " << report.results.configs.size() << " configurations x "
              << w.realisations << " realisations in " << report.wall_seconds << " s; outputs in " << ro.out_dir.string()
              << '\n';
    for (const auto& [stage, counts] : report.outcomes) {
      std::cerr << "  " << stage << ":";
      for (const auto& [how, n] : counts) std::cerr << " " << how << " " << n;
      std::cerr << '\n';
    }
  }
  if (report.failed || figure_failed) {
    if (report.failed) std::cerr << "greenpack: " << report.failed << " realisation(s) failed:\n";
    for (const auto& f : report.results.failures) std::cerr << "  " << f << '\n';
    return exit_failed;
  }
  return exit_done;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a workflow file (ensembles, caching, resumable)");
  cmd->add_option("workflow", o->workflow, "Workflow file (TOML, see workflows/README.md)")->required();
  cmd->add_option("--out", o->out, "Output directory")->default_str("results/<name>")->check(non_empty_path());
  cmd->add_option("--cache", o->cache, std::string("Stage cache, shared by every workflow (") + default_cache_rule + ")")
      ->default_str(default_cache_dir().string())
      ->check(non_empty_path());
  cmd->add_option("--set", o->overrides,
                  "Override a workflow key: section.key=value, value in TOML syntax (repeat for more)")
      ->allow_extra_args(false);
  o->flags = std::make_unique<ParameterFlags>(*cmd, run_command);
  cmd->add_flag("--quiet", o->quiet, "No progress output");
  cmd->callback([o] {
    const int status = run(*o);
    if (status != exit_done) throw CLI::RuntimeError(status);
  });
}

}  // namespace gp::cli
