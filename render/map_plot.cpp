#include "render/map_plot.hpp"

#include <plplot.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "render/render_error.hpp"
#include "render/text_metrics.hpp"

namespace gp::render {
namespace {

constexpr double kPanelGap = 4.0;      // mm between panels of a row (room for the tick labels at their ends)
constexpr double kRowGap = 1.5;        // mm between rows (beyond their labels)
constexpr double kBarHeight = 2.6;     // mm, the colour bar
constexpr double kKeyWidth = 2.6;      // mm, the no-data square
constexpr double kNoteLine = 1.25;     // a panel note's line, in text heights at the tick size

// A panel note's lines ('\n' separates them; none for an empty note).
std::vector<std::string> note_lines(const std::string& note) {
  std::vector<std::string> lines;
  for (std::size_t start = 0; start < note.size();) {
    const std::size_t end = std::min(note.find('\n', start), note.size());
    lines.push_back(note.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::size_t note_lines_of_row(const std::vector<MapPanel>& row) {
  std::size_t most = 0;
  for (const MapPanel& p : row) most = std::max(most, note_lines(p.note).size());
  return most;
}

void validate(const MapPanel& p) {
  (void)p.x.text();
  (void)p.y.text();
  if (!(p.x_min < p.x_max && p.y_min < p.y_max))
    throw RenderError("map panel '" + p.title + "': the window needs min < max on both axes");
  if (!p.pixels && p.discs.empty() && p.cells.empty())
    throw RenderError("map panel '" + p.title + "': neither pixels nor particles");
  if (p.pixels) {
    const PixelGrid& g = *p.pixels;
    if (g.nx <= 0 || g.ny <= 0 || g.values.size() != static_cast<std::size_t>(g.nx) * g.ny)
      throw RenderError("map panel '" + p.title + "': grid of " + std::to_string(g.values.size()) + " values is not " +
                        std::to_string(g.nx) + " x " + std::to_string(g.ny));
    if (!(g.x_min < g.x_max && g.y_min < g.y_max))
      throw RenderError("map panel '" + p.title + "': grid extents need min < max");
  }
  for (const Disc& d : p.discs)
    if (!(d.radius > 0) || !std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.value))
      throw RenderError("map panel '" + p.title + "': a particle with a non-finite value or a radius <= 0");
  for (const Cell& c : p.cells)
    if (c.x.size() < 3 || c.x.size() != c.y.size() || !std::isfinite(c.value))
      throw RenderError("map panel '" + p.title + "': a cell with fewer than 3 vertices or a non-finite value");
}

double aspect(const MapPanel& p) { return (p.y_max - p.y_min) / (p.x_max - p.x_min); }

double to_fraction(const ColourScale& s, double v) { return std::clamp((v - s.lo) / (s.hi - s.lo), 0.0, 1.0); }

void draw_content(const MapPanel& p, const ColourScale& s) {
  if (p.pixels) {
    const PixelGrid& g = *p.pixels;
    // plimagefr wants data[ix][iy]; NaN cells are not drawn and leave the no-data colour.
    std::vector<PLFLT> column_major(static_cast<std::size_t>(g.nx) * g.ny);
    std::vector<PLFLT*> columns(static_cast<std::size_t>(g.nx));
    for (int ix = 0; ix < g.nx; ++ix) {
      columns[ix] = &column_major[static_cast<std::size_t>(ix) * g.ny];
      for (int iy = 0; iy < g.ny; ++iy) columns[ix][iy] = g.values[static_cast<std::size_t>(iy) * g.nx + ix];
    }
    plwidth(0.3);  // each cell is also stroked in its colour: that closes the seams between cells
    plimagefr(const_cast<const PLFLT* const*>(columns.data()), g.nx, g.ny, g.x_min, g.x_max, g.y_min, g.y_max, -DBL_MAX,
              DBL_MAX, s.lo, s.hi, nullptr, nullptr);
  }
  for (const Disc& d : p.discs) {
    plcol1(to_fraction(s, d.value));
    plarc(d.x, d.y, d.radius, d.radius, 0.0, 360.0, 0.0, 1);
  }
  plwidth(0.3);  // each cell is also stroked in its colour: that closes the seams between cells
  for (const Cell& c : p.cells) {
    plcol1(to_fraction(s, c.value));
    const auto n = static_cast<PLINT>(c.x.size());
    plfill(n, c.x.data(), c.y.data());
    std::vector<PLFLT> x(c.x), y(c.y);
    x.push_back(c.x.front());
    y.push_back(c.y.front());
    plline(n + 1, x.data(), y.data());
  }
}

}  // namespace

ColourScale colour_scale(const ColourMap& map, std::span<const MapPanel> panels,
                         std::optional<std::pair<double, double>> range, std::string label) {
  ColourScale s;
  s.map = &map;
  s.label = std::move(label);
  std::vector<double> values;
  for (const MapPanel& p : panels) {
    if (p.pixels)
      for (double v : p.pixels->values)
        if (std::isfinite(v)) values.push_back(v);
    for (const Disc& d : p.discs) values.push_back(d.value);
    for (const Cell& c : p.cells) values.push_back(c.value);
  }
  if (range) {
    if (!(std::isfinite(range->first) && std::isfinite(range->second) && range->first < range->second))
      throw RenderError("colour range needs finite LO < HI");
    s.lo = range->first;
    s.hi = range->second;
  } else {
    if (values.empty()) throw RenderError("colour scale: the maps hold no finite value");
    const auto quantile = [](std::vector<double> v, double q) {
      const auto k = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
      return v[k];
    };
    if (map.diverging) {
      std::vector<double> magnitude;
      for (double v : values) magnitude.push_back(std::abs(v));
      double m = quantile(magnitude, kScaleQuantile);
      if (!(m > 0)) m = *std::max_element(magnitude.begin(), magnitude.end());
      if (!(m > 0)) m = 1.0;  // every value zero
      s.lo = -m;
      s.hi = m;
    } else {
      s.lo = quantile(values, 1 - kScaleQuantile);
      s.hi = quantile(values, kScaleQuantile);
      if (!(s.hi > s.lo)) {
        const double half = std::max(std::abs(s.lo), 1e-300);
        s.lo -= half;
        s.hi += half;
      }
    }
  }
  for (double v : values) {
    s.clipped_low |= v < s.lo;
    s.clipped_high |= v > s.hi;
  }
  return s;
}

MapFigureLayout layout_map_figure(const MapFigure& fig, double page_width_mm, const PlotFonts& fonts) {
  if (fig.rows.empty()) throw RenderError("map figure: no rows");
  if (fig.scale.map == nullptr || !(fig.scale.lo < fig.scale.hi)) throw RenderError("map figure: no colour scale");
  for (const auto& row : fig.rows) {
    if (row.empty()) throw RenderError("map figure: an empty row");
    for (const MapPanel& p : row) validate(p);
  }
  MapFigureLayout L;
  L.fonts = fonts;
  const double tick_h = text_height_mm(fonts.tick_pt), label_h = text_height_mm(fonts.label_pt);
  const double x_label_extent = x_tick_label_offset_mm(fonts.tick_pt) + 0.5 * tick_h;

  // The left margin holds the widest y tick label of any row's first panel; y ticks depend on
  // the panel's height, which depends on the margin: two rounds settle it.
  double left = 12.0;
  for (int round = 0; round < 2; ++round) {
    double widest = 0;
    const double usable = page_width_mm - left - 1.5;
    for (const auto& row : fig.rows) {
      const double w = (usable - kPanelGap * static_cast<double>(row.size() - 1)) / static_cast<double>(row.size());
      const MapPanel& p = row.front();
      const Ticks t = choose_ticks(p.y_min, p.y_max, w * aspect(p), fonts.tick_pt, 5.0);
      for (const std::string& l : t.labels) widest = std::max(widest, 1.08 * text_width_mm(l, fonts.tick_pt));
    }
    L.y_title_left_mm = y_tick_label_offset_mm(fonts.tick_pt) + widest + 1.0 + 0.5 * label_h;
    left = L.y_title_left_mm + 0.5 * label_h + 0.5;
  }
  const double usable = page_width_mm - left - 1.5;
  if (usable < 20.0) throw RenderError("map figure: a page of " + std::to_string(page_width_mm) + " mm is too narrow");

  double y = 0.5;
  if (!fig.title.empty()) {
    L.title_y_mm = y + 0.5 * label_h;
    y += label_h + 1.0;
  }
  for (const auto& row : fig.rows) {
    bool titled = false;
    for (const MapPanel& p : row) titled |= !p.title.empty();
    y += titled ? label_h + 1.2 : 0.6 * tick_h;
    y += static_cast<double>(note_lines_of_row(row)) * kNoteLine * tick_h;
    const double w = (usable - kPanelGap * static_cast<double>(row.size() - 1)) / static_cast<double>(row.size());
    std::vector<Frame> frames;
    std::vector<Ticks> xt, yt;
    double row_h = 0;
    for (std::size_t k = 0; k < row.size(); ++k) {
      const MapPanel& p = row[k];
      Frame f;
      f.box = {left + static_cast<double>(k) * (w + kPanelGap), y, w, w * aspect(p)};
      f.x0 = p.x_min;
      f.x1 = p.x_max;
      f.y0 = p.y_down ? p.y_max : p.y_min;
      f.y1 = p.y_down ? p.y_min : p.y_max;
      row_h = std::max(row_h, f.box.h);
      xt.push_back(choose_ticks(p.x_min, p.x_max, f.box.w, fonts.tick_pt));
      yt.push_back(choose_ticks(p.y_min, p.y_max, f.box.h, fonts.tick_pt, 5.0));
      frames.push_back(f);
    }
    L.frames.push_back(frames);
    L.x_ticks.push_back(xt);
    L.y_ticks.push_back(yt);
    L.row_x_title_below_mm.push_back(x_label_extent + 1.0 + 0.5 * label_h);
    y += row_h + x_label_extent + 1.0 + label_h + kRowGap;
  }

  // The colour bar under the rows, as wide as the rows less room for the no-data key.
  // Room at both ends for plcolorbar's end triangles (as long as the bar is high).
  const double key_room = kBarHeight + 2.0 + kKeyWidth + 1.0 + 1.08 * text_width_mm(fig.no_data_label, fonts.tick_pt);
  const double bar_x = left + kBarHeight;
  const double bar_w = page_width_mm - 1.5 - key_room - bar_x;
  L.colour_bar = {bar_x, y + 0.5, bar_w, kBarHeight};
  L.no_data_key = {bar_x + bar_w + kBarHeight + 2.0, y + 0.5, kKeyWidth, kBarHeight};
  L.bar_ticks = choose_ticks(fig.scale.lo, fig.scale.hi, bar_w, fonts.tick_pt);
  y = L.colour_bar.bottom() + x_label_extent + 1.0 + label_h + 0.8;
  L.page_height_mm = y;
  return L;
}

void draw_map_figure(const Page& page, const MapFigure& fig, const MapFigureLayout& L) {
  use_as_cmap1(*fig.scale.map);
  if (!fig.title.empty()) {
    page.page_window();
    set_colour(kBlack);
    set_font_size(L.fonts.label_pt);
    plptex(0.5 * page.size().width_mm, page.size().height_mm - L.title_y_mm, 1.0, 0.0, 0.5, fig.title.c_str());
  }
  for (std::size_t r = 0; r < fig.rows.size(); ++r) {
    for (std::size_t k = 0; k < fig.rows[r].size(); ++k) {
      const MapPanel& p = fig.rows[r][k];
      const Frame& f = L.frames[r][k];
      fill_rect_mm(page, f.box, fig.scale.map->no_data);
      page.viewport(f.box);
      plwind(f.x0, f.x1, f.y0, f.y1);
      draw_content(p, fig.scale);
      for (const auto& [mx, my] : p.marks) draw_marker(f, Marker::plus, false, kBlack, mx, my, 1.6);
      draw_frame(page, f, L.x_ticks[r][k], L.y_ticks[r][k], true, k == 0, L.fonts.tick_pt);
      // The row's titles share one line, above the notes (as many lines as the row's longest).
      const double note_line_h = kNoteLine * text_height_mm(L.fonts.tick_pt);
      const double note_h = static_cast<double>(note_lines_of_row(fig.rows[r])) * note_line_h;
      const std::vector<std::string> lines = note_lines(p.note);
      for (std::size_t i = 0; i < lines.size(); ++i)  // the last line nearest the panel
        draw_top_title(lines[i], static_cast<double>(lines.size() - 1 - i) * note_line_h +
                                     0.5 * text_height_mm(L.fonts.tick_pt) + 0.5,
                       L.fonts.tick_pt);
      if (!p.title.empty())
        draw_top_title(p.title, note_h + 0.5 * text_height_mm(L.fonts.label_pt) + 0.6, L.fonts.label_pt);
      if (k == 0) draw_y_title(p.y.text(), L.y_title_left_mm, L.fonts.label_pt);
    }
    // One x title centred under the row (its panels share the height of the first).
    const Frame& first = L.frames[r].front();
    page.viewport({first.box.x, first.box.y, L.frames[r].back().box.right() - first.box.x, first.box.h});
    plwind(0, 1, 0, 1);
    draw_x_title(fig.rows[r].front().x.text(), L.row_x_title_below_mm[r], L.fonts.label_pt);
  }

  // Colour bar: the cmap1 gradient over [lo, hi], ticks and labels below, and its title.
  page.viewport(L.colour_bar);
  plwind(fig.scale.lo, fig.scale.hi, 0, 1);
  set_colour(kBlack);
  set_font_size(L.fonts.tick_pt);
  plwidth(0.6);
  plsmaj(1.2, 1.0);
  plsmin(0.7, 1.0);
  {
    const Ticks none;
    const TickLabels labels(L.bar_ticks, none);
    PLFLT width = 0, height = 0;
    const PLINT n_values[1] = {2};
    PLFLT ends[2] = {fig.scale.lo, fig.scale.hi};
    const PLFLT* values[1] = {ends};
    const char* axis_opts[1] = {"bcnsto"};
    PLFLT ticks[1] = {L.bar_ticks.step};
    PLINT sub_ticks[1] = {2};
    // End triangles mark values beyond the range, drawn in the end colours.
    const PLINT caps = (fig.scale.clipped_low ? PL_COLORBAR_CAP_LOW : 0) | (fig.scale.clipped_high ? PL_COLORBAR_CAP_HIGH : 0);
    plcolorbar(&width, &height, PL_COLORBAR_GRADIENT | PL_COLORBAR_ORIENT_RIGHT | caps,
               PL_POSITION_VIEWPORT | PL_POSITION_INSIDE | PL_POSITION_LEFT | PL_POSITION_TOP, 0.0, 0.0, 1.0, 1.0, 0,
               1, 1, 0.0, 1.0, 0, 0.0, 0, nullptr, nullptr, 1, axis_opts, ticks, sub_ticks, n_values, values);
  }
  page.viewport(L.colour_bar);
  plwind(fig.scale.lo, fig.scale.hi, 0, 1);
  set_colour(kBlack);
  draw_x_title(fig.scale.label, x_tick_label_offset_mm(L.fonts.tick_pt) + 0.5 * text_height_mm(L.fonts.tick_pt) + 1.0 +
                                    0.5 * text_height_mm(L.fonts.label_pt),
               L.fonts.label_pt);

  // The no-data key: a square of that colour, outlined, labelled.
  fill_rect_mm(page, L.no_data_key, fig.scale.map->no_data);
  page.viewport(L.no_data_key);
  plwind(0, 1, 0, 1);
  set_colour(kBlack);
  plwidth(0.6);
  plbox("bc", 0, 0, "bc", 0, 0);
  set_font_size(L.fonts.tick_pt);
  plmtex("rv", 0.8, 0.5, 0.0, fig.no_data_label.c_str());
}

}  // namespace gp::render
