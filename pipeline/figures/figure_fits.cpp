// Figs. 4 and 5: peak width and separation against depth with their fits, and the
// convection-wave fits across configurations.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/convection_wave.hpp"
#include "figures/figure_common.hpp"

namespace gp::figures::detail {
namespace {

std::string fmt(const char* f, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

std::vector<double> dense(double lo, double hi, int n = 121) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = lo + (hi - lo) * i / (n - 1);
  return x;
}

}  // namespace

Paths peaks_figure(const EnsembleResults& results, const std::filesystem::path& out_dir) {
  Paths out;
  for (const ConfigSummary& c : results.configs)
    for (const ResponseSummary& r : c.responses) {
      render::Series w{"W", {}, {}, {}, false, false, render::Marker::circle, series_colour(0)};
      render::Series dr{"Δr#dpeak#u", {}, {}, {}, false, false, render::Marker::square, series_colour(1)};
      for (const DepthSummary& d : r.depths) {
        if (d.features.shape != "double") continue;
        if (std::isfinite(d.features.width)) {
          w.x.push_back(d.depth);
          w.y.push_back(d.features.width);
        }
        if (std::isfinite(d.features.delta_r_peak)) {
          dr.x.push_back(d.depth);
          dr.y.push_back(d.features.delta_r_peak);
        }
      }
      if (w.x.empty() && dr.x.empty()) continue;
      double h_max = 0;
      for (double h : w.x) h_max = std::max(h_max, h);
      for (double h : dr.x) h_max = std::max(h_max, h);
      const std::vector<double> hs = dense(0.0, 1.1 * h_max);
      render::LinePlot plot;
      std::vector<render::Series> fits;
      auto add_fits = [&](const std::string& name, const std::optional<analysis::LineFit>& line,
                          const std::optional<analysis::PowerLawFit>& power, render::Rgb colour) {
        if (line) {
          render::Series s{name + " = a + b h, b = " + fmt("%.3g ± %.2g", line->slope, line->slope_error), hs, {},
                           {}, true, true, render::Marker::none, colour};
          for (double h : hs) s.y.push_back(line->intercept + line->slope * h);
          fits.push_back(std::move(s));
        }
        if (power) {
          render::Series s{name + " = A h#up#d, p = " + fmt("%.3g ± %.2g", power->exponent, power->exponent_error),
                           {}, {}, {}, true, false, render::Marker::none, colour};
          for (double h : hs)
            if (h > 0) {
              s.x.push_back(h);
              s.y.push_back(power->prefactor * std::pow(h, power->exponent));
            }
          fits.push_back(std::move(s));
        }
      };
      add_fits("W", r.width_line, r.width_power, series_colour(0));
      add_fits("Δr", r.separation_line, r.separation_power, series_colour(1));
      if (!w.x.empty()) plot.series.push_back(w);
      if (!dr.x.empty()) plot.series.push_back(dr);
      for (auto& f : fits) plot.series.push_back(std::move(f));
      plot.title = response_title(c, r) + ": double-peak features";
      plot.x_label = "h / d";
      plot.y_label = "W, Δr#dpeak#u / d";
      plot.x_range = std::pair{0.0, 1.1 * h_max};
      auto y = range_with_legend_room(plot.series, plot.series.size());
      y.first = 0.0;
      plot.y_range = y;
      plot.text = png_text(results, "peaks",
                           "config=" + c.name + " method=" + r.method + " delta_d=" + number_token(r.delta_d) +
                               " double-peaked depths=" + std::to_string(std::max(w.x.size(), dr.x.size())));
      const auto path = out_dir / ("peaks_" + response_token(c, r) + ".png");
      render::write_line_plot(path, plot);
      out.push_back(path);
    }
  if (out.empty()) throw NothingToDraw("figure 'peaks': no depth of the results has a double-peaked cut");
  return out;
}

Paths cw_figure(const EnsembleResults& results, const std::filesystem::path& out_dir) {
  const std::vector<ResponseKey> keys = response_keys(results);
  // Configurations ordered by the number of removed sites M (the paper's C2 ... C8).
  std::vector<const ConfigSummary*> configs;
  for (const ConfigSummary& c : results.configs) configs.push_back(&c);
  std::stable_sort(configs.begin(), configs.end(), [](auto* a, auto* b) { return a->removed < b->removed; });

  Paths out;
  for (const ResponseKey& k : keys) {
    struct Entry {
      const ConfigSummary* config;
      const ResponseSummary* response;
      const DepthSummary* depth;
    };
    std::vector<Entry> entries;
    for (const ConfigSummary* c : configs)
      for (const ResponseSummary& r : c->responses)
        if (r.method == k.method && r.delta_d == k.delta_d)
          for (const DepthSummary& d : r.depths)
            if (std::abs(d.depth - k.depth) < 1e-9) entries.push_back({c, &r, &d});
    std::vector<const Entry*> fitted;
    for (const Entry& e : entries)
      if (e.depth->cw && e.depth->cw_well_determined) fitted.push_back(&e);
    if (fitted.empty()) continue;

    const std::string where = depth_label(k.depth) + ", " + k.method + ", δd = " + delta_label(k.delta_d);
    const std::string token = "cw_" + k.method + "_dd" + number_token(k.delta_d) + "_h" + number_token(k.depth);
    std::string names;
    for (const Entry& e : entries) append_item(names, e.config->name, ",");
    const std::string params = "configs=" + names + " method=" + k.method + " delta_d=" + number_token(k.delta_d) +
                               " h=" + number_token(k.depth);

    // (a) the profiles of every configuration, with the CW fit of the median fitted one.
    const Entry& shown = *fitted[fitted.size() / 2];
    render::LinePlot a;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      render::Series s = profile_series(entries[i].depth->cut, entries[i].config->name, series_colour(i), series_marker(i));
      if (!s.x.empty()) a.series.push_back(std::move(s));
    }
    if (a.series.empty()) continue;
    {
      const analysis::CwFit& f = *shown.depth->cw;
      const double h = k.depth, F = shown.response->force;
      const auto& x = shown.depth->cut.x;
      double lo = x.front(), hi = x.back();
      render::Series s{shown.config->name + ": CW fit, c′ = " + fmt("%.3g, ω = %.3g", f.c_prime, f.omega), dense(lo, hi, 241),
                       {}, {}, true, true, render::Marker::none, render::kBlack};
      // The fitted form as the data: smoothed with the profiles' width, above their baseline.
      const double w = results.analysis.profile_width;
      const double base = std::isfinite(shown.depth->features.baseline) ? shown.depth->features.baseline : 0.0;
      for (double xi : s.x)
        s.y.push_back(analysis::convection_wave_stress(xi, h, f.amplitude, f.c_prime, f.omega, w) * h * h / F + base);
      a.series.push_back(std::move(s));
    }
    a.title = where + ": central cuts";
    a.x_label = "x / d";
    a.y_label = "σ h#u2#d / F";
    a.y_range = range_with_legend_room(a.series, a.series.size());
    a.text = png_text(results, "cw", params + " fit=" + shown.config->name);
    const auto path_a = out_dir / (token + "_profiles.png");
    render::write_line_plot(path_a, a);
    out.push_back(path_a);

    // (b) c' and omega against the configuration (M), per-depth fits with their errors, and
    // the fits shared over depths where the results have them.
    render::LinePlot b;
    render::Series cp{"c′ (" + depth_label(k.depth) + ")", {}, {}, {}, true, false, render::Marker::circle, series_colour(0)};
    render::Series om{"ω (" + depth_label(k.depth) + ")", {}, {}, {}, true, false, render::Marker::square, series_colour(1)};
    render::Series cpg{"c′ (all depths)", {}, {}, {}, true, true, render::Marker::cross, series_colour(0)};
    render::Series omg{"ω (all depths)", {}, {}, {}, true, true, render::Marker::cross, series_colour(1)};
    for (const Entry* e : fitted) {
      const analysis::CwFit& f = *e->depth->cw;
      const double m = static_cast<double>(e->config->removed);
      cp.x.push_back(m);
      cp.y.push_back(f.c_prime);
      cp.y_error.push_back(f.c_prime_error);
      om.x.push_back(m);
      om.y.push_back(f.omega);
      om.y_error.push_back(f.omega_error);
      const auto& g = e->response->cw_global;
      if (g && e->response->cw_global_well_determined) {
        cpg.x.push_back(m);
        cpg.y.push_back(g->c_prime);
        omg.x.push_back(m);
        omg.y.push_back(g->omega);
      }
    }
    b.series = {cp, om};
    if (!cpg.x.empty()) {
      b.series.push_back(cpg);
      b.series.push_back(omg);
    }
    const double m_lo = cp.x.front(), m_hi = cp.x.back();
    const double pad = m_hi > m_lo ? 0.08 * (m_hi - m_lo) : 500.0;
    b.x_range = std::pair{m_lo - pad, m_hi + pad};
    auto y = range_with_legend_room(b.series, b.series.size());
    y.first = 0.0;
    b.y_range = y;
    b.title = where + ": CW parameters";
    b.x_label = "sites removed M";
    b.y_label = "c′, ω";
    b.text = png_text(results, "cw", params);
    const auto path_b = out_dir / (token + "_parameters.png");
    render::write_line_plot(path_b, b);
    out.push_back(path_b);
  }
  if (out.empty()) throw NothingToDraw("figure 'cw': the results hold no well-determined convection-wave fit");
  return out;
}

}  // namespace gp::figures::detail
