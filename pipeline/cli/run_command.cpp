#include "cli/run_command.hpp"

#include <csignal>
#include <iostream>
#include <memory>

#include "cli/common_options.hpp"
#include "cli/parameter_flags.hpp"
#include "figures/figures.hpp"
#include "io/results_file.hpp"
#include "run/cache_dir.hpp"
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

extern "C" void on_signal(int) { request_interrupt(); }

// Exit status: 0 all realisations done, 1 some failed, 130 interrupted (rerun to resume).
int run(const RunCommandOptions& o) {
  // A flag such as --accuracy replaces the file's value; keys set explicitly still win over a preset.
  std::vector<std::string> overrides = o.overrides;
  for (const std::string& f : o.flags->overrides()) overrides.push_back(f);
  const Workflow w = parse_workflow_file(o.workflow, overrides);
  RunOptions ro;
  ro.out_dir = o.out.empty() ? std::filesystem::path("results") / w.name : std::filesystem::path(o.out);
  ro.cache_dir = o.cache.empty() ? default_cache_dir() : std::filesystem::path(o.cache);
  ro.quiet = o.quiet;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const RunReport report = run_workflow(w, ro);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  write_summary(ro.out_dir / "summary.json", report);
  write_profiles_csv(ro.out_dir / "profiles.csv", report.results);
  io::write_results_file(ro.out_dir / "results.h5", report.results);
  // Figures the workflow asks for; one the results cannot support (e.g. peaks without a
  // double-peaked depth) is noted and skipped, any other error fails the run.
  bool figure_failed = false;
  for (const std::string& name : w.figures) {
    try {
      for (const auto& path : figures::make_figure(name, report.results, ro.out_dir, ro.out_dir / "figures"))
        if (!o.quiet) std::cerr << "greenpack: figure " << path.string() << '\n';
    } catch (const figures::NothingToDraw& e) {
      std::cerr << "greenpack: note: " << e.what() << '\n';
    } catch (const std::exception& e) {
      std::cerr << "greenpack: failed: figure " << name << ": " << e.what() << '\n';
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
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace gp::cli
