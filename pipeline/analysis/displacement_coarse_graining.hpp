#pragma once
// Gaussian coarse-graining of a per-particle displacement field, for the sensitivity of the
// response length l* to the scale at which a packing's response is looked at
// (displacement_fluctuation.hpp, docs/jamming.md). At particle i:
//
//   U_w(x_i) = sum_j g_ij u_j / sum_j g_ij,   g_ij = exp(-|x_j - x_i|^2 / (2 w^2)) for |x_j - x_i| < 3 w
//
// over the particles j marked in `use` (i itself included when marked), separations by the
// minimum image in the periodic cube of side L. A normalised average: a uniform field is kept
// exactly, and w -> 0 gives back u_i.
#include <cstddef>
#include <vector>

namespace gp::analysis {

// positions, displacement: 3N (d; any displacement unit). Returns 3 |at| values, U_w at the
// particles `at` in order. Throws AnalysisError for sizes that do not match, an index out of
// range, width <= 0, box <= 6 width (the 3 w reach would meet its own image) or a particle of
// `at` with no marked particle within reach.
std::vector<double> coarse_grain_displacement(const std::vector<double>& positions,
                                              const std::vector<double>& displacement, const std::vector<bool>& use,
                                              double box, double width, const std::vector<std::size_t>& at);

}  // namespace gp::analysis
