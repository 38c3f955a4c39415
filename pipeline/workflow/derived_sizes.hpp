#pragma once
// What a response will allocate, computed from its parameters before any work: a face map
// (2K + 1)^2 pixels with K = floor(L / (2 pixel) + 1/2), and the maps every realisation keeps until the
// ensemble (per run: 7 maps per depth and one side view, value and weight, 8 bytes each). An
// absurd size stops the run with exit 2 naming the key and the size, instead of an integer
// overflow or a bad_alloc after the relaxation (workflows/README.md, "Limits").
#include <functional>
#include <string_view>
#include <vector>

#include "workflow/parameters.hpp"

namespace gp {

inline constexpr double max_map_pixels = 1e8;      // per face map
inline constexpr double map_memory_budget = 8.0 * 1024 * 1024 * 1024;  // bytes, all realisations' maps

// What the map and profile kernels allocate for one packing of box side L (in doubles, so that
// an absurd pixel cannot overflow the count that rejects it).
struct MapSizes {
  double face_pixels = 0;  // (2K + 1)^2 per face map
  double side_pixels = 0;  // (2K + 1)(K + 1) per side view
};
MapSizes map_sizes(double pixel, double L);

// Checks the response of `spec` for packings of the given box sides (one per realisation);
// `origin_of(key)` says where a key was given, for the message. Throws WorkflowError.
void check_response_sizes(const ResponseSpec& spec, const std::vector<double>& box_sides,
                          const std::function<Origin(std::string_view key)>& origin_of);

}  // namespace gp
