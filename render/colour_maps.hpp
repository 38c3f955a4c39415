#pragma once
// The named colour maps of the stress maps, and how they become PLplot's cmap1 (the colour
// table that plimagefr, plcolorbar and plcol1 draw with), so that a value has one colour in
// the map, in the per-particle rendering and in the colour bar.
//
// Every map is a list of equally spaced stops interpolated linearly in sRGB; use_as_cmap1
// loads that interpolation, sampled at kCmap1Size points, as PLplot's cmap1. Maps:
//  - "rdbu" (default for signed stress): ColorBrewer RdBu, diverging and colour-blind safe,
//    blue for negative (tension), near-white at zero, red for positive (compression);
//  - "puor": ColorBrewer PuOr, diverging, orange negative, purple positive;
//  - "cividis": blue to yellow with rising lightness (Nunez et al., PLoS ONE 13, e0199239,
//    2018), sequential and legible with every colour-vision deficiency, for magnitudes;
//  - "gray": the paper's shading, white at the low end, black at the high end (darker = larger).
// A diverging map is drawn on a range symmetric about zero, so zero sits at its centre.
// no_data, the colour of an empty pixel or of the gaps between particles, is a neutral that the
// map itself never takes (a test checks its distance from every colour of the map).
#include <string>
#include <string_view>
#include <vector>

#include "render/image.hpp"

namespace gp::render {

struct ColourMap {
  std::string name;
  bool diverging = false;
  std::vector<Rgb> stops;  // at t = 0, 1/(n-1), ..., 1
  Rgb no_data;
};

// Throws RenderError("unknown colour map 'X'; choose one of: rdbu, puor, cividis, gray").
const ColourMap& colour_map(std::string_view name);
std::vector<std::string> colour_map_names();  // default first

// The colour at t in [0, 1] (clamped), interpolated between the stops and rounded.
Rgb colour_at(const ColourMap& map, double t);

// The number of entries of the cmap1 table use_as_cmap1 loads; entry k is
// colour_at(k / (kCmap1Size - 1)).
inline constexpr int kCmap1Size = 256;
// Loads the map as cmap1 of the current PLplot stream.
void use_as_cmap1(const ColourMap& map);

}  // namespace gp::render
