// Figs. 3 and 7: rescaled central cuts sigma h^2 / F, and their comparison with Boussinesq.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "analysis/boussinesq.hpp"
#include "figures/figure_common.hpp"

namespace gp::figures::detail {
namespace {

constexpr const char* kRescaled = "σ h#u2#d / F";

std::vector<double> dense(double lo, double hi, int n = 241) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = lo + (hi - lo) * i / (n - 1);
  return x;
}

bool finite_cut(const DepthSummary& d) {
  for (std::size_t i = 0; i < d.cut.x.size() && i < d.cut.value.size(); ++i)
    if (std::isfinite(d.cut.x[i]) && std::isfinite(d.cut.value[i])) return true;
  return false;
}

}  // namespace

Paths profiles_figure(const EnsembleResults& results, const std::filesystem::path& out_dir) {
  Paths out;
  for (const ConfigSummary& c : results.configs) {
    std::vector<std::string> methods;
    for (const ResponseSummary& r : c.responses)
      if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
    for (const std::string& method : methods) {
      // Colour by depth (in order of first appearance), marker by delta_d.
      std::vector<double> depths, deltas;
      for (const ResponseSummary& r : c.responses) {
        if (r.method != method) continue;
        if (std::find(deltas.begin(), deltas.end(), r.delta_d) == deltas.end()) deltas.push_back(r.delta_d);
        for (const DepthSummary& d : r.depths) {
          bool seen = false;
          for (double h : depths) seen |= std::abs(h - d.depth) < 1e-9;
          if (!seen) depths.push_back(d.depth);
        }
      }
      render::LinePlot plot;
      std::string params = "config=" + c.name + " method=" + method + " delta_d=";
      for (std::size_t i = 0; i < deltas.size(); ++i) append_item(params, number_token(deltas[i]), ",");
      for (std::size_t id = 0; id < deltas.size(); ++id)
        for (const ResponseSummary& r : c.responses) {
          if (r.method != method || r.delta_d != deltas[id]) continue;
          for (const DepthSummary& d : r.depths) {
            if (!finite_cut(d)) continue;
            std::size_t ih = 0;
            while (std::abs(depths[ih] - d.depth) >= 1e-9) ++ih;
            std::string label = depth_label(d.depth);
            if (deltas.size() > 1) label += ", δd = " + delta_label(r.delta_d);
            // Open-looking crosses over filled markers keep collapsed curves visible.
            static const render::Marker by_delta[] = {render::Marker::circle, render::Marker::cross,
                                                      render::Marker::triangle, render::Marker::square};
            render::Series s = profile_series(d.cut, label, series_colour(ih), by_delta[id % 4]);
            plot.series.push_back(std::move(s));
          }
        }
      if (plot.series.empty()) continue;
      plot.title = c.name + ", " + method + " response: rescaled central cuts" +
                   (deltas.size() == 1 ? ", δd = " + delta_label(deltas.front()) : std::string());
      plot.x_label = "x / d";
      plot.y_label = kRescaled;
      plot.y_range = range_with_legend_room(plot.series, plot.series.size());
      plot.text = png_text(results, "profiles", params);
      const auto path = out_dir / ("profiles_" + c.name + "_" + method + ".png");
      render::write_line_plot(path, plot);
      out.push_back(path);
    }
  }
  if (out.empty()) throw NothingToDraw("figure 'profiles': the results hold no central cut");
  return out;
}

Paths boussinesq_figure(const EnsembleResults& results, const std::filesystem::path& out_dir) {
  Paths out;
  for (const ConfigSummary& c : results.configs)
    for (const ResponseSummary& r : c.responses) {
      if (!(r.force > 0)) continue;
      render::LinePlot plot;
      std::string params = "config=" + c.name + " method=" + r.method + " delta_d=" + number_token(r.delta_d) +
                           " F=" + number_token(r.force) + " depths=";
      std::size_t entries = 0;
      for (std::size_t k = 0; k < r.depths.size(); ++k) {
        const DepthSummary& d = r.depths[k];
        if (!finite_cut(d) || !(d.depth > 0)) continue;
        std::string label = depth_label(d.depth);
        if (!std::isfinite(d.boussinesq.amplitude)) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, " (A/F = %.2f, R#u2#d = %.2f)", d.boussinesq.amplitude, d.boussinesq.r_squared);
        label += buf;
        render::Series data = profile_series(d.cut, label, series_colour(k), series_marker(k));
        data.line = false;
        // Boussinesq rescaled the same way, with its fitted amplitude A, above the baseline it
        // was fitted above: (A / F) (3 / 2 pi) h^5 / (h^2 + x^2)^(5/2) + b.
        const double lo = data.x.front(), hi = data.x.back();
        const double base = std::isfinite(d.features.baseline) ? d.features.baseline : 0.0;
        analysis::Profile model = analysis::boussinesq_profile(dense(lo, hi), d.depth, r.force);
        for (double& v : model.value) v = v * d.boussinesq.amplitude * d.depth * d.depth / r.force + base;
        render::Series curve{entries == 0 ? "Boussinesq (dashed)" : "", model.x, model.value, {}, true, true,
                             render::Marker::none, series_colour(k)};
        plot.series.push_back(std::move(data));
        plot.series.push_back(std::move(curve));
        entries += entries == 0 ? 2 : 1;
        append_item(params, number_token(d.depth), ",");
      }
      if (plot.series.empty()) continue;
      plot.title = response_title(c, r) + ": against Boussinesq";
      plot.x_label = "x / d";
      plot.y_label = kRescaled;
      plot.y_range = range_with_legend_room(plot.series, entries);
      plot.text = png_text(results, "boussinesq", params);
      const auto path = out_dir / ("boussinesq_" + response_token(c, r) + ".png");
      render::write_line_plot(path, plot);
      out.push_back(path);
    }
  if (out.empty()) throw NothingToDraw("figure 'boussinesq': the results hold no central cut");
  return out;
}

}  // namespace gp::figures::detail
