#include "render/markers.hpp"

#include <plplot.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace gp::render {
namespace {

// The outline of a marker of unit width centred on 0, y up.
std::vector<std::pair<double, double>> outline(Marker m) {
  std::vector<std::pair<double, double>> p;
  switch (m) {
    case Marker::circle:
      for (int k = 0; k < 24; ++k) {
        const double a = 2 * std::numbers::pi * k / 24;
        p.push_back({0.5 * std::cos(a), 0.5 * std::sin(a)});
      }
      break;
    case Marker::square: p = {{-0.42, -0.42}, {0.42, -0.42}, {0.42, 0.42}, {-0.42, 0.42}}; break;
    case Marker::diamond: p = {{0, -0.58}, {0.5, 0}, {0, 0.58}, {-0.5, 0}}; break;
    case Marker::triangle_up: p = {{-0.5, -0.38}, {0.5, -0.38}, {0, 0.5}}; break;
    case Marker::triangle_down: p = {{-0.5, 0.38}, {0.5, 0.38}, {0, -0.5}}; break;
    case Marker::plus:
    case Marker::cross:
    case Marker::none: break;
  }
  return p;
}

// Draws in world coordinates with scale (world units per mm along x and y).
void draw(Marker m, bool open, Rgb colour, double x, double y, double size_mm, double wx, double wy) {
  if (m == Marker::none) return;
  plwidth(0.7);
  if (m == Marker::plus || m == Marker::cross) {
    set_colour(colour);
    const double r = 0.55 * size_mm;
    const double a = m == Marker::plus ? 0.0 : std::numbers::pi / 4;
    for (double phi : {a, a + std::numbers::pi / 2}) {
      PLFLT xs[2] = {x - r * std::cos(phi) * wx, x + r * std::cos(phi) * wx};
      PLFLT ys[2] = {y - r * std::sin(phi) * wy, y + r * std::sin(phi) * wy};
      plline(2, xs, ys);
    }
    return;
  }
  // An open marker is a hollow outline, a little larger, so that a filled marker at the same
  // point shows inside it.
  const double size = open ? 1.3 * size_mm : size_mm;
  const auto shape = outline(m);
  std::vector<PLFLT> xs, ys;
  for (const auto& [u, v] : shape) {
    xs.push_back(x + u * size * wx);
    ys.push_back(y + v * size * wy);
  }
  if (!open) {
    set_colour(colour);
    plfill(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
  }
  xs.push_back(xs.front());
  ys.push_back(ys.front());
  set_colour(open ? colour : kBlack);
  plwidth(open ? 0.9 : 0.3);
  plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
}

}  // namespace

void draw_marker(const Frame& frame, Marker m, bool open, Rgb colour, double x, double y, double size_mm) {
  draw(m, open, colour, x, y, size_mm, frame.x_per_mm(), frame.y_per_mm());
}

void draw_marker_at(const Page& page, Marker m, bool open, Rgb colour, double x_mm, double y_mm, double size_mm) {
  // A window of the whole page in millimetres, y up.
  page.page_window();
  draw(m, open, colour, x_mm, page.size().height_mm - y_mm, size_mm, 1.0, 1.0);
}

}  // namespace gp::render
