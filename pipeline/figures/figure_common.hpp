#pragma once
// Shared pieces of the figures (internal to pipeline/figures; the tests use them to rebuild
// what a figure should contain): the plan of a render (one job per output page), how the
// results are searched for what a figure shows, labels and file-name tokens, the palette.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "figures/figures.hpp"
#include "render/line_plot.hpp"
#include "render/map_plot.hpp"
#include "render/page.hpp"

namespace gp::figures::detail {

using Paths = std::vector<std::filesystem::path>;

class ParticleData;       // figure_particles.hpp
class FeatureErrorCache;  // figure_feature_errors.hpp

// Everything a figure is drawn from.
struct FigureInput {
  const EnsembleResults& results;
  std::filesystem::path run_dir;  // resolves the results' relative file paths
  const FigureOptions& options;
  ParticleData& particles;  // per-particle data read from the run's files, cached
  FeatureErrorCache& feature_errors;  // Fig. 4's error bars from the run's files, cached
};

// A figure page with its content laid out, before drawing: what the tests inspect (the line
// plots and their layouts, the map figure and its layout) and what draws it.
struct BuiltPage {
  std::string parameters;  // the metadata's "parameters" beyond cells, phi, k
  render::PageSize size;
  std::vector<render::LinePlot> plots;
  std::vector<render::LinePlotLayout> plot_layouts;
  std::optional<render::MapFigure> map;
  std::optional<render::MapFigureLayout> map_layout;
  std::function<void(render::Page&)> draw;
};

// One output of a figure family: a page written in every format of the options (build lays it
// out; the driver draws it), and for the table its Markdown beside it (extra).
struct FigureJob {
  std::string family;
  std::string stem;  // the file name without extension
  std::function<BuiltPage()> build;
  std::function<Paths(const std::filesystem::path& out_dir)> extra;  // may be empty
};
using Jobs = std::vector<FigureJob>;

// One planner per family: the jobs of that family for the input, cheap to make (no drawing,
// no file read beyond what deciding needs). NothingToDraw, naming the figure, when there is
// none.
Jobs plan_fig1(const FigureInput&);
Jobs plan_fig2(const FigureInput&);
Jobs plan_fig3(const FigureInput&);
Jobs plan_fig4(const FigureInput&);
Jobs plan_fig5(const FigureInput&);
Jobs plan_fig6(const FigureInput&);
Jobs plan_fig7(const FigureInput&);
Jobs plan_schematic(const FigureInput&);
Jobs plan_maps(const FigureInput&);
Jobs plan_side(const FigureInput&);
Jobs plan_profiles(const FigureInput&);
Jobs plan_peaks(const FigureInput&);
Jobs plan_cw(const FigureInput&);
Jobs plan_boussinesq(const FigureInput&);
Jobs plan_table(const FigureInput&);

// ---- finding what a figure shows ---------------------------------------------------------
const ConfigSummary* find_config(const EnsembleResults& r, const std::string& name);
// The response of a configuration at delta_d (relative 1e-9), preferring the paper's method
// (nonlinear) over the exact linear one; nullptr when there is none.
const ResponseSummary* find_response(const ConfigSummary& c, double delta_d);
// The depth summary at h (within 1e-6 d); nullptr when absent.
const DepthSummary* find_depth(const ResponseSummary& r, double h);
// Whether the cut has a finite sample.
bool has_cut(const DepthSummary& d);

// Every (method, delta_d, depth) the results hold, in order of appearance.
struct ResponseKey {
  std::string method;
  double delta_d, depth;
};
std::vector<ResponseKey> response_keys(const EnsembleResults& results);

// ---- labels --------------------------------------------------------------------------------
// "h = 3√2 d" when h is a multiple of sqrt 2 (the paper's depths), else "h = 4.5 d".
std::string depth_label(double h);
// "10⁻⁴", "2.5×10⁻³": delta_d for titles and legends.
std::string delta_label(double delta_d);
// File-name tokens: "0.0001", "4.243".
std::string number_token(double v);
// "C2, nonlinear, δd = 10⁻⁴".
std::string response_title(const ConfigSummary& c, const ResponseSummary& r);
// "C2_nonlinear_dd0.0001".
std::string response_token(const ConfigSummary& c, const ResponseSummary& r);
// Appends item to a separated list.
void append_item(std::string& list, const std::string& item, const char* separator);

// PNG tEXt / PDF metadata: Software, workflow, figure, parameters ("cells=16 phi=0.742 k=1; " + extra).
render::PngText metadata(const EnsembleResults& results, const std::string& figure, const std::string& extra);

// Draws a job's page into out_dir in the options' formats (and its extra files).
Paths write_job(const FigureInput& in, const FigureJob& job, const std::filesystem::path& out_dir);

// ---- style ---------------------------------------------------------------------------------
inline constexpr double kColumnMm = 80.0;  // the paper's column: every page is this wide
// Okabe & Ito's colour-blind-safe palette (black first), 8 distinct colours.
render::Rgb series_colour(std::size_t i);
// 8 distinct markers, in the order circle, square, diamond, triangle up, triangle down, plus,
// cross, circle open... (series_marker(i) with series_open(i) differ for i < 8).
render::Marker series_marker(std::size_t i);
bool series_open(std::size_t i);
// At most this many series in a panel (more are split over several panels).
inline constexpr std::size_t kMaxSeries = 8;

// The finite samples of a rescaled profile as a plot series (error bars when it has them).
render::Series profile_series(const analysis::Profile& p, std::string label, render::SeriesStyle style);

// ---- pages ---------------------------------------------------------------------------------
// A page of line plots stacked, each a panel kColumnMm wide and of the given height (grown to
// hold a legend placed below its axes). The panel tags ("(a)", "(b)") are the plots' titles.
BuiltPage plot_page(std::vector<render::LinePlot> plots, std::vector<double> heights_mm, std::string parameters);
// A map figure on a page kColumnMm wide.
BuiltPage map_page(render::MapFigure figure, std::string parameters);

}  // namespace gp::figures::detail
