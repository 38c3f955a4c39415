#include "render/colour_maps.hpp"

#include <plplot.h>

#include <algorithm>
#include <cmath>

#include "render/render_error.hpp"

namespace gp::render {
namespace {

// ColorBrewer (Brewer, colorbrewer2.org) 11-class RdBu and PuOr, listed from the negative end
// (blue, resp. orange) to the positive end.
const std::vector<Rgb> kRdBu = {{5, 48, 97},     {33, 102, 172},  {67, 147, 195},  {146, 197, 222},
                                {209, 229, 240}, {247, 247, 247}, {253, 219, 199}, {244, 165, 130},
                                {214, 96, 77},   {178, 24, 43},   {103, 0, 31}};
const std::vector<Rgb> kPuOr = {{127, 59, 8},    {179, 88, 6},    {224, 130, 20},  {253, 184, 99},
                                {254, 224, 182}, {247, 247, 247}, {216, 218, 235}, {178, 171, 210},
                                {128, 115, 172}, {84, 39, 136},   {45, 0, 75}};
// cividis sampled at t = 0, 0.2, ..., 1.
const std::vector<Rgb> kCividis = {{0, 34, 78},    {53, 69, 108},   {102, 105, 112},
                                   {148, 142, 119}, {200, 184, 102}, {254, 232, 56}};

const std::vector<ColourMap>& maps() {
  static const std::vector<ColourMap> all = {
      {"rdbu", true, kRdBu, {150, 150, 150}},             // mid grey: the map has no grey
      {"puor", true, kPuOr, {110, 110, 110}},             // darker: PuOr's lilac is near mid grey
      {"cividis", false, kCividis, {255, 255, 255}},      // white: the map's light end is yellow
      {"gray", false, {{255, 255, 255}, {0, 0, 0}}, {235, 200, 140}},  // a pale tan, off the gray axis
  };
  return all;
}

}  // namespace

const ColourMap& colour_map(std::string_view name) {
  for (const ColourMap& m : maps())
    if (m.name == name) return m;
  std::string list;
  for (const std::string& n : colour_map_names()) list += (list.empty() ? "" : ", ") + n;
  throw RenderError("unknown colour map '" + std::string(name) + "'; choose one of: " + list);
}

std::vector<std::string> colour_map_names() {
  std::vector<std::string> names;
  for (const ColourMap& m : maps()) names.push_back(m.name);
  return names;
}

Rgb colour_at(const ColourMap& map, double t) {
  t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  const double position = t * static_cast<double>(map.stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(position), map.stops.size() - 2);
  const double f = position - static_cast<double>(i);
  const Rgb& a = map.stops[i];
  const Rgb& b = map.stops[i + 1];
  const auto mix = [f](std::uint8_t p, std::uint8_t q) {
    return static_cast<std::uint8_t>(std::lround(p + f * (q - p)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

void use_as_cmap1(const ColourMap& map) {
  // The table is filled entry by entry from colour_at (rather than by plscmap1l), so that the
  // colour PLplot draws for entry k is exactly colour_at(k / (size - 1)).
  std::vector<PLINT> r(kCmap1Size), g(kCmap1Size), b(kCmap1Size);
  for (int k = 0; k < kCmap1Size; ++k) {
    const Rgb c = colour_at(map, static_cast<double>(k) / (kCmap1Size - 1));
    r[k] = c.r;
    g[k] = c.g;
    b[k] = c.b;
  }
  plscmap1n(kCmap1Size);
  plscmap1(r.data(), g.data(), b.data(), kCmap1Size);
}

}  // namespace gp::render
