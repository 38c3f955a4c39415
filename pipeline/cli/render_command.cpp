#include "cli/render_command.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "figures/figures.hpp"
#include "io/hdf5_file.hpp"
#include "io/results_file.hpp"
#include "render/colour_maps.hpp"
#include "render/render_error.hpp"
#include "run/progress.hpp"

namespace gp::cli {
namespace {

struct RenderOptions {
  std::string results;
  std::vector<std::string> figures;  // empty: every figure the results can support
  std::string out;                   // empty: <results folder>/figures
  std::string formats = "png,pdf,svg";
  std::string colormap = "rdbu";
  std::string range;                 // "LO,HI"; empty: from the maps
  std::string maps = "particles";
  double dpi = 300;
  int schematic_pixels = 1600;
  bool quiet = false;
};

// "LO,HI" with finite LO < HI.
std::pair<double, double> parse_range(const std::string& text) {
  std::istringstream in(text);
  double lo = NAN, hi = NAN;
  char comma = 0;
  in >> lo >> comma >> hi;
  if (!in || comma != ',' || (!in.eof() && in.peek() != EOF)) {
    throw std::invalid_argument("--range " + text + ": expected LO,HI (two numbers)");
  }
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
    throw std::invalid_argument("--range " + text + ": needs finite LO < HI");
  return {lo, hi};
}

void run(const RenderOptions& o) {
  for (const std::string& name : o.figures) figures::check_figure_name(name);
  figures::FigureOptions options;
  try {
    options.formats = render::parse_formats(o.formats);
  } catch (const render::RenderError& e) {
    throw std::invalid_argument(std::string("--format: ") + e.what());
  }
  options.colormap = o.colormap;
  if (!o.range.empty()) options.range = parse_range(o.range);
  options.map_style = o.maps == "pixels" ? figures::MapStyle::pixels : figures::MapStyle::particles;
  options.png_dpi = o.dpi;
  options.schematic_pixels = o.schematic_pixels;

  // RESULTS: a run's folder or its results.h5.
  std::filesystem::path results_path(o.results);
  if (std::filesystem::is_directory(results_path)) results_path /= "results.h5";
  const EnsembleResults results = io::read_results_file(results_path);
  const std::filesystem::path run_dir = results_path.has_parent_path() ? results_path.parent_path() : ".";
  const std::filesystem::path out = o.out.empty() ? run_dir / "figures" : std::filesystem::path(o.out);
  const std::vector<std::string> names = o.figures.empty() ? figures::figure_names() : o.figures;

  Progress progress({}, 0, o.quiet);
  const figures::RenderReport report = figures::render_figures(
      names, results, run_dir, out, options,
      [&progress](std::size_t done, std::size_t total) { progress.figures(done, total); });
  progress.finish();
  for (const auto& p : report.written) std::cout << p.string() << '\n';
  for (const auto& s : report.skipped) std::cerr << "greenpack render: skipped " << s << '\n';
  for (const auto& p : report.removed) std::cerr << "greenpack render: removed stale " << p.string() << '\n';
  if (report.written.empty()) throw figures::NothingToDraw(results_path.string() + ": the results hold nothing to draw");
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "The paper's figures from a run's results (`greenpack run`)");
  cmd->add_option("results", o->results, "Results folder of a run, or its results.h5")->required();
  std::string names;
  for (const auto& n : figures::figure_names()) names += (names.empty() ? "" : ", ") + n;
  cmd->add_option("--figure", o->figures, "Figures to draw, comma-separated: " + names + " (default: all)")
      ->delimiter(',');
  cmd->add_option("--out", o->out, "Output folder (default: <results folder>/figures)");
  cmd->add_option("--format", o->formats, "Output formats, comma-separated: png, pdf, svg")->capture_default_str();
  std::string maps;
  for (const auto& n : render::colour_map_names()) maps += (maps.empty() ? "" : ", ") + n;
  cmd->add_option("--colormap", o->colormap, "Colour map of the stress maps: " + maps)
      ->check(CLI::IsMember(render::colour_map_names()))
      ->capture_default_str();
  cmd->add_option("--range", o->range, "Colour range LO,HI of the stress maps, in the unit of their colour bar "
                                       "(σ h²/F; default: from the maps, symmetric for a diverging map)");
  cmd->add_option("--maps", o->maps, "Map rendering of fig2, fig6 and the maps family: particles or pixels")
      ->check(CLI::IsMember({"particles", "pixels"}))
      ->capture_default_str();
  cmd->add_option("--dpi", o->dpi, "PNG resolution at the printed size (8 cm wide)")
      ->check(CLI::Range(50.0, 2400.0))
      ->capture_default_str();
  cmd->add_option("--schematic-pixels", o->schematic_pixels, "Width and height of the schematic's rendering")
      ->check(CLI::Range(64, 4096))
      ->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "No progress output");
  cmd->callback([o] { run(*o); });
}

}  // namespace gp::cli
