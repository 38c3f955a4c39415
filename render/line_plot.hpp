#pragma once
// Line plots (the paper's Figs. 3, 4, 5, 7) as a layout step and a drawing step. The layout is
// plain data, so the legibility rules are tested on it rather than on pixels:
//  - the axis ranges come from the data series and the reference curves (not the fitted model
//    curves, which are clipped to them), padded by 5 %; a single series reaching more than 3
//    times beyond the span of all the others (a data series among three or more, or a
//    reference curve) is left off scale (clipped) and its legend entry says how far it goes;
//  - dense series (hundreds of points per curve) carry their markers and error bars at one
//    point per marker_step of x, so that they do not merge into a band that hides the others;
//    series without markers (lines) are drawn over those with markers;
//  - the legend never covers data: it goes inside the axes at the first corner or edge whose
//    box holds no plotted point, error bar or line segment, else into headroom added above the
//    data (at most a third of the range), else below the axes;
//  - each axis says its quantity and unit (AxisLabel);
//  - fonts: 8 pt labels, 7 pt ticks and legend, on a page printed at its size (8 cm column).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/axes.hpp"
#include "render/markers.hpp"

namespace gp::render {

enum class LineStyle { none, solid, dashed, dotted };

struct SeriesStyle {
  Rgb colour = kBlack;
  Marker marker = Marker::none;
  bool open = false;  // open marker: hollow (markers.hpp)
  LineStyle line = LineStyle::none;
  double line_width_pt = 0.9;
  friend bool operator==(const SeriesStyle&, const SeriesStyle&) = default;
};

struct Series {
  std::string label;            // legend entry (PLplot text); empty: not listed
  std::vector<double> x, y;     // same length, >= 1 point, finite
  std::vector<double> y_error;  // empty, or one symmetric half-length per point
  SeriesStyle style;
  bool data = true;  // data set the axis ranges; a model curve (fit, theory) does not
  // A data series that is a reference curve (a theory the measurements are compared with, e.g.
  // Boussinesq at the source's force): it sets the y range like data, but it may be the one
  // series left off scale even beside a single data series, so that it never squeezes the
  // measurements into a corner of the axes.
  bool reference = false;
  // Markers and error bars only at the points nearest to x = marker_phase + k marker_step
  // (integer k, one point each; x units), when marker_step > 0; the line, if any, still joins
  // every point. 0: a marker at every point.
  double marker_step = 0, marker_phase = 0;
};

// The indices, ascending, of the points of s that carry a marker and an error bar.
std::vector<std::size_t> marker_points(const Series& s);

struct LegendEntry {
  std::string label;
  SeriesStyle style;
};

struct LinePlot {
  std::string title;  // above the axes; may be empty
  AxisLabel x, y;
  std::optional<std::pair<double, double>> x_range, y_range;  // fixed ranges, else from the data
  // A categorical x axis: the series' x are 0, 1, ..., n - 1, labelled with these names.
  std::vector<std::string> x_categories;
  // Logarithmic axes (decades labelled 10^k): the data and fixed ranges on them must be > 0,
  // and a log y axis takes no error bars.
  bool log_x = false, log_y = false;
  bool y_from_zero = false;  // the y range starts at 0 (quantities that cannot be negative)
  std::vector<Series> series;
  // Explicit legend (e.g. one entry per depth and one per delta_d for a plot that crosses
  // two encodings); empty: one entry per labelled series, in order.
  std::vector<LegendEntry> legend;
};

struct PlotFonts {
  double label_pt = 8.0;
  double tick_pt = 7.0;
  double legend_pt = 7.0;
  double marker_mm = 1.4;
};

struct LinePlotLayout {
  Frame frame;                       // the axes box on the page and the data window (log10 on log axes)
  Ticks x_ticks, y_ticks;
  std::vector<LegendEntry> legend;   // as drawn (off-scale notes added)
  RectMm legend_box;                 // on the page; w == 0 when there is no legend
  bool legend_inside = false;        // inside the axes (else below them)
  std::vector<std::size_t> off_scale;  // indices of data series left out of the y range
  double x_title_below_mm = 0, y_title_left_mm = 0, title_above_mm = 0;
  PlotFonts fonts;
};

// Lays the plot out in `panel` (the page area for the plot with its labels and legend).
// RenderError for no series, empty or mismatched series, non-finite data, an axis label
// without quantity or unit, a bad fixed range, or a panel too small for the text.
LinePlotLayout layout_line_plot(const LinePlot& plot, const RectMm& panel, const PlotFonts& fonts = {});

// Draws a laid-out plot on the page (inside write_page's draw).
void draw_line_plot(const Page& page, const LinePlot& plot, const LinePlotLayout& layout);

// The legend entries of a plot before layout: plot.legend, or one per labelled series.
std::vector<LegendEntry> legend_entries(const LinePlot& plot);

// The plot as drawn: log10 of the values on log axes (what the layout's frame refers to).
// RenderError for a value <= 0 on a log axis or error bars on a log y axis.
LinePlot in_plotted_units(const LinePlot& plot);

// One plot alone on a page of the given size, as a PNG (for the benchmark programs' plots).
void write_line_plot_png(const std::filesystem::path& path, const LinePlot& plot, const PngText& text = {},
                         PageSize size = {80.0, 60.0});

}  // namespace gp::render
