#include "cli/run_command.hpp"

#include <csignal>
#include <iostream>
#include <memory>

#include "cli/figure_progress.hpp"
#include "figures/figures.hpp"
#include "io/results_file.hpp"
#include "run/run_outputs.hpp"
#include "run/run_workflow.hpp"
#include "workflow/accuracy.hpp"

namespace gp::cli {
namespace {

struct RunCommandOptions {
  std::string workflow;
  std::string out;    // default results/<name>
  std::string cache;  // default <parent of out>/cache
  std::vector<std::string> overrides;
  std::string accuracy;  // empty: the workflow's own (workflow/accuracy.hpp)
  bool quiet = false;
};

extern "C" void on_signal(int) { request_interrupt(); }

// Exit status: 0 all realisations done, 1 some failed, 130 interrupted (rerun to resume).
int run(const RunCommandOptions& o) {
  // --accuracy replaces the file's preset; keys set explicitly still win over either.
  std::vector<std::string> overrides = o.overrides;
  if (!o.accuracy.empty()) overrides.push_back("accuracy=\"" + o.accuracy + "\"");
  const Workflow w = parse_workflow_file(o.workflow, overrides);
  RunOptions ro;
  ro.out_dir = o.out.empty() ? std::filesystem::path("results") / w.name : std::filesystem::path(o.out);
  ro.cache_dir = o.cache.empty() ? ro.out_dir.parent_path() / "cache" : std::filesystem::path(o.cache);
  ro.quiet = o.quiet;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const RunReport report = run_workflow(w, ro);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  write_summary(ro.out_dir / "summary.json", report);
  write_profiles_csv(ro.out_dir / "profiles.csv", report.results);
  io::write_results_file(ro.out_dir / "results.h5", report.results);
  // Figures the workflow asks for, in the formats and style `render` uses by default; one the
  // results cannot support (e.g. peaks without a double-peaked depth) is noted and skipped, any
  // other error fails the run.
  bool figure_failed = false;
  if (!w.figures.empty()) {
    try {
      const figures::RenderReport fr = figures::render_figures(w.figures, report.results, ro.out_dir,
                                                               ro.out_dir / "figures", {}, figure_progress(o.quiet));
      for (const auto& s : fr.skipped) std::cerr << "greenpack: note: figure " << s << '\n';
      for (const auto& p : fr.removed) std::cerr << "greenpack: removed stale figure " << p.string() << '\n';
    } catch (const figures::NothingToDraw& e) {
      std::cerr << "greenpack: note: " << e.what() << '\n';
    } catch (const std::exception& e) {
      std::cerr << "greenpack: failed: figures: " << e.what() << '\n';
      figure_failed = true;
    }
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
  if (report.interrupted) {
    std::cerr << "greenpack: interrupted; finished stages are kept, rerun the same command to resume\n";
    return 130;
  }
  if (report.failed || figure_failed) {
    if (report.failed) std::cerr << "greenpack: " << report.failed << " realisation(s) failed:\n";
    for (const auto& f : report.results.failures) std::cerr << "  " << f << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a workflow file (ensembles, caching, resumable)");
  cmd->add_option("workflow", o->workflow, "Workflow file (TOML, see workflows/README.md)")->required();
  cmd->add_option("--out", o->out, "Output directory (default results/<name>)");
  cmd->add_option("--cache", o->cache, "Stage cache shared between workflows (default <out>/../cache)");
  cmd->add_option("--set", o->overrides, "Override a workflow value: section.key=value (repeatable)")
      ->take_all();
  cmd->add_option("--accuracy", o->accuracy, "Solver preset, overriding the workflow's: fast, default, reference")
      ->check(CLI::IsMember(accuracy_names()));
  cmd->add_flag("--quiet", o->quiet, "No progress output");
  cmd->callback([o] {
    const int status = run(*o);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace gp::cli
