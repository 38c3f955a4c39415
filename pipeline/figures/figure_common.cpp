#include "figures/figure_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "greenpack/version.hpp"

namespace gp::figures::detail {
namespace {

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string superscript(int n) {
  static const char* digits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = n < 0 ? "⁻" : "";
  const std::string s = std::to_string(std::abs(n));
  for (char c : s) out += digits[c - '0'];
  return out;
}

bool same(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)); }

}  // namespace

const ConfigSummary* find_config(const EnsembleResults& r, const std::string& name) {
  for (const ConfigSummary& c : r.configs)
    if (c.name == name) return &c;
  return nullptr;
}

const ResponseSummary* find_response(const ConfigSummary& c, double delta_d) {
  const ResponseSummary* linear = nullptr;
  for (const ResponseSummary& r : c.responses) {
    if (!same(r.delta_d, delta_d, 1e-9)) continue;
    if (r.method == "nonlinear") return &r;
    if (r.method == "linear") linear = &r;
  }
  return linear;
}

const DepthSummary* find_depth(const ResponseSummary& r, double h) {
  for (const DepthSummary& d : r.depths)
    if (std::abs(d.depth - h) < 1e-6) return &d;
  return nullptr;
}

bool has_cut(const DepthSummary& d) {
  for (std::size_t i = 0; i < d.cut.x.size() && i < d.cut.value.size(); ++i)
    if (std::isfinite(d.cut.x[i]) && std::isfinite(d.cut.value[i])) return true;
  return false;
}

std::vector<ResponseKey> response_keys(const EnsembleResults& results) {
  std::vector<ResponseKey> keys;
  for (const ConfigSummary& c : results.configs)
    for (const ResponseSummary& r : c.responses)
      for (const DepthSummary& d : r.depths) {
        bool seen = false;
        for (const ResponseKey& k : keys)
          seen |= k.method == r.method && k.delta_d == r.delta_d && std::abs(k.depth - d.depth) < 1e-9;
        if (!seen) keys.push_back({r.method, r.delta_d, d.depth});
      }
  return keys;
}

std::string depth_label(double h) {
  const double m = h / std::numbers::sqrt2;
  const double rounded = std::round(m);
  if (rounded >= 1 && std::abs(m - rounded) < 1e-6 * std::max(1.0, m))
    return "h = " + (rounded == 1 ? std::string() : format("%.0f", rounded)) + "√2 d";
  return "h = " + format("%.3g", h) + " d";
}

std::string delta_label(double delta_d) {
  if (!(delta_d > 0) || !std::isfinite(delta_d)) return format("%g", delta_d);
  int e = static_cast<int>(std::floor(std::log10(delta_d)));
  double mant = delta_d / std::pow(10.0, e);
  if (mant >= 9.9995) {
    mant /= 10;
    ++e;
  }
  const std::string power = "10" + superscript(e);
  if (std::abs(mant - 1.0) < 5e-4) return power;
  return format("%.3g", mant) + "×" + power;
}

std::string number_token(double v) { return format("%.4g", v); }

std::string response_title(const ConfigSummary& c, const ResponseSummary& r) {
  return c.name + ", " + r.method + ", δd = " + delta_label(r.delta_d);
}

std::string response_token(const ConfigSummary& c, const ResponseSummary& r) {
  return c.name + "_" + r.method + "_dd" + number_token(r.delta_d);
}

void append_item(std::string& list, const std::string& item, const char* separator) {
  if (!list.empty() && list.back() != '=') list += separator;
  list += item;
}

render::PngText metadata(const EnsembleResults& results, const std::string& figure, const std::string& extra) {
  std::string params = "cells=" + std::to_string(results.cells) + " phi=" + format("%g", results.phi) +
                       " k=" + format("%g", results.k);
  if (!extra.empty()) params += "; " + extra;
  return {{"Software", std::string("greenpack ") + version_string},
          {"workflow", results.workflow_name},
          {"figure", figure},
          {"parameters", params}};
}

Paths write_job(const FigureInput& in, const FigureJob& job, const std::filesystem::path& out_dir) {
  const BuiltPage page = job.build();
  render::PageOutput out;
  out.stem = out_dir / job.stem;
  out.formats = in.options.formats;
  out.png_dpi = in.options.png_dpi;
  out.text = metadata(in.results, job.family, page.parameters);
  Paths paths = job.extra ? job.extra(out_dir) : Paths{};
  const Paths drawn = render::write_page(out, page.size, page.draw);
  paths.insert(paths.end(), drawn.begin(), drawn.end());
  return paths;
}

render::Rgb series_colour(std::size_t i) {
  // Okabe & Ito (2008): black, blue, vermillion, bluish green, reddish purple, orange, sky blue,
  // yellow (last: the weakest on white).
  static const render::Rgb palette[kMaxSeries] = {{0, 0, 0},       {0, 114, 178}, {213, 94, 0},  {0, 158, 115},
                                                  {204, 121, 167}, {230, 159, 0}, {86, 180, 233}, {240, 228, 66}};
  return palette[i % kMaxSeries];
}

render::Marker series_marker(std::size_t i) {
  static const render::Marker markers[kMaxSeries] = {
      render::Marker::circle,        render::Marker::square, render::Marker::diamond, render::Marker::triangle_up,
      render::Marker::triangle_down, render::Marker::circle, render::Marker::square,  render::Marker::diamond};
  return markers[i % kMaxSeries];
}

bool series_open(std::size_t i) { return i % kMaxSeries >= 5; }

render::Series profile_series(const analysis::Profile& p, std::string label, render::SeriesStyle style) {
  render::Series s;
  s.label = std::move(label);
  s.style = style;
  const bool errors = p.error.size() == p.x.size();
  for (std::size_t i = 0; i < p.x.size() && i < p.value.size(); ++i) {
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.value[i])) continue;
    s.x.push_back(p.x[i]);
    s.y.push_back(p.value[i]);
    if (errors) s.y_error.push_back(std::isfinite(p.error[i]) ? p.error[i] : 0.0);
  }
  return s;
}

BuiltPage plot_page(std::vector<render::LinePlot> plots, std::vector<double> heights_mm, std::string parameters) {
  BuiltPage page;
  page.parameters = std::move(parameters);
  double y = 0;
  for (std::size_t k = 0; k < plots.size(); ++k) {
    render::LinePlotLayout L = render::layout_line_plot(plots[k], {0, y, kColumnMm, heights_mm[k]});
    // A legend below the axes gets room of its own, so the axes keep their height.
    if (!L.legend.empty() && !L.legend_inside) {
      heights_mm[k] += L.legend_box.h + 1.0;
      L = render::layout_line_plot(plots[k], {0, y, kColumnMm, heights_mm[k]});
    }
    page.plot_layouts.push_back(std::move(L));
    y += heights_mm[k];
  }
  page.size = {kColumnMm, y};
  page.plots = std::move(plots);
  const auto shared = std::make_shared<std::pair<std::vector<render::LinePlot>, std::vector<render::LinePlotLayout>>>(
      page.plots, page.plot_layouts);
  page.draw = [shared](render::Page& p) {
    for (std::size_t k = 0; k < shared->first.size(); ++k) render::draw_line_plot(p, shared->first[k], shared->second[k]);
  };
  return page;
}

BuiltPage map_page(render::MapFigure figure, std::string parameters) {
  BuiltPage page;
  page.parameters = std::move(parameters);
  const render::MapFigureLayout layout = render::layout_map_figure(figure, kColumnMm);
  page.size = {kColumnMm, layout.page_height_mm};
  page.map = figure;
  page.map_layout = layout;
  const auto shared = std::make_shared<std::pair<render::MapFigure, render::MapFigureLayout>>(std::move(figure), layout);
  page.draw = [shared](render::Page& p) { render::draw_map_figure(p, shared->first, shared->second); };
  return page;
}

}  // namespace gp::figures::detail
