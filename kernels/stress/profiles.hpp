#pragma once
// One-dimensional profiles of a stress map (PROTOCOL.md "Profiles and fits"; docs/maps.md).
//
// Both reductions pool pixels by their weights, sum(W v) / sum(W), so a profile point is the
// volume-weighted mean over the particles (or Gaussian weight) behind those pixels, exactly as
// if they had been binned together. Pixels with zero weight (NaN value) are skipped; a point
// with no weight is NaN. Units: x in d, value in the map's unit (k/d, or h^2/F after rescale).
#include <vector>

#include "kernels/stress/stress_maps.hpp"

namespace gp {

struct Profile1D {
  std::vector<double> x;       // ascending, d
  std::vector<double> value;   // NaN where weight == 0
  std::vector<double> weight;  // summed pixel weights behind each point
};

// sigma(u): the rows whose centre satisfies |v| < strip/2 (strictly; PROTOCOL default strip
// 1 d), pooled per column; x = column centres. Rows are whole: with centres at multiples of
// the pixel p, the cut covers the 2m+1 rows |k| p < strip/2, a band of width (2m+1) p.
Profile1D central_cut(const StressMap& map, double strip);

// sigma(r): pixels pooled by their centre's radius r = sqrt(u^2 + v^2) into rings
// [k bin, (k+1) bin); x = ring mid-radius (k + 1/2) bin. Only complete rings are kept: those
// inside the largest circle about (0, 0) that fits in the grid.
Profile1D azimuthal_mean(const StressMap& map, double bin);

// The rescaled profile of PROTOCOL.md: value *= h^2 / F, h the depth (d), F the source force
// (k d, F = k delta_d / 2 > 0). Weights are unchanged.
void rescale(Profile1D& profile, double h, double F);

}  // namespace gp
