#pragma once
// Axes of the line plots and the map panels: the label of each axis (a quantity and its unit),
// the choice of tick step and the tick labels, and the box PLplot draws with them (plbox with a
// custom label function, so the layout knows each label's text, hence its printed width,
// before drawing).
//
// Sizes are millimetres of the printed page and font sizes points (render/page.hpp).
#include <string>
#include <vector>

#include "render/page.hpp"

namespace gp::render {

// An axis label in the ISO 80000 form "quantity / unit", e.g. "x / d"; a dimensionless
// quantity (a ratio such as σ h²/F, a count) must say so instead of giving a unit.
struct AxisLabel {
  std::string quantity;  // PLplot text: UTF-8 with #u/#d for super/subscripts
  std::string unit;      // empty only when dimensionless
  bool dimensionless = false;
  // "quantity / unit", or the quantity alone when dimensionless. RenderError when the
  // quantity is empty, or the unit is empty for a quantity that is not dimensionless.
  std::string text() const;
};

// Ticks at the multiples of `step` inside [lo, hi], with their labels.
struct Ticks {
  double step = 0;
  std::vector<double> values;
  std::vector<std::string> labels;  // PLplot text ("−" for minus)
};

// The smallest step of 1, 2 or 5 times a power of ten whose labels, at `points`, keep a gap of
// at least 1.5 label heights between neighbours (and at least `min_spacing_mm`) over an axis of
// length_mm; at least two ticks when the range allows. RenderError unless lo < hi, both finite.
Ticks choose_ticks(double lo, double hi, double length_mm, double points, double min_spacing_mm = 6.0);
// The label of value v for a tick step: as many decimals as the step needs, "0" for zero, and
// a×10ⁿ for magnitudes beyond 1e4 or steps below 1e-3.
std::string tick_label(double value, double step);

// A rectangle of the page with the data window drawn in it.
struct Frame {
  RectMm box;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // data at the left, right, bottom and top edges
  double x_per_mm() const { return (x1 - x0) / box.w; }
  double y_per_mm() const { return (y1 - y0) / box.h; }
  // Page position (mm, y down) of a data point, and back.
  double page_x(double x) const { return box.x + (x - x0) / x_per_mm(); }
  double page_y(double y) const { return box.bottom() - (y - y0) / y_per_mm(); }
};

// While alive, PLplot's numeric labels (plbox or plcolorbar axis option "o") are the labels of
// these ticks: the label of the tick nearest the value PLplot asks for.
class TickLabels {
 public:
  TickLabels(const Ticks& x, const Ticks& y);
  ~TickLabels();
  TickLabels(const TickLabels&) = delete;
  TickLabels& operator=(const TickLabels&) = delete;

 private:
  const Ticks* x_;
  const Ticks* y_;
  friend void tick_label_function(int, double, char*, int, void*);
};

// PLplot's character height (mm, its internal unit of text displacements) for a font size.
double plplot_char_height_mm(double points);

// Where plbox puts the numeric labels, relative to the box edge, in millimetres: x labels are
// centred this far below the bottom edge, y labels end this far left of the left edge.
double x_tick_label_offset_mm(double points);
double y_tick_label_offset_mm(double points);

// Logarithmic axes: the frame's window is in log10 units, minor ticks at 2..9 of each decade.
struct AxisScale {
  bool log_x = false, log_y = false;
};

// Viewport and window for the frame, then the box with ticks on all four sides and numeric
// labels on the bottom (x_labels) and left (y_labels) from the given ticks, at `points`; an
// axis whose Ticks hold no value gets its two sides without ticks.
// Also sets the data window, so that lines and fills drawn after it land in the frame.
void draw_frame(const Page& page, const Frame& frame, const Ticks& x, const Ticks& y, bool x_labels,
                bool y_labels, double points, AxisScale scale = {});

// Titles outside the frame drawn last (draw_frame's viewport), each centred along its edge,
// the given distance from the edge to the text's centre line: x below the bottom edge, y
// rotated left of the left edge, a title above the top edge.
void draw_x_title(const std::string& text, double below_mm, double points);
void draw_y_title(const std::string& text, double left_mm, double points);
void draw_top_title(const std::string& text, double above_mm, double points);

// The colour of the next lines, fills and text (PLplot cmap0 entry 15, reloaded each call).
void set_colour(Rgb colour);

// Fills a rectangle of the page in `colour`; leaves the whole page as viewport and window in
// millimetres (Page::page_window).
void fill_rect_mm(const Page& page, const RectMm& r, Rgb colour);

}  // namespace gp::render
