#pragma once
// An 8-bit RGBA raster held on the CPU: what the GL backends read back and what PNG files
// hold. Figures are composed on a page (page.hpp), not on this raster.
//
// Conventions: pixel (x, y) has x to the right and y DOWNWARDS, row 0 is the top row, as in a
// PNG file. pixels holds width * height * 4 bytes, row-major, R G B A per pixel.
#include <cstdint>
#include <vector>

namespace gp::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};

struct ImageRGBA {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  ImageRGBA() = default;
  // An opaque image filled with one colour; throws RenderError unless width, height > 0.
  ImageRGBA(int width, int height, Rgb fill = kWhite);

  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
  }
  Rgb rgb(int x, int y) const {
    const std::uint8_t* p = at(x, y);
    return {p[0], p[1], p[2]};
  }
  // Sets an opaque pixel; points outside the image are ignored (clipping).
  void set(int x, int y, Rgb c);
};

}  // namespace gp::render
