// Figs. 4 and 5 and the peaks and cw families: the double-peak features against depth with
// their fitted laws, and the convection-wave fits across configurations.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "analysis/convection_wave.hpp"
#include "figures/figure_common.hpp"
#include "figures/figure_feature_errors.hpp"

namespace gp::figures::detail {
namespace {

constexpr double kSqrt2 = std::numbers::sqrt2;

std::string fmt(const char* f, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// ---- Fig. 4 --------------------------------------------------------------------------------

bool has_double_peak(const ResponseSummary& r) {
  for (const DepthSummary& d : r.depths)
    if (d.features.shape == "double" && std::isfinite(d.features.width)) return true;
  return false;
}

render::LinePlot peaks_plot(const FigureInput& in, const ConfigSummary& c, const ResponseSummary& r, std::string title) {
  const FeatureErrors& errors = in.feature_errors.get(c, r);
  const render::Rgb wc = series_colour(1), sc = series_colour(2);
  render::Series w{"W", {}, {}, {}, {wc, render::Marker::circle, false, render::LineStyle::none}};
  render::Series s{"Δr#dpeak#u", {}, {}, {}, {sc, render::Marker::circle, true, render::LineStyle::none}};
  double h_max = 0;
  for (std::size_t k = 0; k < r.depths.size(); ++k) {
    const DepthSummary& d = r.depths[k];
    if (d.features.shape != "double") continue;
    h_max = std::max(h_max, d.depth);
    if (std::isfinite(d.features.width)) {
      w.x.push_back(d.depth);
      w.y.push_back(d.features.width);
      w.y_error.push_back(std::isfinite(errors.width[k]) ? errors.width[k] : 0.0);
    }
    if (std::isfinite(d.features.delta_r_peak)) {
      s.x.push_back(d.depth);
      s.y.push_back(d.features.delta_r_peak);
      s.y_error.push_back(std::isfinite(errors.separation[k]) ? errors.separation[k] : 0.0);
    }
  }
  render::LinePlot plot;
  plot.title = std::move(title);
  plot.x = {"h", "d"};
  plot.y = {"W, Δr#dpeak#u", "d"};
  plot.x_range = std::pair{0.0, 1.1 * h_max};
  plot.y_from_zero = true;
  if (!w.x.empty()) plot.series.push_back(w);
  if (!s.x.empty()) plot.series.push_back(s);
  const std::vector<double> hs = [&] {
    std::vector<double> v;
    for (int i = 1; i <= 60; ++i) v.push_back(1.1 * h_max * i / 60);
    return v;
  }();
  const auto add_fits = [&](const std::string& name, const std::optional<analysis::LineFit>& line,
                            const std::optional<analysis::PowerLawFit>& power, render::Rgb colour) {
    if (line) {
      render::Series f{name + " = a + b h, b = " + fmt("%.3g ± %.2g", line->slope, line->slope_error), hs, {}, {},
                       {colour, render::Marker::none, false, render::LineStyle::dashed}, false};
      for (double h : hs) f.y.push_back(line->intercept + line->slope * h);
      plot.series.push_back(std::move(f));
    }
    if (power) {
      render::Series f{name + " = A h#up#d, p = " + fmt("%.3g ± %.2g", power->exponent, power->exponent_error), hs, {}, {},
                       {colour, render::Marker::none, false, render::LineStyle::dotted, 1.2}, false};
      for (double h : hs) f.y.push_back(power->prefactor * std::pow(h, power->exponent));
      plot.series.push_back(std::move(f));
    }
  };
  add_fits("W", r.width_line, r.width_power, wc);
  add_fits("Δr", r.separation_line, r.separation_power, sc);
  return plot;
}

std::string response_text(const ConfigSummary& c, const ResponseSummary& r) {
  return "config=" + c.name + " method=" + r.method + " delta_d=" + number_token(r.delta_d) +
         " realisations=" + std::to_string(r.realisations) +
         " error_bars=standard error over the realisations whose cut is double-peaked";
}

// ---- Fig. 5 --------------------------------------------------------------------------------

struct Entry {
  const ConfigSummary* config;
  const ResponseSummary* response;
  const DepthSummary* depth;
  bool fitted() const { return depth->cw && analysis::well_determined(*depth->cw); }
};

// (a): the cuts of the entries, with the CW fit of `fit` drawn as (+) at the data's x.
render::LinePlot cw_profiles_plot(const std::vector<Entry>& entries, const Entry* fit, std::string title) {
  render::LinePlot plot;
  plot.title = std::move(title);
  plot.x = {"x", "d"};
  plot.y = {"σ h² / F", "", true};
  // One marker per 2 d on each curve (a cut holds a sample every ~0.05 d), the configurations'
  // markers staggered along x so that they do not stack where the curves meet.
  constexpr double kMarkerStep = 2.0;  // d
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const bool is_fit = fit && entries[i].config == fit->config;
    render::Series s = profile_series(entries[i].depth->cut, entries[i].config->name,
                                      {series_colour(i), series_marker(i), series_open(i), render::LineStyle::solid,
                                       is_fit ? 1.8 : 0.8});
    s.y_error.clear();  // seven overlapping bands would hide the curves; the fits carry the errors
    s.marker_step = kMarkerStep;
    s.marker_phase = kMarkerStep * static_cast<double>(i) / static_cast<double>(entries.size());
    if (!s.x.empty()) plot.series.push_back(std::move(s));
  }
  if (fit) {
    const analysis::CwFit& f = *fit->depth->cw;
    const double h = fit->depth->depth, F = fit->response->force;
    render::Series s = profile_series(fit->depth->cut, fit->config->name + ": CW fit, c′ = " +
                                                           fmt("%.2f, ω = %.2f", f.c_prime, f.omega),
                                      {render::kBlack, render::Marker::plus, false, render::LineStyle::none});
    s.y_error.clear();
    s.data = false;
    s.marker_step = 0.5;  // d: the (+) trace the fitted curve
    // With per-depth amplitudes the fit's own amplitude is NaN: this depth's is the one drawn.
    double a = f.amplitude;
    if (!std::isfinite(a) && f.depth_amplitudes.size() == 1) a = f.depth_amplitudes.front();
    if (!std::isfinite(a)) a = F;
    for (std::size_t k = 0; k < s.x.size(); ++k)
      s.y[k] = analysis::convection_wave_stress(s.x[k], h, a, f.c_prime, f.omega) * h * h / F;
    plot.series.push_back(std::move(s));
  }
  return plot;
}

// (b): c' and omega of the fitted entries against the configuration, with standard errors.
render::LinePlot cw_parameters_plot(const std::vector<Entry>& entries, std::string title) {
  render::LinePlot plot;
  plot.title = std::move(title);
  const bool named = entries.size() <= kMaxSeries;
  if (named) {
    plot.x = {"configuration", "", true};
    for (const Entry& e : entries) plot.x_categories.push_back(e.config->name);
  } else {
    plot.x = {"sites removed M", "", true};
  }
  plot.y = {"c′, ω", "", true};
  plot.y_from_zero = true;
  const auto position = [&](std::size_t i) { return named ? static_cast<double>(i) : static_cast<double>(entries[i].config->removed); };
  render::Series cp{"c′ (±1 s.e.)", {}, {}, {}, {series_colour(1), render::Marker::circle, false, render::LineStyle::solid, 0.6}};
  render::Series om{"ω (±1 s.e.)", {}, {}, {}, {series_colour(2), render::Marker::square, false, render::LineStyle::solid, 0.6}};
  render::Series cpg{"c′, double-peaked depths", {}, {}, {}, {series_colour(1), render::Marker::circle, true, render::LineStyle::none}};
  render::Series omg{"ω, double-peaked depths", {}, {}, {}, {series_colour(2), render::Marker::square, true, render::LineStyle::none}};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    if (e.fitted()) {
      const analysis::CwFit& f = *e.depth->cw;
      cp.x.push_back(position(i));
      cp.y.push_back(f.c_prime);
      cp.y_error.push_back(f.c_prime_error);
      om.x.push_back(position(i));
      om.y.push_back(f.omega);
      om.y_error.push_back(f.omega_error);
    }
    const auto& g = e.response->cw_global;
    if (g && analysis::well_determined(*g)) {
      cpg.x.push_back(position(i));
      cpg.y.push_back(g->c_prime);
      omg.x.push_back(position(i));
      omg.y.push_back(g->omega);
    }
  }
  for (render::Series* s : {&cp, &om, &cpg, &omg})
    if (!s->x.empty()) plot.series.push_back(*s);
  return plot;
}

// The entries of (method, delta_d, depth) over the configurations in order of M.
std::vector<Entry> entries_at(const std::vector<const ConfigSummary*>& configs, const ResponseKey& k) {
  std::vector<Entry> out;
  for (const ConfigSummary* c : configs)
    for (const ResponseSummary& r : c->responses)
      if (r.method == k.method && r.delta_d == k.delta_d)
        if (const DepthSummary* d = find_depth(r, k.depth); d && has_cut(*d)) out.push_back({c, &r, d});
  return out;
}

// The fit shown over a set of entries: `preferred` if it is among them and fitted, else the
// middle fitted one.
const Entry* fit_of(const std::vector<Entry>& entries, const std::string& preferred) {
  std::vector<const Entry*> fitted;
  for (const Entry& e : entries)
    if (e.fitted()) {
      if (e.config->name == preferred) return &e;
      fitted.push_back(&e);
    }
  return fitted.empty() ? nullptr : fitted[fitted.size() / 2];
}

}  // namespace

Jobs plan_fig4(const FigureInput& in) {
  const ConfigSummary* c = find_config(in.results, "C2");
  const ResponseSummary* r = c ? find_response(*c, 1e-4) : nullptr;
  if (!r || !has_double_peak(*r))
    throw NothingToDraw("figure 'fig4': C2 at delta_d = 1e-4 has no double-peaked depth");
  return {{"fig4", "fig4", [&in, c, r] { return plot_page({peaks_plot(in, *c, *r, "")}, {66}, response_text(*c, *r)); },
           {}}};
}

Jobs plan_fig5(const FigureInput& in) {
  std::vector<const ConfigSummary*> configs;
  for (const char* name : {"C2", "C3", "C4", "C5", "C6", "C7", "C8"})
    if (const ConfigSummary* c = find_config(in.results, name)) configs.push_back(c);
  std::string method;
  for (const ConfigSummary* c : configs)
    if (const ResponseSummary* r = find_response(*c, 1e-2)) {
      method = r->method;
      break;
    }
  const ResponseKey key{method, 1e-2, 3 * kSqrt2};
  std::vector<Entry> entries;
  for (const ConfigSummary* c : configs)
    if (const ResponseSummary* r = find_response(*c, 1e-2); r && r->method == method)
      if (const DepthSummary* d = find_depth(*r, key.depth); d && has_cut(*d)) entries.push_back({c, r, d});
  if (entries.empty()) throw NothingToDraw("figure 'fig5': none of C2-C8 has a cut at h = 3√2, delta_d = 0.01");
  return {{"fig5", "fig5", [entries] {
             std::vector<render::LinePlot> plots = {cw_profiles_plot(entries, fit_of(entries, "C6"), "(a)"),
                                                    cw_parameters_plot(entries, "(b)")};
             std::vector<double> heights = {64, 52};
             if (plots[1].series.empty()) {  // no fit anywhere: (a) alone
               plots.pop_back();
               heights.pop_back();
             }
             std::string names;
             for (const Entry& e : entries) append_item(names, e.config->name, ",");
             return plot_page(std::move(plots), heights,
                              "configs=" + names + " method=" + entries.front().response->method +
                                  " delta_d=0.01 h=" + number_token(entries.front().depth->depth));
           }, {}}};
}

Jobs plan_peaks(const FigureInput& in) {
  Jobs jobs;
  for (const ConfigSummary& c : in.results.configs)
    for (const ResponseSummary& r : c.responses) {
      if (!has_double_peak(r)) continue;
      const std::string stem = "peaks_" + response_token(c, r);
      jobs.push_back({"peaks", stem, [&in, &c, &r] {
                        return plot_page({peaks_plot(in, c, r, response_title(c, r))}, {70}, response_text(c, r));
                      }, {}});
    }
  if (jobs.empty()) throw NothingToDraw("figure 'peaks': no depth of the results has a double-peaked cut");
  return jobs;
}

Jobs plan_cw(const FigureInput& in) {
  std::vector<const ConfigSummary*> configs;
  for (const ConfigSummary& c : in.results.configs) configs.push_back(&c);
  std::stable_sort(configs.begin(), configs.end(), [](auto* a, auto* b) { return a->removed < b->removed; });
  Jobs jobs;
  for (const ResponseKey& k : response_keys(in.results)) {
    const std::vector<Entry> entries = entries_at(configs, k);
    if (std::none_of(entries.begin(), entries.end(), [](const Entry& e) { return e.fitted(); })) continue;
    const std::string stem = "cw_" + k.method + "_dd" + number_token(k.delta_d) + "_h" + number_token(k.depth);
    const std::string where = k.method + ", δd = " + delta_label(k.delta_d) + ", " + depth_label(k.depth);
    jobs.push_back({"cw", stem, [entries, where] {
                      std::vector<render::LinePlot> plots;
                      std::vector<double> heights;
                      // At most seven configurations (and the fit) per panel of cuts.
                      for (std::size_t a = 0; a < entries.size(); a += kMaxSeries - 1) {
                        const std::vector<Entry> part(entries.begin() + a,
                                                      entries.begin() + std::min(entries.size(), a + kMaxSeries - 1));
                        plots.push_back(cw_profiles_plot(part, fit_of(part, "C6"), where + ": cuts"));
                        heights.push_back(64);
                      }
                      plots.push_back(cw_parameters_plot(entries, where + ": CW parameters"));
                      heights.push_back(52);
                      std::string names;
                      for (const Entry& e : entries) append_item(names, e.config->name, ",");
                      return plot_page(std::move(plots), heights, "configs=" + names);
                    }, {}});
  }
  if (jobs.empty()) throw NothingToDraw("figure 'cw': the results hold no well-determined convection-wave fit");
  return jobs;
}

}  // namespace gp::figures::detail
