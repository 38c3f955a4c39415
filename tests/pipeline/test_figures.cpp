#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "analysis/coordination_table.hpp"
#include "figures/figure_common.hpp"
#include "figures/figure_feature_errors.hpp"
#include "figures/figure_map_pages.hpp"
#include "figures/figure_particles.hpp"
#include "figures/figures.hpp"
#include "io/hdf5_file.hpp"
#include "io/packing_file.hpp"
#include "io/response_file.hpp"
#include "io/results_file.hpp"
#include "kernels/response/perturbation.hpp"
#include "render/colour_maps.hpp"
#include "render/map_plot.hpp"
#include "render/page.hpp"
#include "render/png_reader.hpp"
#include "stages/response_stage.hpp"
#include "synthetic_results.hpp"

namespace gp {
namespace {

namespace fs = std::filesystem;
using figures::detail::BuiltPage;
using figures::detail::FigureInput;
using figures::detail::Jobs;

// GREENPACK_FIGURE_TEST_OUT keeps the figures for a look; else a fresh temp directory.
fs::path out_dir(const std::string& name) {
  const char* env = std::getenv("GREENPACK_FIGURE_TEST_OUT");
  const fs::path dir = env ? fs::path(env) / name
                           : fs::temp_directory_path() / ("greenpack-figures-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string value_of(const render::PngText& text, const std::string& key) {
  for (const auto& [k, v] : text)
    if (k == key) return v;
  return "<missing " + key + ">";
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

bool contains(const std::vector<fs::path>& paths, const std::string& file) {
  for (const auto& p : paths)
    if (p.filename() == file) return true;
  return false;
}

// The synthetic results with what the paper figures ask for: a delta_d = 0.01 response for
// C2 and C6 (Fig. 5), and no per-realisation files (they do not exist).
EnsembleResults paper_like_results() {
  EnsembleResults r = test::synthetic_results();
  r.configs[0].responses.push_back(test::synthetic_response("linear", 1e-2, {1.0, 0.2}, true));
  r.configs[1].responses.push_back(test::synthetic_response("linear", 1e-2, {0.8, 0.25}, true));
  for (ConfigSummary& c : r.configs) {
    c.packing_files.clear();
    c.response_files.clear();
  }
  return r;
}

// Everything the named planner makes, built (laid out) but not drawn.
std::vector<std::pair<std::string, BuiltPage>> built_pages(const EnsembleResults& r, const figures::FigureOptions& o,
                                                           Jobs (*plan)(const FigureInput&)) {
  figures::detail::ParticleData particles(".");
  figures::detail::FeatureErrorCache errors(".");
  const FigureInput in{r, ".", o, particles, errors};
  std::vector<std::pair<std::string, BuiltPage>> out;
  for (const auto& job : plan(in)) {
    try {
      out.emplace_back(job.stem, job.build());
    } catch (const figures::NothingToDraw&) {  // a per-particle rendering without its files
    }
  }
  return out;
}

// The file stems a plan would write, built or not.
std::vector<std::string> planned_stems(const EnsembleResults& r, const figures::FigureOptions& o,
                                       Jobs (*plan)(const FigureInput&)) {
  figures::detail::ParticleData particles(".");
  figures::detail::FeatureErrorCache errors(".");
  const FigureInput in{r, ".", o, particles, errors};
  std::vector<std::string> stems;
  for (const auto& job : plan(in)) stems.push_back(job.stem);
  return stems;
}

TEST(Figures, NamesAndUnknownNameError) {
  EXPECT_EQ(figures::figure_names(),
            (std::vector<std::string>{"fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "schematic", "maps", "side",
                                      "profiles", "peaks", "cw", "boussinesq", "table"}));
  try {
    figures::render_figures({"fig9"}, test::synthetic_results(), ".", out_dir("unknown"));
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown figure 'fig9'; choose one of: fig1, fig2"), std::string::npos)
        << e.what();
  }
  figures::FigureOptions bad;
  bad.colormap = "jet";
  EXPECT_THROW(figures::render_figures({"fig3"}, test::synthetic_results(), ".", out_dir("jet"), bad),
               std::invalid_argument);
}

TEST(Figures, EmptyResultsSayWhichFigureHasNothingToDraw) {
  const fs::path dir = out_dir("empty");
  EnsembleResults empty;
  empty.configs.push_back({});
  empty.configs.back().name = "C2";
  for (const std::string& name : figures::figure_names()) {
    try {
      figures::render_figures({name}, empty, dir, dir);
      ADD_FAILURE() << "no error for " << name;
    } catch (const figures::NothingToDraw& e) {
      EXPECT_NE(std::string(e.what()).find("figure '" + name + "'"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

// ---- legibility, on the layout data the figures compute ------------------------------------

// The legend box of an inside legend holds no marker, error bar or line sample of any series
// (markers and bars where they are drawn: render::marker_points).
void expect_legend_clear(const render::LinePlot& plot, const render::LinePlotLayout& L, const std::string& where) {
  if (L.legend.empty()) return;
  if (!L.legend_inside) {
    EXPECT_GE(L.legend_box.y, L.frame.box.bottom()) << where;
    return;
  }
  const render::Frame& f = L.frame;
  const render::RectMm& b = L.legend_box;
  const double x0 = f.x0 + (b.x - f.box.x) * f.x_per_mm(), x1 = f.x0 + (b.right() - f.box.x) * f.x_per_mm();
  const double y0 = f.y0 + (f.box.bottom() - b.bottom()) * f.y_per_mm(), y1 = f.y0 + (f.box.bottom() - b.y) * f.y_per_mm();
  const auto inside = [&](double x, double y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; };
  for (const render::Series& s : plot.series) {
    for (std::size_t i : render::marker_points(s)) {
      const double e = s.y_error.empty() ? 0.0 : s.y_error[i];
      for (double t = -1; t <= 1; t += 0.1) ASSERT_FALSE(inside(s.x[i], s.y[i] + t * e)) << where << ": " << s.label;
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (s.style.line != render::LineStyle::none && i + 1 < s.x.size()) {
        for (double t = 0; t <= 1; t += 0.02)
          ASSERT_FALSE(inside(s.x[i] + t * (s.x[i + 1] - s.x[i]), s.y[i] + t * (s.y[i + 1] - s.y[i])))
              << where << ": " << s.label << " segment " << i;
      }
    }
  }
}

bool palette_colour(render::Rgb c) {
  for (std::size_t i = 0; i < figures::detail::kMaxSeries; ++i)
    if (figures::detail::series_colour(i) == c) return true;
  return c == render::Rgb{150, 150, 150};  // the grey line of Fig. 3's delta_d = 0.01
}

void expect_legible(const std::string& stem, const BuiltPage& page) {
  SCOPED_TRACE(stem);
  // Printed at the paper's 8 cm column: every page is that wide (the table at least).
  EXPECT_NEAR(page.size.width_mm, figures::detail::kColumnMm, 1e-9);
  for (std::size_t k = 0; k < page.plots.size(); ++k) {
    const render::LinePlot& plot = page.plots[k];
    const render::LinePlotLayout& L = page.plot_layouts[k];
    EXPECT_NO_THROW(plot.x.text());
    EXPECT_NO_THROW(plot.y.text());
    EXPECT_GE(std::min({L.fonts.label_pt, L.fonts.tick_pt, L.fonts.legend_pt}), 7.0);
    expect_legend_clear(plot, L, stem + " panel " + std::to_string(k));
    // At most 8 series a reader must tell apart: distinct styles, and legend entries.
    std::vector<render::SeriesStyle> styles;
    for (const render::Series& s : plot.series) {
      EXPECT_TRUE(palette_colour(s.style.colour)) << s.label;
      if (std::find(styles.begin(), styles.end(), s.style) == styles.end()) styles.push_back(s.style);
    }
    EXPECT_LE(styles.size(), figures::detail::kMaxSeries);
    EXPECT_LE(L.legend.size(), figures::detail::kMaxSeries);
    for (std::size_t a = 0; a < L.legend.size(); ++a)
      for (std::size_t b = a + 1; b < L.legend.size(); ++b)
        EXPECT_FALSE(L.legend[a].style == L.legend[b].style) << L.legend[a].label << " / " << L.legend[b].label;
    // The axes hold the data series (robust to an outlier, which is then named off scale).
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
      const render::Series& s = plot.series[i];
      if (!s.data || std::find(L.off_scale.begin(), L.off_scale.end(), i) != L.off_scale.end()) continue;
      for (std::size_t j = 0; j < s.x.size(); ++j) {
        EXPECT_GE(s.y[j], L.frame.y0) << s.label;
        EXPECT_LE(s.y[j], L.frame.y1) << s.label;
      }
    }
  }
  if (page.map) {
    const render::MapFigureLayout& L = *page.map_layout;
    EXPECT_GE(std::min(L.fonts.label_pt, L.fonts.tick_pt), 7.0);
    EXPECT_FALSE(page.map->scale.label.empty());
    for (const auto& row : page.map->rows)
      for (const render::MapPanel& p : row) {
        EXPECT_NO_THROW(p.x.text());
        EXPECT_NO_THROW(p.y.text());
      }
    if (page.map->scale.map->diverging) {
      EXPECT_DOUBLE_EQ(page.map->scale.lo, -page.map->scale.hi);
    }
  }
}

TEST(Figures, EveryPlotIsLegible) {
  const EnsembleResults r = paper_like_results();
  figures::FigureOptions o;
  o.map_style = figures::MapStyle::pixels;  // the synthetic results have no per-particle files
  std::size_t pages = 0;
  for (auto plan : {figures::detail::plan_fig2, figures::detail::plan_fig3, figures::detail::plan_fig4,
                    figures::detail::plan_fig5, figures::detail::plan_fig6, figures::detail::plan_fig7,
                    figures::detail::plan_maps, figures::detail::plan_side, figures::detail::plan_profiles,
                    figures::detail::plan_peaks, figures::detail::plan_cw, figures::detail::plan_boussinesq}) {
    for (const auto& [stem, page] : built_pages(r, o, plan)) {
      expect_legible(stem, page);
      ++pages;
    }
  }
  EXPECT_GT(pages, 20u);
}

// The Fig. 5 had 13 curves on a 0-15 axis: a plot's y range now follows its data,
// and a panel never holds more than 8 configurations.
TEST(Figures, ManyConfigurationsAreSplitOverPanels) {
  EnsembleResults r = test::synthetic_results();
  r.configs.clear();
  for (int k = 0; k < 13; ++k)
    r.configs.push_back(test::synthetic_config("C" + std::to_string(k), 500 * k, {0.8, 0.2 + 0.01 * k}, {1e-2}));
  figures::FigureOptions o;
  const auto pages = built_pages(r, o, figures::detail::plan_cw);
  ASSERT_FALSE(pages.empty());
  for (const auto& [stem, page] : pages) {
    expect_legible(stem, page);
    ASSERT_EQ(page.plots.size(), 3u);  // 7 + 6 configurations, then the parameters
    double top = 0;
    for (const auto& s : page.plots[0].series)
      for (double y : s.y) top = std::max(top, y);
    EXPECT_LT(page.plot_layouts[0].frame.y1, 1.2 * top);  // no headroom for a legend of 8
  }
}

TEST(Figures, PaperFiguresFollowTheCaptions) {
  const EnsembleResults r = paper_like_results();
  figures::FigureOptions o;
  o.map_style = figures::MapStyle::pixels;
  // Fig. 2: three depths (2, 3, 5 sqrt2) and the side view, on one scale; both renderings
  // planned (the per-particle one needs response files, which the synthetic results lack).
  EXPECT_EQ(planned_stems(r, o, figures::detail::plan_fig2), (std::vector<std::string>{"fig2", "fig2_particles"}));
  const auto fig2 = built_pages(r, o, figures::detail::plan_fig2);
  ASSERT_EQ(fig2.size(), 1u);
  EXPECT_EQ(fig2[0].first, "fig2");
  ASSERT_EQ(fig2[0].second.map->rows.size(), 2u);
  EXPECT_EQ(fig2[0].second.map->rows[0].size(), 3u);
  EXPECT_EQ(fig2[0].second.map->rows[0][2].title, "h = 5√2 d");
  EXPECT_EQ(fig2[0].second.map->rows[1][0].title, "side view");
  EXPECT_TRUE(fig2[0].second.map->rows[1][0].y_down);
  // Fig. 3: circles, squares, diamonds by depth; open, filled, grey line by delta_d.
  const auto fig3 = built_pages(r, o, figures::detail::plan_fig3);
  ASSERT_EQ(fig3.size(), 1u);
  const auto& legend = fig3[0].second.plots[0].legend;
  ASSERT_EQ(legend.size(), 6u);  // 3 depths, then delta_d = 1e-4, 1e-3, 1e-2
  EXPECT_EQ(legend[0].style.marker, render::Marker::circle);
  EXPECT_EQ(legend[1].style.marker, render::Marker::square);
  EXPECT_EQ(legend[2].style.marker, render::Marker::diamond);
  EXPECT_TRUE(legend[3].style.open);
  EXPECT_FALSE(legend[4].style.open);
  EXPECT_EQ(legend[5].style.marker, render::Marker::none);
  EXPECT_EQ(legend[5].style.line, render::LineStyle::solid);
  EXPECT_EQ(legend[5].style.colour, (render::Rgb{150, 150, 150}));
  // Fig. 5: (a) the cuts of C2..C8 present with the C6 fit as (+), (b) c' and omega per configuration.
  const auto fig5 = built_pages(r, o, figures::detail::plan_fig5);
  ASSERT_EQ(fig5[0].second.plots.size(), 2u);
  const render::Series& fit = fig5[0].second.plots[0].series.back();
  EXPECT_EQ(fit.style.marker, render::Marker::plus);
  EXPECT_NE(fit.label.find("C6: CW fit"), std::string::npos) << fit.label;
  EXPECT_EQ(fig5[0].second.plots[1].x_categories, (std::vector<std::string>{"C2", "C6"}));
  // Fig. 7: the C12 cut, Boussinesq at F dashed, then the fitted Boussinesq and centre of dilatation.
  const auto fig7 = built_pages(r, o, figures::detail::plan_fig7);
  ASSERT_EQ(fig7[0].second.plots[0].series.size(), 4u);
  EXPECT_EQ(fig7[0].second.plots[0].series[1].style.line, render::LineStyle::dashed);
  EXPECT_TRUE(fig7[0].second.plots[0].series[1].data);  // a reference: the axes show it unless it is the outlier
  EXPECT_TRUE(fig7[0].second.plots[0].series[1].reference);
}

// Fig. 7's model series are the analytic fields, written out here from their formulas
// (PROTOCOL "Profiles and fits", docs/analysis.md "Centre of dilatation"), at the amplitudes the
// summary reports, on the baseline the fits were made above, at the plotted x.
TEST(Figures, Fig7ModelsAreTheAnalyticFieldsAtTheFittedAmplitudes) {
  EnsembleResults r = paper_like_results();
  DepthSummary* d = nullptr;
  for (ConfigSummary& c : r.configs)
    for (ResponseSummary& resp : c.responses)
      for (DepthSummary& depth : resp.depths)
        if (c.name == "C12" && resp.delta_d == 1e-3 && std::abs(depth.depth - 3 * std::numbers::sqrt2) < 1e-9)
          d = &depth;
  ASSERT_NE(d, nullptr);
  const double A = 0.37, M = 2.5, b = 0.04;  // A / F; M / F in d; baseline in sigma h^2 / F
  d->boussinesq.amplitude = A;
  d->dilatation.amplitude = M;
  d->features.baseline = b;
  figures::FigureOptions o;
  const auto page = built_pages(r, o, figures::detail::plan_fig7);
  ASSERT_EQ(page.size(), 1u);
  const auto& series = page[0].second.plots[0].series;
  ASSERT_EQ(series.size(), 4u);
  const double h = d->depth, pi = std::numbers::pi;
  const auto at_force = [&](double x) { return 3 / (2 * pi) * std::pow(h, 5) / std::pow(h * h + x * x, 2.5); };
  const auto dilatation = [&](double x) {
    return M * (2 * h * h - x * x) * h * h / (4 * pi * std::pow(x * x + h * h, 2.5));
  };
  EXPECT_NE(series[1].label.find("amplitude F"), std::string::npos) << series[1].label;
  EXPECT_NE(series[2].label.find("fitted amplitude 0.37 F"), std::string::npos) << series[2].label;
  EXPECT_NE(series[3].label.find("centre of dilatation, fitted M = 2.5 F d"), std::string::npos) << series[3].label;
  EXPECT_TRUE(series[1].reference);
  for (const render::Series* s : {&series[1], &series[2], &series[3]}) {
    EXPECT_EQ(s->data, s == &series[1]);
    ASSERT_GT(s->x.size(), 100u);
    EXPECT_LE(s->x.front(), series[0].x.front() + 1e-12);  // over the whole cut
    EXPECT_GE(s->x.back(), series[0].x.back() - 1e-12);
  }
  for (std::size_t i = 0; i < series[1].x.size(); ++i) {
    const double x = series[1].x[i];
    EXPECT_NEAR(series[1].y[i], at_force(x), 1e-12 * at_force(0));
    EXPECT_NEAR(series[2].y[i], b + A * at_force(x), 1e-12 * at_force(0));
    EXPECT_NEAR(series[3].y[i], b + dilatation(x), 1e-12 * std::abs(dilatation(0)));
  }
  EXPECT_NE(page[0].second.parameters.find("dilatation_centre(fitted M/F=2.5 d)"), std::string::npos)
      << page[0].second.parameters;
  // A fit the summary does not hold is left out, not drawn at some default.
  d->dilatation.amplitude = NAN;
  EXPECT_EQ(built_pages(r, o, figures::detail::plan_fig7)[0].second.plots[0].series.size(), 3u);
}

// ---- files, formats, metadata, progress, stale files -----------------------------------------

TEST(Figures, EachFigureInEveryFormatWithMetadataAndProgress) {
  const EnsembleResults r = paper_like_results();
  const fs::path dir = out_dir("formats");
  figures::FigureOptions o;
  o.map_style = figures::MapStyle::pixels;
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  const figures::RenderReport report = figures::render_figures(
      {"fig3", "fig7", "table"}, r, dir, dir, o, [&](std::size_t done, std::size_t total) { calls.push_back({done, total}); });
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.front(), (std::pair<std::size_t, std::size_t>{0, 3}));
  EXPECT_EQ(calls.back(), (std::pair<std::size_t, std::size_t>{3, 3}));
  for (std::size_t k = 1; k < calls.size(); ++k) EXPECT_EQ(calls[k].first, calls[k - 1].first + 1);
  for (const char* stem : {"fig3", "fig7", "table1"})
    for (const char* ext : {".png", ".pdf", ".svg"}) EXPECT_TRUE(contains(report.written, std::string(stem) + ext)) << stem << ext;
  EXPECT_TRUE(contains(report.written, "table1.md"));
  const render::PngFile png = render::read_png(dir / "fig3.png");
  EXPECT_EQ(png.image.width, 946);  // 80 mm (227 pt) at 300 dpi
  EXPECT_EQ(value_of(png.text, "workflow"), "synthetic");
  EXPECT_EQ(value_of(png.text, "figure"), "fig3");
  EXPECT_EQ(value_of(png.text, "Software").rfind("greenpack ", 0), 0u);
  EXPECT_NE(value_of(png.text, "parameters").find("cells=16 phi=0.742 k=1; config=C2"), std::string::npos);
  const std::string pdf = read_text(dir / "fig3.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/Title (fig3)"), std::string::npos);
  EXPECT_NE(read_text(dir / "fig3.svg").find("<svg"), std::string::npos);
  EXPECT_NE(read_text(dir / "table1.md").find(analysis::to_markdown(r.table)), std::string::npos);
  // A chosen format only.
  o.formats = {render::Format::pdf};
  const fs::path pdf_only = out_dir("pdf-only");
  const auto only = figures::render_figures({"fig7"}, r, pdf_only, pdf_only, o);
  EXPECT_EQ(only.written, std::vector<fs::path>{pdf_only / "fig7.pdf"});
}

TEST(Figures, StaleFilesOfTheDrawnFiguresAreRemovedAndNamed) {
  const EnsembleResults r = paper_like_results();
  const fs::path dir = out_dir("stale");
  figures::FigureOptions o;
  o.formats = {render::Format::png};
  for (const char* f : {"fig3_old.png", "fig3.pdf", "fig3.png.123-0.tmp", "fig30.png", "maps_old.png", "notes.txt"})
    std::ofstream(dir / f) << "old";
  fs::create_symlink(dir / "notes.txt", dir / "fig3_link.png");
  const figures::RenderReport report = figures::render_figures({"fig3"}, r, dir, dir, o);
  EXPECT_EQ(report.removed, (std::vector<fs::path>{dir / "fig3.pdf", dir / "fig3.png.123-0.tmp", dir / "fig3_old.png"}));
  for (const char* kept : {"fig30.png", "maps_old.png", "notes.txt", "fig3_link.png", "fig3.png", "manifest.json"})
    EXPECT_TRUE(fs::exists(fs::symlink_status(dir / kept))) << kept;
  const std::string manifest = read_text(dir / "manifest.json");
  EXPECT_NE(manifest.find("\"fig3\""), std::string::npos);
  EXPECT_NE(manifest.find("fig3.png"), std::string::npos);
  EXPECT_EQ(manifest.find("fig3_old.png"), std::string::npos);
  // The family's render time, in the report and the manifest (parsed: a number, > 0).
  ASSERT_EQ(report.seconds.size(), 1u);
  EXPECT_EQ(report.seconds[0].first, "fig3");
  EXPECT_GT(report.seconds[0].second, 0.0);
  const nlohmann::json j = nlohmann::json::parse(manifest);
  EXPECT_DOUBLE_EQ(j["figures"]["fig3"]["render_seconds"].get<double>(), report.seconds[0].second);
}

// ---- per-particle maps from real files -------------------------------------------------------

struct RealRun {
  fs::path dir;
  EnsembleResults results;
  RelaxedPacking packing;
  ResponseResult response;
};

// A 4-cell FCC crystal with two vacancies, its linear response at delta_d = 1e-4 (or the
// given ones) on disk, and the synthetic results pointing at the files, one response per
// delta_d with one depth of 2.0.
RealRun real_run(const std::string& name, const std::vector<double>& delta_d = {1e-4}) {
  RealRun run;
  run.dir = out_dir(name);
  PackingSpec spec;
  spec.cells = 4;
  spec.remove = 2;
  run.packing = make_relaxed_packing(spec, "test");
  ResponseSpec rs;
  rs.methods = {ResponseMethod::linear};
  rs.delta_d = delta_d;
  rs.depths = {2.0};
  run.response = compute_response(run.packing, rs, "test");
  io::write_packing_file(run.dir / "p0.h5", run.packing);
  io::write_response_file(run.dir / "r0.h5", run.response, rs, run.packing, "p0.h5");
  run.results = test::synthetic_results();
  run.results.configs.resize(1);
  ConfigSummary& c = run.results.configs[0];
  c.packing_files = {"p0.h5"};
  c.response_files = {"r0.h5"};
  c.responses.resize(1);
  c.responses[0].depths.resize(1);
  c.responses[0].depths[0].depth = 2.0;
  for (std::size_t k = 1; k < delta_d.size(); ++k) {
    c.responses.push_back(c.responses[0]);
    c.responses.back().delta_d = delta_d[k];
    c.responses.back().force = delta_d[k] / 2;
  }
  c.responses[0].delta_d = delta_d[0];
  return run;
}

bool same_cells(const std::vector<render::Cell>& a, const std::vector<render::Cell>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].value != b[i].value) return false;
  return true;
}

// A render makes each per-particle panel once (the per-configuration map pages, the pages
// across configurations, the side family and Figs. 2 and 6 show the same panels) and reads a
// configuration's packings once for all its runs; the kept panel is the one made afresh.
TEST(Figures, ParticlePanelsAreMadeOnceAndPackingsReadOncePerConfiguration) {
  const RealRun run = real_run("panels", {1e-4, 1e-3});
  figures::FigureOptions o;
  figures::detail::ParticleData particles(run.dir);
  figures::detail::FeatureErrorCache errors(run.dir);
  const FigureInput in{run.results, run.dir, o, particles, errors};
  const ConfigSummary& c = run.results.configs[0];
  const auto face = [&](std::size_t r) {
    return figures::detail::face_panel(in, c, c.responses[r], c.responses[r].depths[0], figures::MapStyle::particles, "");
  };
  const render::MapPanel first = face(0);
  EXPECT_EQ(particles.files_read(), 2u);  // p0.h5, r0.h5
  EXPECT_TRUE(same_cells(face(0).cells, first.cells));
  figures::detail::side_panel(in, c, c.responses[0], figures::MapStyle::particles, "");
  EXPECT_EQ(particles.files_read(), 2u);
  face(1);
  EXPECT_EQ(particles.files_read(), 3u);  // r0.h5 again for delta_d = 1e-3, not p0.h5
  // Made afresh from the files, as before the panels were kept.
  figures::detail::ParticleData fresh(run.dir);
  const auto& samples = fresh.get(c, "linear", 1e-4);
  const double half = samples[0].sample.box.L / 2;
  EXPECT_TRUE(same_cells(first.cells, figures::detail::particle_cells(figures::detail::face_discs(samples, 2.0, half).discs)));
}

TEST(Figures, ParticleMapsPoolTheFacesOfALatticeSiteBySite) {
  const RealRun run = real_run("particles");
  figures::detail::ParticleData data(run.dir);
  const auto& samples = data.get(run.results.configs[0], "linear", 1e-4);
  ASSERT_EQ(samples.size(), 1u);
  const figures::detail::SlabDiscs discs = figures::detail::face_discs(samples, 2.0, samples[0].sample.box.L / 2);
  ASSERT_TRUE(discs.pooled);
  EXPECT_EQ(discs.slabs, 6u);
  // Independently: the disc nearest a site is the mean over the six faces of the particle
  // nearest that site in each face's slab, times h^2 / F.
  const auto& s = samples[0];
  const double F = run.response.runs[0].force;
  std::size_t checked = 0;
  for (const render::Disc& d : discs.discs) {
    if (std::abs(d.x) > 2.5 || std::abs(d.y) > 2.5) continue;  // inner sites: no periodic images involved
    double sum = 0;
    int faces = 0;
    for (Face f : all_faces) {
      double best = 0.3 * 0.3, value = NAN;
      for (const SlabParticle& q : face_slab(s.sample, f, 2.0, s.slab)) {
        const double r2 = (q.u - d.x) * (q.u - d.x) + (q.v - d.y) * (q.v - d.y);
        if (r2 < best) best = r2, value = q.sigma;
      }
      if (std::isfinite(value)) sum += value, ++faces;
    }
    ASSERT_GT(faces, 0);
    EXPECT_NEAR(d.value, sum / faces * 4.0 / F, 1e-9 * std::abs(sum / faces * 4.0 / F) + 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 5u);
  // The file data: the particle rendering of the maps family draws them.
  figures::FigureOptions o;
  o.formats = {render::Format::png};
  const auto report = figures::render_figures({"maps"}, run.results, run.dir, run.dir / "figures", o);
  EXPECT_TRUE(contains(report.written, "maps_C2_linear_dd0.0001.png"));
}

// The per-particle map of a lattice layer shows particles, not the gaps between them: the
// panel's area covered by the particles' cells, found by testing points of a fine grid against
// the drawn polygons, is above what the discs of true section cover (pi / 4 = 79 % of a (001)
// layer), no point lies in two cells, and in the PNG each particle has the colour map's colour
// at its value.
TEST(Figures, ParticleMapsCoverTheLayerAndTakeTheMapsColours) {
  const RealRun run = real_run("cells");
  figures::FigureOptions o;
  figures::detail::ParticleData particles(run.dir);
  figures::detail::FeatureErrorCache errors(run.dir);
  const FigureInput in{run.results, run.dir, o, particles, errors};
  const ConfigSummary& c = run.results.configs[0];
  render::MapPanel panel = figures::detail::face_panel(in, c, c.responses[0], c.responses[0].depths[0],
                                                       figures::MapStyle::particles, "");
  panel.marks.clear();
  ASSERT_GT(panel.cells.size(), 20u);
  const auto inside = [](const render::Cell& cell, double x, double y) {  // convex, either orientation
    int sign = 0;
    for (std::size_t i = 0; i < cell.x.size(); ++i) {
      const std::size_t j = (i + 1) % cell.x.size();
      const double cross = (cell.x[j] - cell.x[i]) * (y - cell.y[i]) - (cell.y[j] - cell.y[i]) * (x - cell.x[i]);
      const int s = cross > 0 ? 1 : cross < 0 ? -1 : 0;
      if (s != 0 && sign != 0 && s != sign) return false;
      if (s != 0) sign = s;
    }
    return true;
  };
  const int n = 150;
  int covered = 0, twice = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = panel.x_min + (i + 0.5) * (panel.x_max - panel.x_min) / n;
      const double y = panel.y_min + (j + 0.5) * (panel.y_max - panel.y_min) / n;
      int hits = 0;
      for (const render::Cell& cell : panel.cells) hits += inside(cell, x, y);
      covered += hits > 0;
      twice += hits > 1;
    }
  EXPECT_GT(covered, 0.9 * n * n) << "covered fraction " << static_cast<double>(covered) / (n * n);
  EXPECT_LT(twice, n * n / 200);  // only points on shared edges, to rounding

  render::MapFigure fig;
  fig.rows = {{panel}};
  fig.scale = render::colour_scale(render::colour_map("rdbu"), fig.rows[0], std::nullopt, "σ h² / F");
  const render::MapFigureLayout L = render::layout_map_figure(fig, 80);
  render::PageOutput out;
  out.stem = out_dir("cells-png") / "panel";
  out.formats = {render::Format::png};
  render::write_page(out, {80, L.page_height_mm}, [&](render::Page& page) { render::draw_map_figure(page, fig, L); });
  const render::PngFile png = render::read_png(out.stem.string() + ".png");
  const double px_per_mm = png.image.width / 80.0;
  const render::Frame& f = L.frames[0][0];
  std::size_t checked = 0;
  for (const render::Cell& cell : panel.cells) {
    double cx = 0, cy = 0;
    for (std::size_t k = 0; k < cell.x.size(); ++k) cx += cell.x[k] / cell.x.size(), cy += cell.y[k] / cell.y.size();
    if (std::abs(cx) > 0.8 * panel.x_max || std::abs(cy) > 0.8 * panel.y_max) continue;  // away from the frame
    const render::Rgb got = png.image.rgb(static_cast<int>(f.page_x(cx) * px_per_mm),
                                          static_cast<int>(f.page_y(cy) * px_per_mm));
    const render::Rgb want =
        render::colour_at(*fig.scale.map, std::clamp((cell.value - fig.scale.lo) / (fig.scale.hi - fig.scale.lo), 0.0, 1.0));
    EXPECT_LE(std::abs(got.r - want.r) + std::abs(got.g - want.g) + std::abs(got.b - want.b), 6)
        << "cell at (" << cx << ", " << cy << ") value " << cell.value;
    ++checked;
  }
  EXPECT_GT(checked, 10u);
}

TEST(Figures, SchematicPicksTheSourceAsThePerturbStageDoes) {
  const fs::path dir = out_dir("schematic");
  PackingSpec spec;
  spec.cells = 4;
  RelaxedPacking rp = make_relaxed_packing(spec, "test");
  // Shrink the particle nearest the centre until it touches nothing: a rattler, which the
  // perturb stage passes over.
  const std::size_t centre = central_particle(rp.packing);
  rp.packing.diameters[centre] = 0.5;
  io::write_packing_file(dir / "p.h5", rp);
  EnsembleResults r = paper_like_results();
  r.configs[0].packing_files = {"p.h5"};
  figures::FigureOptions o;
  o.formats = {render::Format::png};
  o.schematic_pixels = 300;
  figures::render_figures({"fig1"}, r, dir, dir, o);
  const std::string params = value_of(render::read_png(dir / "fig1.png").text, "parameters");
  const std::size_t at = params.find("source=");
  ASSERT_NE(at, std::string::npos) << params;
  const std::size_t source = std::stoul(params.substr(at + 7));
  EXPECT_NE(source, centre);
  // Independently: the nearest particle to the centre with four or more contacts.
  const Packing& p = rp.packing;
  double best = INFINITY;
  std::size_t expected = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    int contacts = 0;
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && norm(p.box.separation(load3(p.positions, i), load3(p.positions, j))) <
                        0.5 * (p.diameters[i] + p.diameters[j]))
        ++contacts;
    if (contacts < 4) continue;
    const Vec3 c{p.box.L / 2, p.box.L / 2, p.box.L / 2};
    const double d = norm(p.box.separation(c, load3(p.positions, i)));
    if (d < best) best = d, expected = i;
  }
  EXPECT_EQ(source, expected);
}

// ---- the command line ------------------------------------------------------------------------

struct CommandRun {
  int status;
  std::string out;
};
CommandRun run_greenpack(const std::string& args) {
  const std::string cmd = std::string(GREENPACK_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(Figures, RenderCommand) {
  const fs::path run_dir = out_dir("cli");
  io::write_results_file(run_dir / "results.h5", paper_like_results());
  const std::string results = (run_dir / "results.h5").string();
  // The folder works as RESULTS; progress is a count, not a line per file.
  const CommandRun table = run_greenpack("render " + run_dir.string() + " --figure table --format png");
  EXPECT_EQ(table.status, 0) << table.out;
  EXPECT_NE(table.out.find((run_dir / "figures" / "table1.md").string()), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("[figures] 1/1"), std::string::npos) << table.out;
  EXPECT_TRUE(fs::exists(run_dir / "figures" / "table1.png"));
  EXPECT_FALSE(fs::exists(run_dir / "figures" / "table1.pdf"));

  const CommandRun two = run_greenpack("render " + results + " --figure fig3,fig7 --format pdf,svg --maps pixels --out " +
                                       (run_dir / "two").string() + " --colormap puor --range=-0.5,0.5 --quiet");
  EXPECT_EQ(two.status, 0) << two.out;
  EXPECT_TRUE(fs::exists(run_dir / "two" / "fig3.pdf"));
  EXPECT_TRUE(fs::exists(run_dir / "two" / "fig7.svg"));
  EXPECT_EQ(two.out.find("greenpack: figures"), std::string::npos) << two.out;

  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--figure fig9", "unknown figure 'fig9'; choose one of: fig1"},
           {"--format png,gif", "unknown format 'gif'"},
           {"--colormap jet", "--colormap"},
           {"--range 1", "--range 1: expected LO,HI"},
           {"--range 2,1", "needs finite LO < HI"},
           {"--figure fig5 --format png --out " + (run_dir / "none").string(), ""}}) {
    const CommandRun bad = run_greenpack("render " + results + " " + args);
    if (message.empty()) {  // the synthetic C2 and C6 have delta_d = 0.01: fig5 draws
      EXPECT_EQ(bad.status, 0) << args << ": " << bad.out;
      continue;
    }
    EXPECT_EQ(bad.status, 2) << args << ": " << bad.out;
    EXPECT_NE(bad.out.find(message), std::string::npos) << args << ": " << bad.out;
  }
  const fs::path foreign = run_dir / "foreign.h5";
  io::write_atomically(foreign, [](H5::H5File&) {});
  const CommandRun f = run_greenpack("render " + foreign.string());
  EXPECT_EQ(f.status, 2) << f.out;
  EXPECT_NE(f.out.find("not a greenpack results file"), std::string::npos) << f.out;
}

}  // namespace
}  // namespace gp
