#pragma once
// One figure page, drawn once per output format through PLplot's extcairo device on a cairo
// surface that this file makes: an image surface for PNG (at png_dpi, text and lines scaled
// with it), a PDF or an SVG surface (vector, the page at its print size). The drawing code is
// the same for every format: PLplot's device units are points (1/72 inch) on all of them, and
// layouts are computed in millimetres of the printed page, so a figure keeps its proportions
// and its font sizes in every format.
//
// Every file is written atomically (atomic_file.hpp). PNGs carry the metadata as tEXt chunks;
// PDFs as document information (Title = "figure", Subject = "parameters", Creator =
// "Software", Keywords = "workflow"); SVG has none.
//
// PLplot keeps process-global state, so pages are drawn one at a time (a mutex); a PLplot abort
// while drawing becomes a RenderError.
#include <cairo.h>

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "render/png_writer.hpp"

namespace gp::render {

enum class Format { png, pdf, svg };
std::string extension(Format format);  // "png", "pdf", "svg"
// "png,pdf,svg" (any order, no repeats) -> formats; RenderError naming a bad or repeated entry.
std::vector<Format> parse_formats(std::string_view list);

inline constexpr double kMmPerPoint = 25.4 / 72.0;

struct PageSize {
  double width_mm = 80.0;  // the paper's column is 8 cm
  double height_mm = 60.0;
};

// A rectangle on the page in millimetres, from the page's top-left corner, y downwards.
struct RectMm {
  double x = 0, y = 0, w = 0, h = 0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
};

struct PageOutput {
  std::filesystem::path stem;  // the files are stem + ".png", ".pdf", ".svg"
  std::vector<Format> formats{Format::png, Format::pdf, Format::svg};
  double png_dpi = 300.0;
  PngText text;  // metadata
};

class Page {
 public:
  Page(PageSize size, cairo_t* cairo) : size_(size), cairo_(cairo) {}
  PageSize size() const { return size_; }
  // The page's cairo context, user units points, origin at the top-left corner: for drawing
  // what PLplot cannot (a raster image under the annotations).
  cairo_t* cairo() const { return cairo_; }
  // Makes the rectangle PLplot's viewport (plvpor).
  void viewport(const RectMm& r) const;
  // Makes the whole page the viewport with a window in millimetres, y upwards from the
  // bottom edge: page position (x, y) of RectMm is world (x, height - y).
  void page_window() const;
  // Paints a raster image into the rectangle (scaled, smooth), under what is drawn after.
  void paint_image(const RectMm& where, const ImageRGBA& image) const;

 private:
  PageSize size_;
  cairo_t* cairo_;
};

// Sets PLplot's character height (the font size of every following text) in points.
void set_font_size(double points);

// Draws the page once per format with `draw` (the page's PLplot stream current, the page
// cleared to white) and writes the files; returns their paths in the order of
// output.formats. Throws RenderError for a bad size or dpi, no format, a PLplot abort, or a
// file that cannot be written (nothing of that format is left behind).
std::vector<std::filesystem::path> write_page(const PageOutput& output, PageSize size,
                                              const std::function<void(Page&)>& draw);

}  // namespace gp::render
