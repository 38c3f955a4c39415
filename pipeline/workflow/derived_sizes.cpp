#include "workflow/derived_sizes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kernels/core/format.hpp"

namespace gp {
namespace {

std::string gib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  return buf;
}

}  // namespace

MapSizes map_sizes(double pixel, double L) {
  const double K = std::floor(L / (2 * pixel) + 0.5);  // stress_maps.cpp: half_count
  return {(2 * K + 1) * (2 * K + 1), (2 * K + 1) * (K + 1)};
}

void check_response_sizes(const ResponseSpec& spec, const std::vector<double>& box_sides,
                          const std::function<Origin(std::string_view key)>& origin_of) {
  if (box_sides.empty()) return;
  const double largest_L = *std::max_element(box_sides.begin(), box_sides.end());
  const MapSizes largest = map_sizes(spec.pixel, largest_L);
  if (largest.face_pixels > max_map_pixels)
    origin_of("stress.pixel")
        .fail("= " + format_number(spec.pixel) + " gives face maps of " + format_number(largest.face_pixels) +
              " pixels (L = " + format_number(largest_L) + "), above the limit of " + format_number(max_map_pixels) +
              " per map");

  const double runs = static_cast<double>(spec.methods.size() * spec.amplitudes().size());
  const double maps_per_run = 7.0 * static_cast<double>(spec.depths.size());
  double bytes = 0;
  for (double L : box_sides) {
    const MapSizes m = map_sizes(spec.pixel, L);
    bytes += runs * (maps_per_run * m.face_pixels + m.side_pixels) * 2 * sizeof(double);
  }
  if (bytes > map_memory_budget)
    origin_of("stress.pixel")
        .fail("= " + format_number(spec.pixel) + ": the maps the realisations keep until the ensemble take " +
              gib(bytes) + " (" + std::to_string(box_sides.size()) + " realisations x " + format_number(runs) +
              " runs x " + format_number(maps_per_run + 1) + " maps), above the budget of " + gib(map_memory_budget) +
              "; use a larger pixel or fewer realisations, amplitudes or depths");
}

}  // namespace gp
