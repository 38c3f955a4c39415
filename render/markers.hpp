#pragma once
// Plot markers drawn as vector shapes of a fixed printed size (not glyphs of a font, so each
// sits exactly on its point), filled with the series colour (thin black outline) or open (a
// hollow coloured outline, 1.3 times larger, so a filled marker on the same point shows inside
// it), inside the current PLplot window of a Frame.
#include "render/axes.hpp"
#include "render/image.hpp"

namespace gp::render {

enum class Marker { none, circle, square, diamond, triangle_up, triangle_down, plus, cross };

// Draws marker m of width size_mm centred on data point (x, y) of the frame (whose window is
// current, draw_frame). plus and cross are strokes and ignore `open`.
void draw_marker(const Frame& frame, Marker m, bool open, Rgb colour, double x, double y, double size_mm);

// The same centred on a page position (mm), for legends.
void draw_marker_at(const Page& page, Marker m, bool open, Rgb colour, double x_mm, double y_mm, double size_mm);

}  // namespace gp::render
