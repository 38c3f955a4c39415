#include "render/axes.hpp"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "render/render_error.hpp"
#include "render/text_metrics.hpp"

namespace gp::render {
namespace {

// pango draws PLplot's text 96/72 times the character height (page.cpp).
constexpr double kPangoScale = 96.0 / 72.0;
constexpr PLINT kDrawColour = 15;

std::string format(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// "-" as the typographic minus sign.
std::string with_minus(std::string s) {
  if (!s.empty() && s[0] == '-') s = "−" + s.substr(1);
  return s;
}

}  // namespace

void tick_label_function(PLINT axis, PLFLT value, char* out, PLINT length, PLPointer data) {
  const auto* source = static_cast<const TickLabels*>(data);
  const Ticks* ticks = axis == PL_X_AXIS ? source->x_ : source->y_;
  std::string text = tick_label(value, ticks->step);
  // The label of the nearest planned tick, so that text and layout agree exactly.
  double best = INFINITY;
  for (std::size_t i = 0; i < ticks->values.size(); ++i)
    if (std::abs(ticks->values[i] - value) < best) {
      best = std::abs(ticks->values[i] - value);
      text = ticks->labels[i];
    }
  std::strncpy(out, text.c_str(), static_cast<std::size_t>(length) - 1);
  out[length - 1] = '\0';
}

TickLabels::TickLabels(const Ticks& x, const Ticks& y) : x_(&x), y_(&y) { plslabelfunc(tick_label_function, this); }
TickLabels::~TickLabels() { plslabelfunc(nullptr, nullptr); }

std::string AxisLabel::text() const {
  if (quantity.empty()) throw RenderError("axis label: no quantity");
  if (dimensionless) return quantity;
  if (unit.empty()) throw RenderError("axis label '" + quantity + "': no unit, and not declared dimensionless");
  return quantity + " / " + unit;
}

std::string tick_label(double value, double step) {
  if (std::abs(value) < 1e-9 * step) return "0";
  const double magnitude = std::max(std::abs(value), step);
  if (magnitude >= 1e4 || step < 1e-3) {
    const int e = static_cast<int>(std::floor(std::log10(std::abs(value))));
    const double mantissa = value / std::pow(10.0, e);
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step / std::pow(10.0, e)) - 1e-9)), 0, 3);
    char f[16];
    std::snprintf(f, sizeof f, "%%.%df", decimals);
    std::string m = with_minus(format(f, mantissa));
    return (m == "1" ? std::string() : m + "×") + "10#u" + with_minus(std::to_string(e)) + "#d";
  }
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char f[16];
  std::snprintf(f, sizeof f, "%%.%df", decimals);
  return with_minus(format(f, value));
}

Ticks choose_ticks(double lo, double hi, double length_mm, double points, double min_spacing_mm) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
    throw RenderError("choose_ticks: need finite lo < hi, got " + format("%g", lo) + ", " + format("%g", hi));
  const double span = hi - lo;
  Ticks best;
  for (int e = static_cast<int>(std::floor(std::log10(span))) - 2; e <= static_cast<int>(std::floor(std::log10(span))) + 1;
       ++e) {
    for (double m : {1.0, 2.0, 5.0}) {
      Ticks t;
      t.step = m * std::pow(10.0, e);
      for (double k = std::ceil(lo / t.step - 1e-9); k * t.step <= hi + 1e-9 * span; k += 1) {
        const double v = std::abs(k) < 0.5 ? 0.0 : k * t.step;
        t.values.push_back(v);
        t.labels.push_back(tick_label(v, t.step));
      }
      if (t.values.size() < 2) continue;
      double widest = 0;
      for (const std::string& l : t.labels) widest = std::max(widest, text_width_mm(l, points));
      const double spacing = t.step / span * length_mm;
      if (spacing >= std::max(min_spacing_mm, widest + 1.5 * text_height_mm(points))) return t;
      best = t;  // the widest step so far that still has two ticks
    }
  }
  if (best.values.empty()) {  // a range too short for two ticks: label its ends
    best.step = span;
    for (double v : {lo, hi}) {
      best.values.push_back(v);
      best.labels.push_back(tick_label(v, span / 10));
    }
  }
  return best;
}

double plplot_char_height_mm(double points) { return points * kMmPerPoint / kPangoScale; }

// plbox centres bottom labels 1.5 character heights below the edge and ends left labels
// (option "v") 0.5 character heights left of it.
double x_tick_label_offset_mm(double points) { return 1.5 * plplot_char_height_mm(points); }
double y_tick_label_offset_mm(double points) { return 0.5 * plplot_char_height_mm(points); }

void set_colour(Rgb c) {
  plscol0(kDrawColour, c.r, c.g, c.b);
  plcol0(kDrawColour);
}

void fill_rect_mm(const Page& page, const RectMm& r, Rgb colour) {
  page.page_window();
  const double H = page.size().height_mm;
  PLFLT x[4] = {r.x, r.right(), r.right(), r.x}, y[4] = {H - r.y, H - r.y, H - r.bottom(), H - r.bottom()};
  set_colour(colour);
  plfill(4, x, y);
}

void draw_frame(const Page& page, const Frame& frame, const Ticks& x, const Ticks& y, bool x_labels,
                bool y_labels, double points, AxisScale scale) {
  page.viewport(frame.box);
  plwind(frame.x0, frame.x1, frame.y0, frame.y1);
  set_colour(kBlack);
  set_font_size(points);
  plwidth(0.6);
  plsmaj(1.2, 1.0);
  plsmin(0.7, 1.0);
  const TickLabels labels(x, y);
  const auto options = [](const Ticks& t, bool labels, std::string extra) {
    if (t.values.empty()) return std::string("bc");
    return std::string("bcst") + extra + (labels ? "no" : "");
  };
  const std::string xopt = options(x, x_labels, scale.log_x ? "l" : "");
  const std::string yopt = options(y, y_labels, scale.log_y ? "vl" : "v");
  plbox(xopt.c_str(), x.step, 2, yopt.c_str(), y.step, 2);
}

void draw_x_title(const std::string& text, double below_mm, double points) {
  set_font_size(points);
  plmtex("b", below_mm / plplot_char_height_mm(points), 0.5, 0.5, text.c_str());
}

void draw_y_title(const std::string& text, double left_mm, double points) {
  set_font_size(points);
  plmtex("l", left_mm / plplot_char_height_mm(points), 0.5, 0.5, text.c_str());
}

void draw_top_title(const std::string& text, double above_mm, double points) {
  set_font_size(points);
  plmtex("t", above_mm / plplot_char_height_mm(points), 0.5, 0.5, text.c_str());
}

}  // namespace gp::render
