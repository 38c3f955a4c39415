#pragma once
// The response's realisation-to-realisation scatter against its ensemble mean, and the length
// at which the scatter falls below the mean: the stress-based ratio of docs/jamming.md ("The
// response length l*: definition"), kept beside the displacement-based l*.
//
// For n realisations of one profile sampled on a common grid (x_k), with mean m_k and sample
// variance s_k^2 over the realisations at each sample:
//   scatter = sqrt(mean_k s_k^2)                      the typical realisation's deviation
//   signal  = sqrt(max(0, mean_k m_k^2 - scatter^2 / n))  the mean's RMS, less the part of it
//                                                     that is the mean's own sampling noise
//   ratio   = scatter / signal
// A sample where any realisation is NaN (no particle within reach) is left out. Near jamming
// the disorder dominates a response below a length l* ~ 1 / Delta z (Ellenbroek, van Hecke and
// van Saarloos 2006): ratio > 1 at scales below it, < 1 above.
#include <cstddef>
#include <vector>

namespace gp::analysis {

struct ScatterRatio {
  double signal = 0;   // unit of the profiles
  double scatter = 0;  // unit of the profiles
  double ratio = 0;    // scatter / signal; +inf when the signal is 0
  std::size_t samples = 0;  // grid points used
};

// profiles[r] = realisation r's values on the common grid. Throws AnalysisError for fewer than
// 2 realisations, profiles of different lengths, or no sample defined in every realisation.
ScatterRatio scatter_ratio(const std::vector<std::vector<double>>& profiles);

// The first scale at which ratio falls to 1: linear interpolation between the last scale
// above 1 and the first at or below it (scales strictly ascending). NaN when the ratio never
// gets to 1 or is already at or below 1 at the first scale (the crossing is then outside the
// measured range; say so rather than clamp). Throws AnalysisError for mismatched sizes.
double scale_where_ratio_reaches_one(const std::vector<double>& scales, const std::vector<double>& ratio);

}  // namespace gp::analysis
