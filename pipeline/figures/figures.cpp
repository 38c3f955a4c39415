#include "figures/figures.hpp"

#include <algorithm>
#include <chrono>
#include <map>

#include "figures/figure_common.hpp"
#include "figures/figure_feature_errors.hpp"
#include "figures/figure_manifest.hpp"
#include "figures/figure_particles.hpp"
#include "io/hdf5_file.hpp"
#include "render/colour_maps.hpp"
#include "render/render_error.hpp"

namespace gp::figures {
namespace {

using Planner = detail::Jobs (*)(const detail::FigureInput&);

const std::vector<std::pair<std::string, Planner>>& planners() {
  static const std::vector<std::pair<std::string, Planner>> all = {
      {"fig1", detail::plan_fig1},         {"fig2", detail::plan_fig2},
      {"fig3", detail::plan_fig3},         {"fig4", detail::plan_fig4},
      {"fig5", detail::plan_fig5},         {"fig6", detail::plan_fig6},
      {"fig7", detail::plan_fig7},         {"schematic", detail::plan_schematic},
      {"maps", detail::plan_maps},         {"side", detail::plan_side},
      {"profiles", detail::plan_profiles}, {"peaks", detail::plan_peaks},
      {"cw", detail::plan_cw},             {"boussinesq", detail::plan_boussinesq},
      {"table", detail::plan_table},
  };
  return all;
}

}  // namespace

std::vector<std::string> figure_names() {
  std::vector<std::string> names;
  for (const auto& [name, plan] : planners()) names.push_back(name);
  return names;
}

void check_figure_name(const std::string& name) {
  const auto names = figure_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string list;
  for (const std::string& n : names) detail::append_item(list, n, ", ");
  throw std::invalid_argument("unknown figure '" + name + "'; choose one of: " + list);
}

RenderReport render_figures(const std::vector<std::string>& names, const EnsembleResults& results,
                            const std::filesystem::path& run_dir, const std::filesystem::path& out_dir,
                            const FigureOptions& options, const FigureProgress& progress) {
  for (const std::string& n : names) check_figure_name(n);
  try {
    render::colour_map(options.colormap);
  } catch (const render::RenderError& e) {
    throw std::invalid_argument(e.what());
  }
  const bool only_one = names.size() == 1;
  detail::ParticleData particles(run_dir);
  detail::FeatureErrorCache feature_errors(run_dir);
  const detail::FigureInput in{results, run_dir, options, particles, feature_errors};
  RenderReport report;

  detail::Jobs jobs;
  for (const std::string& name : names) {
    const Planner plan = std::find_if(planners().begin(), planners().end(), [&](auto& p) { return p.first == name; })->second;
    try {
      detail::Jobs more = plan(in);
      jobs.insert(jobs.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
    } catch (const NothingToDraw& e) {
      if (only_one) throw;
      report.skipped.push_back(name + ": " + e.what());
    }
  }

  std::filesystem::create_directories(out_dir);
  std::map<std::string, std::vector<std::string>> files;
  std::map<std::string, double> seconds;
  std::size_t done = 0;
  if (progress) progress(0, jobs.size());
  for (const detail::FigureJob& job : jobs) {
    struct Clock {  // charges the job's time to its family however the job ends
      double& total;
      std::chrono::steady_clock::time_point start;
      ~Clock() { total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
    } clock{seconds[job.family], std::chrono::steady_clock::now()};
    try {
      for (const auto& path : detail::write_job(in, job, out_dir)) {
        report.written.push_back(path);
        files[job.family].push_back(path.filename().string());
      }
    } catch (const NothingToDraw& e) {
      if (only_one && jobs.size() == 1) throw;
      report.skipped.push_back(job.stem + ": " + e.what());
    } catch (const io::FileError& e) {  // e.g. the run did not keep its packing or response files
      if (only_one && jobs.size() == 1) throw;
      report.skipped.push_back(job.stem + ": " + e.what());
    }
    if (progress) progress(++done, jobs.size());
  }

  report.removed = detail::remove_stale(out_dir, names, report.written);
  std::vector<detail::ManifestEntry> drawn;
  for (const std::string& n : names) {
    drawn.push_back({n, files[n], seconds[n]});
    report.seconds.emplace_back(n, seconds[n]);
  }
  detail::write_manifest(out_dir, "workflow " + results.workflow_name + " in " + run_dir.string(), drawn);
  return report;
}

}  // namespace gp::figures
