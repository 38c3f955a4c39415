#include "render/text_metrics.hpp"

#include <cairo.h>

#include <mutex>
#include <string>

#include "render/render_error.hpp"

namespace gp::render {
namespace {

// PLplot's super- and subscripts are drawn at 0.75 of the size of the level below.
constexpr double kScriptScale = 0.75;

}  // namespace

double text_width_mm(std::string_view text, double points) {
  static std::mutex mutex;
  static cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  static cairo_t* cairo = [] {
    cairo_t* c = cairo_create(surface);
    cairo_select_font_face(c, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    // Unhinted metrics: advances scale with the font size instead of snapping to whole device
    // units of this 1-pixel surface (which made 8 pt text 12 % wider than half of 16 pt text).
    cairo_font_options_t* options = cairo_font_options_create();
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
    cairo_set_font_options(c, options);
    cairo_font_options_destroy(options);
    return c;
  }();
  const std::lock_guard<std::mutex> lock(mutex);
  double width_pt = 0;
  int level = 0;
  std::string run;
  const auto flush = [&] {
    if (run.empty()) return;
    double scale = 1.0;
    for (int k = 0; k < (level < 0 ? -level : level); ++k) scale *= kScriptScale;
    cairo_set_font_size(cairo, points * scale);
    cairo_text_extents_t extents;
    cairo_text_extents(cairo, run.c_str(), &extents);
    width_pt += extents.x_advance;
    run.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '#') {
      run += text[i];
      continue;
    }
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    ++i;
    if (next == '#') {
      run += '#';
    } else if (next == 'u' || next == 'd') {
      flush();
      level += next == 'u' ? 1 : -1;
    } else {
      throw RenderError("text_width_mm: unsupported PLplot escape '#" + std::string(1, next) + "' in \"" +
                        std::string(text) + "\"");
    }
  }
  flush();
  return width_pt * 25.4 / 72.0;
}

}  // namespace gp::render
