#include "render/image.hpp"

#include <string>

#include "render/render_error.hpp"

namespace gp::render {

ImageRGBA::ImageRGBA(int w, int h, Rgb fill) : width(w), height(h) {
  if (w <= 0 || h <= 0) {
    throw RenderError("ImageRGBA: size must be positive, got " + std::to_string(w) + " x " +
                      std::to_string(h));
  }
  pixels.resize(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t i = 0; i < pixels.size(); i += 4) {
    pixels[i] = fill.r;
    pixels[i + 1] = fill.g;
    pixels[i + 2] = fill.b;
    pixels[i + 3] = 255;
  }
}

void ImageRGBA::set(int x, int y, Rgb c) {
  if (!contains(x, y)) return;
  std::uint8_t* p = at(x, y);
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = 255;
}

}  // namespace gp::render
