#include "figures/figure_map_pages.hpp"

#include <cmath>

#include "render/colour_maps.hpp"

namespace gp::figures::detail {
namespace {

render::MapPanel frame(std::string title, bool side) {
  render::MapPanel p;
  p.title = std::move(title);
  p.x = {"x", "d"};
  p.y = side ? render::AxisLabel{"depth", "d"} : render::AxisLabel{"y", "d"};
  p.y_down = side;
  p.marks = {{0.0, 0.0}};  // the source (above the face maps, at the top of the side view)
  return p;
}

// The grid of a results map, each value times scale(row depth).
template <class Scale>
render::PixelGrid grid_of(const StressMap& m, Scale scale) {
  render::PixelGrid g;
  g.nx = static_cast<int>(m.nu);
  g.ny = static_cast<int>(m.nv);
  g.x_min = m.u_min();
  g.x_max = m.u_max();
  g.y_min = m.v_min();
  g.y_max = m.v_max();
  g.values.resize(m.value.size());
  for (std::size_t j = 0; j < m.nv; ++j)
    for (std::size_t i = 0; i < m.nu; ++i) g.values[j * m.nu + i] = m.value[j * m.nu + i] * scale(m.v_centre(j));
  return g;
}

}  // namespace

render::MapPanel face_panel(const FigureInput& in, const ConfigSummary& c, const ResponseSummary& r,
                            const DepthSummary& d, MapStyle style, std::string title) {
  render::MapPanel p = frame(std::move(title), false);
  if (style == MapStyle::pixels) {
    const double scale = d.depth * d.depth / r.force;
    p.pixels = grid_of(d.map.mean, [scale](double) { return scale; });
    p.x_min = p.pixels->x_min;
    p.x_max = p.pixels->x_max;
    p.y_min = p.pixels->y_min;
    p.y_max = p.pixels->y_max;
  } else {
    const PanelCells& panel = in.particles.face_cells(c, r.method, r.delta_d, d.depth);
    p.cells = panel.cells;
    p.x_min = p.y_min = -panel.half;
    p.x_max = p.y_max = panel.half;
  }
  return p;
}

render::MapPanel side_panel(const FigureInput& in, const ConfigSummary& c, const ResponseSummary& r, MapStyle style,
                            std::string title) {
  render::MapPanel p = frame(std::move(title), true);
  if (style == MapStyle::pixels) {
    const double force = r.force;
    p.pixels = grid_of(r.side.mean, [force](double z) { return z * z / force; });
    p.x_min = p.pixels->x_min;
    p.x_max = p.pixels->x_max;
    p.y_min = 0.0;  // row 0 reaches half a pixel above the source: not a depth
    p.y_max = p.pixels->y_max;
  } else {
    const PanelCells& panel = in.particles.side_cells(c, r.method, r.delta_d);
    p.cells = panel.cells;
    p.x_min = -panel.half;
    p.x_max = panel.half;
    p.y_min = 0.0;
    p.y_max = panel.half;
  }
  return p;
}

std::vector<std::vector<render::MapPanel>> in_rows(std::vector<render::MapPanel> panels) {
  std::vector<std::vector<render::MapPanel>> rows;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    if (k % 3 == 0) rows.emplace_back();
    rows.back().push_back(std::move(panels[k]));
  }
  return rows;
}

render::MapFigure map_figure(const FigureInput& in, std::vector<std::vector<render::MapPanel>> rows,
                             std::string title) {
  render::MapFigure fig;
  fig.title = std::move(title);
  fig.rows = std::move(rows);
  std::vector<render::MapPanel> all;
  for (const auto& row : fig.rows) all.insert(all.end(), row.begin(), row.end());
  fig.scale = render::colour_scale(render::colour_map(in.options.colormap), all, in.options.range, kRescaledStress);
  return fig;
}

MapStyle other_style(MapStyle style) { return style == MapStyle::pixels ? MapStyle::particles : MapStyle::pixels; }
std::string style_suffix(MapStyle style) { return "_" + style_name(style); }
std::string style_name(MapStyle style) { return style == MapStyle::pixels ? "pixels" : "particles"; }

}  // namespace gp::figures::detail
