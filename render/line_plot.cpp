#include "render/line_plot.hpp"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "render/render_error.hpp"
#include "render/text_metrics.hpp"

namespace gp::render {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGap = 1.0;         // mm between tick labels and axis titles
constexpr double kInset = 1.2;       // mm between the axes and an inside legend
constexpr double kSampleMm = 5.0;    // legend sample (line) length
constexpr double kLegendPad = 0.8;   // mm inside the legend box
constexpr double kMaxHeadroom = 1.0 / 3.0;  // largest extension of the y range for a legend

void validate(const LinePlot& plot) {
  if (plot.series.empty()) throw RenderError("line plot '" + plot.title + "': no series");
  (void)plot.x.text();
  (void)plot.y.text();
  for (const Series& s : plot.series) {
    if (s.x.empty() || s.x.size() != s.y.size() || (!s.y_error.empty() && s.y_error.size() != s.y.size()))
      throw RenderError("line plot '" + plot.title + "': series \"" + s.label +
                        "\" needs x, y (and y_error) of one non-zero length");
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (!s.y_error.empty() && !std::isfinite(s.y_error[i])))
        throw RenderError("line plot '" + plot.title + "': series \"" + s.label + "\" has a non-finite value");
    if (!(s.marker_step >= 0 && std::isfinite(s.marker_step) && std::isfinite(s.marker_phase)))
      throw RenderError("line plot '" + plot.title + "': series \"" + s.label +
                        "\" needs a finite marker_step >= 0 and a finite marker_phase");
  }
  for (const auto& r : {plot.x_range, plot.y_range})
    if (r && !(std::isfinite(r->first) && std::isfinite(r->second) && r->first < r->second))
      throw RenderError("line plot '" + plot.title + "': a fixed axis range must have min < max");
}

struct Extent {
  double lo = kInf, hi = -kInf;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void add(const Extent& e) {
    lo = std::min(lo, e.lo);
    hi = std::max(hi, e.hi);
  }
  bool empty() const { return !(lo <= hi); }
  double span() const { return hi - lo; }
};

// Every point's y, and the error bars where they are drawn.
Extent y_extent(const Series& s) {
  Extent e;
  for (double y : s.y) e.add(y);
  if (!s.y_error.empty())
    for (std::size_t i : marker_points(s)) {
      e.add(s.y[i] - std::abs(s.y_error[i]));
      e.add(s.y[i] + std::abs(s.y_error[i]));
    }
  return e;
}

// " (off scale, up to 12.3)": where a series left off scale goes beyond the axes' window.
std::string off_scale_note(const Extent& e, std::pair<double, double> window, bool log_axis) {
  const auto value = [&](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", log_axis ? std::pow(10.0, v) : v);
    return std::string(buf);
  };
  const bool above = e.hi > window.second, below = e.lo < window.first;
  if (above && below) return " (off scale, " + value(e.lo) + " to " + value(e.hi) + ")";
  if (above) return " (off scale, up to " + value(e.hi) + ")";
  if (below) return " (off scale, down to " + value(e.lo) + ")";
  return " (off scale)";
}

std::pair<double, double> padded(Extent e) {
  if (e.empty()) return {0.0, 1.0};
  if (!(e.span() > 0)) {
    const double half = std::max(std::abs(e.lo), 1.0) * 0.5;
    return {e.lo - half, e.hi + half};
  }
  return {e.lo - 0.05 * e.span(), e.hi + 0.05 * e.span()};
}

bool is_data(const Series& s, const LinePlot& plot) {
  // With no data series at all, the model curves set the ranges.
  for (const Series& t : plot.series)
    if (t.data) return s.data;
  return true;
}

// Liang-Barsky: does the segment (a, b) meet the closed rectangle?
bool segment_meets(double ax, double ay, double bx, double by, double x0, double y0, double x1, double y1) {
  double t0 = 0, t1 = 1;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - x0, x1 - ax, ay - y0, y1 - ay};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}

// Does anything drawn for the plot land in the page rectangle r (mm) of the frame?
bool covers_data(const LinePlot& plot, const Frame& f, const RectMm& r, double marker_mm) {
  const double x0 = f.x0 + (r.x - f.box.x) * f.x_per_mm();
  const double x1 = f.x0 + (r.right() - f.box.x) * f.x_per_mm();
  const double y0 = f.y0 + (f.box.bottom() - r.bottom()) * f.y_per_mm();
  const double y1 = f.y0 + (f.box.bottom() - r.y) * f.y_per_mm();
  const double mx = 0.5 * marker_mm * f.x_per_mm(), my = 0.5 * marker_mm * f.y_per_mm();
  for (const Series& s : plot.series) {
    const double grow = s.style.marker == Marker::none ? 0.0 : 1.0;
    for (std::size_t i : marker_points(s)) {
      const double e = s.y_error.empty() ? 0.0 : std::abs(s.y_error[i]);
      if (segment_meets(s.x[i], s.y[i] - e, s.x[i], s.y[i] + e, x0 - grow * mx, y0 - grow * my, x1 + grow * mx,
                        y1 + grow * my))
        return true;
    }
    if (s.style.line != LineStyle::none)
      for (std::size_t i = 0; i + 1 < s.x.size(); ++i)
        if (segment_meets(s.x[i], s.y[i], s.x[i + 1], s.y[i + 1], x0, y0, x1, y1)) return true;
  }
  return false;
}

struct LegendSize {
  double w = 0, h = 0, row = 0;
  int columns = 1, rows = 0;
  std::vector<double> column_w;  // entries fill the columns top to bottom, then left to right
};

LegendSize legend_size(const std::vector<LegendEntry>& entries, const PlotFonts& fonts, int columns) {
  LegendSize s;
  if (entries.empty()) return s;
  s.columns = columns;
  s.rows = static_cast<int>((entries.size() + columns - 1) / columns);
  s.row = 1.45 * text_height_mm(fonts.legend_pt);
  s.column_w.assign(static_cast<std::size_t>(columns), 0.0);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    // 8 % on the measured width: pango's kerning and hinting differ from cairo's toy text.
    const double w = kSampleMm + 1.2 + 1.08 * text_width_mm(entries[k].label, fonts.legend_pt);
    double& c = s.column_w[k / static_cast<std::size_t>(s.rows)];
    c = std::max(c, w);
  }
  s.w = 2 * kLegendPad + (columns - 1) * 2.0;
  for (double c : s.column_w) s.w += c;
  s.h = 2 * kLegendPad + s.rows * s.row;
  return s;
}

// Ticks at the decades inside [lo, hi] (log10 units), labelled 10^k; every second or fifth
// decade on long ranges.
Ticks decade_ticks(double lo, double hi) {
  Ticks t;
  const double span = hi - lo;
  t.step = span > 16 ? 5 : span > 8 ? 2 : 1;
  for (double k = std::ceil(lo / t.step - 1e-9) * t.step; k <= hi + 1e-9; k += t.step) {
    t.values.push_back(k);
    const int e = static_cast<int>(std::lround(k));
    t.labels.push_back("10#u" + std::string(e < 0 ? "−" : "") + std::to_string(std::abs(e)) + "#d");
  }
  return t;
}

struct Attempt {
  LinePlotLayout layout;
  bool fits = false;
};

// The layout with a given y window and legend mode; `fits` when the panel holds it.
Attempt attempt(const LinePlot& plot, const RectMm& panel, const PlotFonts& fonts, std::pair<double, double> xw,
                std::pair<double, double> yw, const std::vector<LegendEntry>& entries, bool legend_below) {
  Attempt a;
  LinePlotLayout& L = a.layout;
  L.fonts = fonts;
  L.legend = entries;
  const double tick_h = text_height_mm(fonts.tick_pt), label_h = text_height_mm(fonts.label_pt);
  const double top = plot.title.empty() ? 0.6 * tick_h + 0.5 : label_h + 1.5;
  const double x_label_extent = x_tick_label_offset_mm(fonts.tick_pt) + 0.5 * tick_h;
  double bottom = x_label_extent + kGap + label_h + 0.5;
  LegendSize below;
  if (legend_below && !entries.empty()) {
    // As many columns (at most 3) as fit the panel's width: the fewest rows.
    for (int columns = 3; columns >= 1; --columns) {
      below = legend_size(entries, fonts, columns);
      if (below.w <= panel.w || columns == 1) break;
    }
    bottom += kGap + below.h;
  }
  const double height = panel.h - top - bottom;
  if (height < 10.0) return a;
  L.y_ticks = plot.log_y ? decade_ticks(yw.first, yw.second) : choose_ticks(yw.first, yw.second, height, fonts.tick_pt, 5.0);
  double widest = 0;
  for (const std::string& l : L.y_ticks.labels) widest = std::max(widest, 1.08 * text_width_mm(l, fonts.tick_pt));
  const double left = y_tick_label_offset_mm(fonts.tick_pt) + widest + kGap + label_h;
  const double right = 2.5;
  const double width = panel.w - left - right;
  if (width < 15.0) return a;
  if (plot.log_x) {
    L.x_ticks = decade_ticks(xw.first, xw.second);
  } else if (plot.x_categories.empty()) {
    L.x_ticks = choose_ticks(xw.first, xw.second, width, fonts.tick_pt);
  } else {
    L.x_ticks.step = 1;
    for (std::size_t k = 0; k < plot.x_categories.size(); ++k) {
      L.x_ticks.values.push_back(static_cast<double>(k));
      L.x_ticks.labels.push_back(plot.x_categories[k]);
    }
  }
  L.frame.box = {panel.x + left, panel.y + top, width, height};
  L.frame.x0 = xw.first;
  L.frame.x1 = xw.second;
  L.frame.y0 = yw.first;
  L.frame.y1 = yw.second;
  L.x_title_below_mm = x_label_extent + kGap + 0.5 * label_h;
  L.y_title_left_mm = y_tick_label_offset_mm(fonts.tick_pt) + widest + kGap + 0.5 * label_h;
  L.title_above_mm = 0.5 * label_h + 0.8;
  if (legend_below && !entries.empty()) {
    L.legend_box = {panel.x + left + 0.5 * (width - below.w), L.frame.box.bottom() + L.x_title_below_mm + 0.5 * label_h + kGap,
                    below.w, below.h};
    L.legend_inside = false;
  }
  a.fits = true;
  return a;
}

// Inside positions in order of preference: the box of `size` at a corner or edge of the axes.
std::vector<RectMm> inside_positions(const Frame& f, const LegendSize& size) {
  const RectMm& b = f.box;
  const double left = b.x + kInset, right = b.right() - kInset - size.w, centre = b.x + 0.5 * (b.w - size.w);
  const double top = b.y + kInset, bottom = b.bottom() - kInset - size.h;
  return {{right, top, size.w, size.h}, {left, top, size.w, size.h},   {right, bottom, size.w, size.h},
          {left, bottom, size.w, size.h}, {centre, top, size.w, size.h}, {centre, bottom, size.w, size.h}};
}

bool place_inside(const LinePlot& plot, LinePlotLayout& L) {
  const LegendSize size = legend_size(L.legend, L.fonts, 1);
  if (size.w > L.frame.box.w - 2 * kInset || size.h > L.frame.box.h - 2 * kInset) return false;
  for (const RectMm& r : inside_positions(L.frame, size))
    if (!covers_data(plot, L.frame, r, L.fonts.marker_mm)) {
      L.legend_box = r;
      L.legend_inside = true;
      return true;
    }
  return false;
}

// The highest data value drawn under the page columns [x0_mm, x1_mm] of the frame.
double highest_under(const LinePlot& plot, const Frame& f, double x0_mm, double x1_mm) {
  const double margin = 0.5 * 1.4;
  const double xa = f.x0 + (x0_mm - margin - f.box.x) * f.x_per_mm();
  const double xb = f.x0 + (x1_mm + margin - f.box.x) * f.x_per_mm();
  double top = -kInf;
  for (const Series& s : plot.series) {
    for (std::size_t i : marker_points(s)) {
      const double e = s.y_error.empty() ? 0.0 : std::abs(s.y_error[i]);
      if (s.x[i] >= xa && s.x[i] <= xb) top = std::max(top, s.y[i] + e);
    }
    if (s.style.line != LineStyle::none)
      for (std::size_t i = 0; i + 1 < s.x.size(); ++i)
        if (std::max(s.x[i], s.x[i + 1]) >= xa && std::min(s.x[i], s.x[i + 1]) <= xb)
          top = std::max(top, std::max(s.y[i], s.y[i + 1]));
  }
  return std::min(top, f.y1);
}

}  // namespace

std::vector<std::size_t> marker_points(const Series& s) {
  std::vector<std::size_t> out;
  if (!(s.marker_step > 0)) {
    for (std::size_t i = 0; i < s.x.size(); ++i) out.push_back(i);
    return out;
  }
  // Per k whose x lies within the series' x range, the point nearest to it (the first of
  // equals); a target beyond the ends would put a second marker on the end point.
  const auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
  std::map<long long, std::pair<double, std::size_t>> nearest;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double u = (s.x[i] - s.marker_phase) / s.marker_step;
    const long long k = std::llround(u);
    const double target = s.marker_phase + static_cast<double>(k) * s.marker_step;
    if (target < *lo - 1e-9 * s.marker_step || target > *hi + 1e-9 * s.marker_step) continue;
    const double distance = std::abs(u - static_cast<double>(k));
    const auto [it, added] = nearest.try_emplace(k, distance, i);
    if (!added && distance < it->second.first) it->second = {distance, i};
  }
  for (const auto& [k, best] : nearest) out.push_back(best.second);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<LegendEntry> legend_entries(const LinePlot& plot) {
  if (!plot.legend.empty()) return plot.legend;
  std::vector<LegendEntry> out;
  for (const Series& s : plot.series)
    if (!s.label.empty()) out.push_back({s.label, s.style});
  return out;
}

LinePlot in_plotted_units(const LinePlot& plot) {
  if (!plot.log_x && !plot.log_y) return plot;
  LinePlot p = plot;
  const auto log10_of = [&](double v, const char* what) {
    if (!(v > 0)) throw RenderError("line plot '" + plot.title + "': " + what + " value " + std::to_string(v) +
                                    " is not positive on a log axis");
    return std::log10(v);
  };
  for (Series& s : p.series) {
    if (plot.log_y && !s.y_error.empty())
      throw RenderError("line plot '" + plot.title + "': error bars on a log y axis are not supported");
    if (plot.log_x)
      for (double& x : s.x) x = log10_of(x, "x");
    if (plot.log_y)
      for (double& y : s.y) y = log10_of(y, "y");
  }
  if (plot.log_x && p.x_range) p.x_range = std::pair{log10_of(p.x_range->first, "x range"), log10_of(p.x_range->second, "x range")};
  if (plot.log_y && p.y_range) p.y_range = std::pair{log10_of(p.y_range->first, "y range"), log10_of(p.y_range->second, "y range")};
  return p;
}

LinePlotLayout layout_line_plot(const LinePlot& original, const RectMm& panel, const PlotFonts& fonts) {
  validate(original);
  const LinePlot plot = in_plotted_units(original);
  std::vector<LegendEntry> entries = legend_entries(plot);

  Extent xe;
  for (const Series& s : plot.series)
    if (is_data(s, plot))
      for (double x : s.x) xe.add(x);
  const auto xw = plot.x_range                  ? *plot.x_range
                  : !plot.x_categories.empty() ? std::pair{-0.5, plot.x_categories.size() - 0.5}
                                               : padded(xe);

  // y: the data series (reference curves among them); one that alone stretches the range more
  // than 3 times is left off scale: a data series when there are three or more (two could not
  // say which is the odd one), a reference curve whenever another series sets the range.
  std::vector<std::size_t> data;
  for (std::size_t i = 0; i < plot.series.size(); ++i)
    if (is_data(plot.series[i], plot)) data.push_back(i);
  std::vector<std::size_t> off_scale;
  Extent ye;
  for (std::size_t i : data) ye.add(y_extent(plot.series[i]));
  if (!plot.y_range && data.size() >= 2) {
    double best = 1.0;
    std::size_t outlier = 0;
    for (std::size_t i : data) {
      if (data.size() < 3 && !plot.series[i].reference) continue;
      Extent rest;
      for (std::size_t j : data)
        if (j != i) rest.add(y_extent(plot.series[j]));
      if (rest.span() > 0 && ye.span() / rest.span() > best) {
        best = ye.span() / rest.span();
        outlier = i;
      }
    }
    if (best > 3.0) {
      off_scale.push_back(outlier);
      ye = Extent{};
      for (std::size_t j : data)
        if (j != outlier) ye.add(y_extent(plot.series[j]));
    }
  }
  if (plot.y_from_zero && !ye.empty()) ye.lo = std::min(ye.lo, 0.0);
  auto yw = plot.y_range ? *plot.y_range : padded(ye);
  if (!plot.y_range && plot.y_from_zero && ye.lo == 0.0) yw.first = 0.0;
  for (std::size_t i : off_scale) {
    const std::string& label = plot.series[i].label;
    const std::string note = off_scale_note(y_extent(plot.series[i]), yw, plot.log_y);
    for (LegendEntry& e : entries)
      if (!label.empty() && e.label == label) e.label += note;
  }

  const auto finish = [&](Attempt a) {
    a.layout.off_scale = off_scale;
    return a.layout;
  };
  Attempt a = attempt(plot, panel, fonts, xw, yw, entries, false);
  if (!a.fits) throw RenderError("line plot '" + plot.title + "': the panel is too small for its labels");
  if (entries.empty() || place_inside(plot, a.layout)) return finish(a);

  // Headroom: raise the top of the y range so that a top-corner legend clears the data.
  if (!plot.y_range) {
    const LegendSize size = legend_size(entries, fonts, 1);
    const Frame& f = a.layout.frame;
    const double free_h = f.box.h - 2 * kInset - size.h - 0.5;
    if (free_h > 0.4 * f.box.h) {
      double needed = kInf;
      for (const double x_mm : {f.box.right() - kInset - size.w, f.box.x + kInset}) {
        const double top = highest_under(plot, f, x_mm, x_mm + size.w);
        needed = std::min(needed, yw.first + (top - yw.first) * f.box.h / free_h);
      }
      if (needed <= yw.second + kMaxHeadroom * (yw.second - yw.first)) {
        const auto raised = std::pair{yw.first, std::max(needed, yw.second)};
        Attempt b = attempt(plot, panel, fonts, xw, raised, entries, false);
        if (b.fits && place_inside(plot, b.layout)) return finish(b);
      }
    }
  }
  Attempt c = attempt(plot, panel, fonts, xw, yw, entries, true);
  if (!c.fits) throw RenderError("line plot '" + plot.title + "': the panel is too small for its legend");
  return finish(c);
}

namespace {

void set_line_style(const SeriesStyle& s) {
  plwidth(s.line_width_pt);
  if (s.line == LineStyle::dashed) {
    PLINT mark = 2000, space = 1200;  // micrometres
    plstyl(1, &mark, &space);
  } else if (s.line == LineStyle::dotted) {
    PLINT mark = 400, space = 800;
    plstyl(1, &mark, &space);
  } else {
    plstyl(0, nullptr, nullptr);
  }
}

void draw_series(const Frame& f, const Series& s, double marker_mm) {
  const std::size_t n = s.x.size();
  std::vector<PLFLT> x(s.x.begin(), s.x.end()), y(s.y.begin(), s.y.end());
  const std::vector<std::size_t> marked = marker_points(s);
  if (!s.y_error.empty()) {
    // A zero error (one realisation) has no bar: plerry would still draw its caps, a dash
    // through the marker.
    std::vector<PLFLT> bx, lo, hi;
    for (std::size_t i : marked)
      if (s.y_error[i] != 0) {
        bx.push_back(s.x[i]);
        lo.push_back(s.y[i] - std::abs(s.y_error[i]));
        hi.push_back(s.y[i] + std::abs(s.y_error[i]));
      }
    set_colour(s.style.colour);
    plwidth(0.6);
    plstyl(0, nullptr, nullptr);
    if (!bx.empty()) plerry(static_cast<PLINT>(bx.size()), bx.data(), lo.data(), hi.data());
  }
  if (s.style.line != LineStyle::none && n > 1) {
    set_colour(s.style.colour);
    set_line_style(s.style);
    plline(static_cast<PLINT>(n), x.data(), y.data());
    plstyl(0, nullptr, nullptr);
  }
  if (s.style.marker != Marker::none)
    for (std::size_t i : marked)
      if (s.x[i] >= f.x0 && s.x[i] <= f.x1 && s.y[i] >= f.y0 && s.y[i] <= f.y1)
        draw_marker(f, s.style.marker, s.style.open, s.style.colour, s.x[i], s.y[i], marker_mm);
}

void draw_legend(const Page& page, const LinePlotLayout& L) {
  const RectMm& b = L.legend_box;
  const double H = page.size().height_mm;
  fill_rect_mm(page, b, kWhite);
  PLFLT lx[5] = {b.x, b.right(), b.right(), b.x, b.x}, ly[5] = {H - b.y, H - b.y, H - b.bottom(), H - b.bottom(), H - b.y};
  set_colour({150, 150, 150});
  plwidth(0.4);
  plstyl(0, nullptr, nullptr);
  plline(5, lx, ly);

  const LegendSize size = [&] {
    for (int c = 1; c <= 3; ++c) {
      const LegendSize s = legend_size(L.legend, L.fonts, c);
      if (std::abs(s.w - b.w) < 1e-9 && std::abs(s.h - b.h) < 1e-9) return s;
    }
    return legend_size(L.legend, L.fonts, 1);
  }();
  for (std::size_t k = 0; k < L.legend.size(); ++k) {
    const LegendEntry& e = L.legend[k];
    const int column = static_cast<int>(k) / size.rows, row = static_cast<int>(k) % size.rows;
    double x = b.x + kLegendPad;
    for (int c = 0; c < column; ++c) x += size.column_w[static_cast<std::size_t>(c)] + 2.0;
    const double y = b.y + kLegendPad + (row + 0.5) * size.row;
    page.page_window();
    if (e.style.line != LineStyle::none) {
      set_colour(e.style.colour);
      set_line_style(e.style);
      PLFLT sx[2] = {x, x + kSampleMm}, sy[2] = {H - y, H - y};
      plline(2, sx, sy);
      plstyl(0, nullptr, nullptr);
    }
    if (e.style.marker != Marker::none)
      draw_marker_at(page, e.style.marker, e.style.open, e.style.colour, x + 0.5 * kSampleMm, y, L.fonts.marker_mm);
    set_colour(kBlack);
    set_font_size(L.fonts.legend_pt);
    plptex(x + kSampleMm + 1.2, H - y, 1.0, 0.0, 0.0, e.label.c_str());
  }
}

}  // namespace

void draw_line_plot(const Page& page, const LinePlot& original, const LinePlotLayout& L) {
  const LinePlot plot = in_plotted_units(original);
  const AxisScale scale{plot.log_x, plot.log_y};
  draw_frame(page, L.frame, L.x_ticks, L.y_ticks, true, true, L.fonts.tick_pt, scale);
  // Open (hollow) markers after filled ones, so that a filled marker under one still shows
  // through it; lines without markers last, so that no marker hides them.
  for (bool open : {false, true})
    for (const Series& s : plot.series)
      if (s.style.marker != Marker::none && s.style.open == open) draw_series(L.frame, s, L.fonts.marker_mm);
  for (const Series& s : plot.series)
    if (s.style.marker == Marker::none) draw_series(L.frame, s, L.fonts.marker_mm);
  // The box again on top of the data, and the titles.
  draw_frame(page, L.frame, L.x_ticks, L.y_ticks, false, false, L.fonts.tick_pt, scale);
  set_colour(kBlack);
  draw_x_title(plot.x.text(), L.x_title_below_mm, L.fonts.label_pt);
  draw_y_title(plot.y.text(), L.y_title_left_mm, L.fonts.label_pt);
  if (!plot.title.empty()) draw_top_title(plot.title, L.title_above_mm, L.fonts.label_pt);
  if (!L.legend.empty() && L.legend_box.w > 0) draw_legend(page, L);
}

void write_line_plot_png(const std::filesystem::path& path, const LinePlot& plot, const PngText& text, PageSize size) {
  const LinePlotLayout layout = layout_line_plot(plot, {0, 0, size.width_mm, size.height_mm});
  PageOutput out;
  out.stem = path;
  out.stem.replace_extension();
  out.formats = {Format::png};
  out.text = text;
  write_page(out, size, [&](Page& page) { draw_line_plot(page, plot, layout); });
}

}  // namespace gp::render
