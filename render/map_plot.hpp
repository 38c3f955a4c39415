#pragma once
// Stress maps (the paper's Figs. 2 and 6) as a layout step and a drawing step, like the line
// plots: rows of panels on one colour scale, each panel either a pixel map (plimagefr, empty
// pixels left to show the no-data colour) or a per-particle map (one disc per particle at its
// true position, coloured by its value), and one horizontal colour bar (plcolorbar) under the
// rows with a key for the no-data colour.
//
// The colour scale is shared by every panel of a figure. For a diverging colour map it is
// symmetric about zero, so that zero has the map's central colour; values outside the scale
// take the end colours. Lengths in the panels are in d; the panels keep the data's aspect
// ratio, so a disc is a circle.
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/axes.hpp"
#include "render/colour_maps.hpp"
#include "render/line_plot.hpp"

namespace gp::render {

struct PixelGrid {
  int nx = 0, ny = 0;
  std::vector<double> values;  // nx * ny, values[iy * nx + ix], iy = 0 the row at y_min; NaN = empty
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // outer edges of the grid, d
};

struct Disc {
  double x = 0, y = 0;  // centre, d
  double radius = 0;    // d
  double value = 0;
};

// A filled polygon in the panel's coordinates (d): a particle's in-plane cell.
struct Cell {
  std::vector<double> x, y;  // vertices in order, at least 3
  double value = 0;
};

struct MapPanel {
  std::string title;  // above the panel (PLplot text)
  std::string note;   // smaller lines between the title and the panel, '\n' between lines; may be empty
  AxisLabel x, y;
  bool y_down = false;  // y_min at the top (a side view with depth downwards)
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // the window, d
  std::optional<PixelGrid> pixels;  // a pixel map, or
  std::vector<Disc> discs;          // a per-particle map: discs, and/or
  std::vector<Cell> cells;          // cells (figure_particles.hpp)
  std::vector<std::pair<double, double>> marks;  // points marked with a small black cross (the source)
};

struct ColourScale {
  const ColourMap* map = nullptr;
  double lo = 0, hi = 1;  // values at the two ends of the map
  std::string label;      // colour-bar title (PLplot text), e.g. "σ h² / F"
  bool clipped_low = false, clipped_high = false;  // some value lies beyond an end (drawn in its colour)
};

// The fraction of values a scale leaves inside its range: the extreme few (a particle next to
// the source, a lone outlier) would otherwise wash out every other colour.
inline constexpr double kScaleQuantile = 0.998;

// The scale of a set of panels: `range` if given; else, for a diverging map, symmetric about
// zero out to the kScaleQuantile quantile of |value|, for a sequential map from the
// (1 - kScaleQuantile) to the kScaleQuantile quantile of the values. RenderError when there is
// no finite value (and no range), or for a range without lo < hi.
ColourScale colour_scale(const ColourMap& map, std::span<const MapPanel> panels,
                         std::optional<std::pair<double, double>> range, std::string label);

struct MapFigure {
  std::string title;  // above everything; may be empty
  std::vector<std::vector<MapPanel>> rows;  // each row's panels share its height
  ColourScale scale;
  std::string no_data_label = "no particle";
};

struct MapFigureLayout {
  double page_height_mm = 0;
  double title_y_mm = 0;  // centre line of the figure's title
  std::vector<std::vector<Frame>> frames;        // per row, per panel
  std::vector<std::vector<Ticks>> x_ticks, y_ticks;
  std::vector<double> row_x_title_below_mm;      // per row, from the panels' bottom edge
  double y_title_left_mm = 0;
  RectMm colour_bar, no_data_key;
  Ticks bar_ticks;
  PlotFonts fonts;
};

// Lays the figure out on a page of the given width (the height follows from the panels'
// aspect ratios). RenderError for no rows, an empty row, a panel without content or with a bad
// window or grid, an axis label without unit, or a page too narrow.
MapFigureLayout layout_map_figure(const MapFigure& figure, double page_width_mm, const PlotFonts& fonts = {});

void draw_map_figure(const Page& page, const MapFigure& figure, const MapFigureLayout& layout);

}  // namespace gp::render
