// The paper figures' finishing rules: Fig. 3's delta_d all visible (the grey line over thinned
// markers, checked in the PNG), Fig. 7's Boussinesq-at-F curve in full unless it is the
// outlier, Fig. 6's three panels with C11's stand-in, and Fig. 4's error bars read from each
// response file once per render, also from files of the previous response format.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "analysis/convection_wave.hpp"
#include "analysis/ensemble.hpp"
#include "figures/figure_common.hpp"
#include "figures/figure_feature_errors.hpp"
#include "figures/figure_particles.hpp"
#include "figures/figures.hpp"
#include "io/hdf5_file.hpp"  // H5Cpp
#include "io/packing_file.hpp"
#include "io/response_file.hpp"
#include "render/page.hpp"
#include "render/png_reader.hpp"
#include "stages/fit_stage.hpp"
#include "synthetic_results.hpp"

namespace gp {
namespace {

namespace fs = std::filesystem;
using figures::detail::BuiltPage;
constexpr double kSqrt2 = std::numbers::sqrt2;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("greenpack-figures-paper-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The synthetic results without per-realisation files, their cuts sampled every 0.05 d like a
// run's true-position cuts (~450 samples over the box).
EnsembleResults dense_results() {
  EnsembleResults r = test::synthetic_results();
  for (ConfigSummary& c : r.configs) {
    c.packing_files.clear();
    c.response_files.clear();
  }
  r.configs[0].responses.push_back(test::synthetic_response("linear", 1e-2, {1.0, 0.2}, true));
  for (ConfigSummary& c : r.configs)
    for (ResponseSummary& resp : c.responses)
      for (DepthSummary& d : resp.depths) {
        analysis::Profile p;
        for (int i = -220; i <= 220; ++i) {
          const double x = 0.05 * i;
          p.x.push_back(x);
          p.value.push_back(analysis::convection_wave_stress(x, d.depth, 1.0, 1.0, 0.2) * d.depth * d.depth);
          p.error.push_back(0.002 + 0.01 * std::abs(p.value.back()));
        }
        d.cut = p;
      }
  return r;
}

BuiltPage only_page(const EnsembleResults& r, figures::detail::Jobs (*plan)(const figures::detail::FigureInput&)) {
  figures::FigureOptions o;
  o.map_style = figures::MapStyle::pixels;
  figures::detail::ParticleData particles(".");
  figures::detail::FeatureErrorCache errors(".");
  const figures::detail::FigureInput in{r, ".", o, particles, errors};
  const figures::detail::Jobs jobs = plan(in);
  return jobs.front().build();
}

// Fig. 3: in the PNG, the grey line of delta_d = 1e-2 shows along each depth's curve, not hidden
// under ~450 markers per curve; and the open and filled markers of one depth do not sit on
// each other (the delta_d collapse onto one curve in the linear regime).
TEST(FiguresPaper, Fig3GreyLineShowsOutsideTheMarkers) {
  const EnsembleResults r = dense_results();
  const BuiltPage page = only_page(r, figures::detail::plan_fig3);
  ASSERT_EQ(page.plots.size(), 1u);
  const render::LinePlot& plot = page.plots[0];
  const render::Frame& f = page.plot_layouts[0].frame;
  render::PageOutput out;
  out.stem = scratch("fig3") / "fig3";
  out.formats = {render::Format::png};
  render::write_page(out, page.size, page.draw);
  const render::PngFile png = render::read_png(out.stem.string() + ".png");
  const double px_per_mm = png.image.width / page.size.width_mm;
  const auto grey_near = [&](double x_mm, double y_mm) {
    const int cx = static_cast<int>(x_mm * px_per_mm), cy = static_cast<int>(y_mm * px_per_mm);
    for (int dy = -2; dy <= 2; ++dy) {
      const render::Rgb c = png.image.rgb(cx, cy + dy);
      if (std::abs(c.r - 150) <= 10 && std::abs(c.g - 150) <= 10 && std::abs(c.b - 150) <= 10) return true;
    }
    return false;
  };
  std::size_t grey_series = 0;
  for (const render::Series& s : plot.series) {
    if (s.style.colour != render::Rgb{150, 150, 150}) continue;
    ++grey_series;
    std::size_t seen = 0, sampled = 0;
    for (std::size_t i = 0; i < s.x.size(); i += 5) {
      const double x_mm = f.page_x(s.x[i]), y_mm = f.page_y(s.y[i]);
      if (x_mm < f.box.x + 1 || x_mm > f.box.right() - 1) continue;
      ++sampled;
      seen += grey_near(x_mm, y_mm);
    }
    ASSERT_GT(sampled, 50u);
    EXPECT_GT(static_cast<double>(seen), 0.9 * static_cast<double>(sampled))
        << "grey line visible at " << seen << " of " << sampled << " points";
  }
  EXPECT_EQ(grey_series, 3u);  // one per depth
  // Open (1e-4) and filled (1e-3) markers of a depth: at most one per d, and never within 1 mm
  // of each other on the page.
  for (const render::Series& open : plot.series) {
    if (!open.style.open) continue;
    for (const render::Series& filled : plot.series) {
      if (filled.style.open || filled.style.marker != open.style.marker || filled.style.colour != open.style.colour)
        continue;
      const std::vector<std::size_t> a = render::marker_points(open), b = render::marker_points(filled);
      EXPECT_LE(a.size(), 24u);
      EXPECT_LE(b.size(), 24u);
      for (std::size_t i : a)
        for (std::size_t j : b)
          EXPECT_GT(std::hypot(f.page_x(open.x[i]) - f.page_x(filled.x[j]), f.page_y(open.y[i]) - f.page_y(filled.y[j])),
                    1.0);
    }
  }
}

// Boussinesq at F from its formula, rescaled: 3 / (2 pi) h^5 / (h^2 + x^2)^(5/2).
double boussinesq_rescaled(double x, double h) {
  return 3 / (2 * std::numbers::pi) * std::pow(h, 5) / std::pow(h * h + x * x, 2.5);
}

DepthSummary& c12_cut(EnsembleResults& r) {
  for (ConfigSummary& c : r.configs)
    for (ResponseSummary& resp : c.responses)
      for (DepthSummary& d : resp.depths)
        if (c.name == "C12" && resp.delta_d == 1e-3 && std::abs(d.depth - 3 * kSqrt2) < 1e-9) return d;
  throw std::logic_error("no C12 cut");
}

// Fig. 7: the y range holds the Boussinesq-at-F curve unless that curve alone would stretch it
// more than 3 times; then its legend entry says that it leaves the frame and how far.
TEST(FiguresPaper, Fig7ShowsBoussinesqAtForceInFullUnlessItIsTheOutlier) {
  EnsembleResults r = dense_results();
  DepthSummary& d = c12_cut(r);
  const double h = d.depth, peak = boussinesq_rescaled(0, h);  // 0.477
  // A cut between 0.25 and 0.45: Boussinesq (0.003 .. 0.477) stretches the range 2.4 times.
  const auto [lo, hi] = std::minmax_element(d.cut.value.begin(), d.cut.value.end());
  const double v0 = *lo, v1 = *hi;
  for (double& v : d.cut.value) v = 0.25 + 0.2 * (v - v0) / (v1 - v0);
  for (double& e : d.cut.error) e = 0.002;
  {
    const BuiltPage page = only_page(r, figures::detail::plan_fig7);
    const render::LinePlotLayout& L = page.plot_layouts[0];
    const render::Series& b = page.plots[0].series[1];
    ASSERT_NE(b.label.find("amplitude F"), std::string::npos);
    EXPECT_TRUE(L.off_scale.empty());
    for (double x : {b.x.front(), 0.0, b.x.back()}) {
      EXPECT_GE(boussinesq_rescaled(x, h), L.frame.y0) << "x = " << x;
      EXPECT_LE(boussinesq_rescaled(x, h), L.frame.y1) << "x = " << x;
    }
    for (const render::LegendEntry& e : L.legend) EXPECT_EQ(e.label.find("off scale"), std::string::npos) << e.label;
  }
  // A cut of span 0.02: Boussinesq would stretch the range 24 times; it leaves the frame, the
  // data fill it, and the legend says so with the curve's peak.
  for (double& v : d.cut.value) v = 0.3 + 0.1 * (v - 0.25);
  {
    const BuiltPage page = only_page(r, figures::detail::plan_fig7);
    const render::LinePlotLayout& L = page.plot_layouts[0];
    ASSERT_EQ(L.off_scale, std::vector<std::size_t>{1});
    EXPECT_LT(L.frame.y1, 0.35);
    EXPECT_GT(L.frame.y0, 0.25);
    char expected[64];
    std::snprintf(expected, sizeof expected, "(off scale, %.3g to %.3g)", boussinesq_rescaled(d.cut.x.front(), h), peak);
    bool said = false;
    for (const render::LegendEntry& e : L.legend) said |= e.label == "Boussinesq, amplitude F " + std::string(expected);
    EXPECT_TRUE(said) << "legend lacks " << expected << "; first entry " << L.legend[1].label;
  }
}

// Fig. 6: C8, C11 and C12; without C11 the most disordered configuration of C1-C10 stands in
// its place, titled with its own name and z and noted "in C11's place"; never one less
// disordered than C8.
TEST(FiguresPaper, Fig6TakesC11sStandIn) {
  EnsembleResults r = dense_results();
  // z = 12 - M / 1000 in the synthetic configurations; C6 at Table 1's z.
  r.configs[1].z.mean = 11.22;
  r.configs.push_back(test::synthetic_config("C7", 1040, {1.0, 0.25}, {1e-3}));
  r.configs.push_back(test::synthetic_config("C8", 1330, {1.0, 0.25}, {1e-3}));
  r.configs.push_back(test::synthetic_config("C9", 1530, {0.9, 0.25}, {1e-3}));
  const auto panels = [&] {
    const BuiltPage page = only_page(r, figures::detail::plan_fig6);
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& row : page.map->rows)
      for (const render::MapPanel& p : row) out.emplace_back(p.title, p.note);
    return out;
  };
  using Panels = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(panels(), (Panels{{"C8, z = 10.67", ""}, {"C9, z = 10.47", "in C11's place"}, {"C12, z = 6.00", ""}}));
  r.configs.push_back(test::synthetic_config("C11", 2400, {0.5, 0.3}, {1e-3}));
  EXPECT_EQ(panels(), (Panels{{"C8, z = 10.67", ""}, {"C11, z = 9.60", ""}, {"C12, z = 6.00", ""}}));
  r.configs.pop_back();
  r.configs.erase(std::find_if(r.configs.begin(), r.configs.end(), [](auto& c) { return c.name == "C9"; }));
  EXPECT_EQ(panels(), (Panels{{"C8, z = 10.67", ""}, {"C12, z = 6.00", ""}}));  // C7 is less disordered than C8
}

// A Fig. 6 panel whose mean holds fewer than all realisations (the others outside the linear
// regime at delta_d = 1e-3) says how many; one whose every realisation is nonlinear says so.
TEST(FiguresPaper, Fig6SaysHowManyRealisationsEachMeanHolds) {
  EnsembleResults r = dense_results();
  r.configs[1].z.mean = 11.22;  // C6 at Table 1's z, so that C9 stands in for C11
  r.configs.push_back(test::synthetic_config("C8", 1330, {1.0, 0.25}, {1e-3}));
  r.configs.push_back(test::synthetic_config("C9", 1530, {0.9, 0.25}, {1e-3}));
  for (ConfigSummary& c : r.configs) {
    c.realisations_ok = 20;
    for (ResponseSummary& s : c.responses) s.realisations = 20;
  }
  const auto response_of = [&](const std::string& name) -> ResponseSummary& {
    auto& responses = std::find_if(r.configs.begin(), r.configs.end(), [&](auto& c) { return c.name == name; })->responses;
    return *std::find_if(responses.begin(), responses.end(), [](auto& s) { return s.delta_d == 1e-3; });
  };
  response_of("C9").realisations = 1;
  response_of("C9").realisations_nonlinear = 19;
  response_of("C12").realisations_nonlinear = 20;
  response_of("C12").nonlinear_regime = true;
  const BuiltPage page = only_page(r, figures::detail::plan_fig6);
  std::vector<std::string> notes;
  for (const auto& row : page.map->rows)
    for (const render::MapPanel& p : row) notes.push_back(p.note);
  EXPECT_EQ(notes, (std::vector<std::string>{"", "in C11's place\n1 of 20 linear", "all 20 nonlinear"}));
}

// A 4-cell crystal with two vacancies and its linear response at two delta_d, written twice as
// two realisations' files.
struct TwoFiles {
  fs::path dir;
  ConfigSummary config;
  std::size_t particles = 0;
};
TwoFiles two_files(const std::string& name) {
  TwoFiles t{scratch(name), {}};
  PackingSpec spec;
  spec.cells = 4;
  spec.remove = 2;
  const RelaxedPacking p = make_relaxed_packing(spec, "test");
  t.particles = p.packing.size();
  ResponseSpec rs;
  rs.methods = {ResponseMethod::linear};
  rs.delta_d = {1e-4, 1e-3};
  rs.depths = {1.5, 2.5};
  const ResponseResult response = compute_response(p, rs, "test");
  io::write_packing_file(t.dir / "p0.h5", p);
  t.config.name = "C2";
  for (const char* f : {"r0.h5", "r1.h5"}) {
    io::write_response_file(t.dir / f, response, rs, p, "p0.h5");
    t.config.response_files.push_back(f);
  }
  for (double dd : rs.delta_d) {
    ResponseSummary s;
    s.method = "linear";
    s.delta_d = dd;
    for (double h : rs.depths) {
      DepthSummary d;
      d.depth = h;
      d.features.baseline = 0.1;  // "global"
      s.depths.push_back(d);
    }
    t.config.responses.push_back(s);
  }
  return t;
}

// The cuts reader gives what the full reader gives for the parts Fig. 4 needs, and it (with
// the per-particle reader) also takes a file of the previous format, which the full reader,
// the stage cache's, refuses.
TEST(FiguresPaper, CutsReaderMatchesTheSummaryAndReadsThePreviousFormat) {
  const TwoFiles t = two_files("cuts");
  const fs::path file = t.dir / "r0.h5";
  const ResponseResult full = io::read_response_summary(file), cuts = io::read_response_cuts(file);
  ASSERT_EQ(cuts.runs.size(), full.runs.size());
  for (std::size_t r = 0; r < full.runs.size(); ++r) {
    EXPECT_EQ(cuts.runs[r].method, full.runs[r].method);
    EXPECT_EQ(cuts.runs[r].delta_d, full.runs[r].delta_d);
    EXPECT_EQ(cuts.runs[r].force, full.runs[r].force);
    ASSERT_EQ(cuts.runs[r].depths.size(), full.runs[r].depths.size());
    for (std::size_t k = 0; k < full.runs[r].depths.size(); ++k) {
      EXPECT_EQ(cuts.runs[r].depths[k].depth, full.runs[r].depths[k].depth);
      EXPECT_EQ(cuts.runs[r].depths[k].background, full.runs[r].depths[k].background);
      EXPECT_EQ(cuts.runs[r].depths[k].cut.x, full.runs[r].depths[k].cut.x);
      EXPECT_EQ(cuts.runs[r].depths[k].cut.value, full.runs[r].depths[k].cut.value);
    }
  }
  try {  // the format attribute of the previous version
    H5::H5File h5(file.string(), H5F_ACC_RDWR);
    H5::Group g = h5.openGroup("response");
    H5::Attribute format = g.openAttribute("format");  // same length: rewritten in place
    format.write(format.getStrType(), std::string("greenpack-response/2"));
  } catch (const H5::Exception& e) {
    FAIL() << "rewriting the format: " << e.getDetailMsg();
  }
  EXPECT_THROW(io::read_response_summary(file), io::FileError);
  EXPECT_EQ(io::read_response_cuts(file).runs.size(), full.runs.size());
  EXPECT_EQ(io::read_response_particles(file, "linear", 1e-4).stress.size(), t.particles);
}

// Fig. 4's error bars: one read of each response file for every response of the configuration,
// and the standard error of W and Delta r_peak over the double-peaked realisations, computed
// here from the full reader and the fit stage's features.
TEST(FiguresPaper, FeatureErrorsReadEachResponseFileOnce) {
  const TwoFiles t = two_files("errors");
  figures::detail::FeatureErrorCache cache(t.dir);
  for (int pass = 0; pass < 2; ++pass)
    for (const ResponseSummary& s : t.config.responses) {
      const figures::detail::FeatureErrors& e = cache.get(t.config, s);
      ASSERT_EQ(e.width.size(), s.depths.size());
      for (std::size_t k = 0; k < s.depths.size(); ++k) {
        std::vector<double> w, sep;
        for (const std::string& f : t.config.response_files)
          for (const ResponseRun& run : io::read_response_summary(t.dir / f).runs) {
            if (run.delta_d != s.delta_d) continue;
            const CutFeatures c = cut_features(run.depths[k], run.depths[k].cut, run.force, Baseline::global);
            if (c.shape != "double") continue;
            w.push_back(c.width);
            sep.push_back(c.delta_r_peak);
          }
        if (w.size() < 2) {
          EXPECT_TRUE(std::isnan(e.width[k]));
          continue;
        }
        EXPECT_EQ(e.width[k], analysis::ensemble_mean(w).error);
        EXPECT_EQ(e.separation[k], analysis::ensemble_mean(sep).error);
      }
    }
  EXPECT_EQ(cache.files_read(), 2u);  // two files, two responses, two passes
}

}  // namespace
}  // namespace gp
