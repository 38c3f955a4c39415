#pragma once
// The response's length scale l* from its displacement field (docs/jamming.md, "The response
// length l*: definition"): the distance from an inflation source beyond which a single packing's
// displacement response stays close to the disorder-averaged one.
//
// Why displacements: the stress at particle scale carries the contact-force fluctuations,
// which do not average out with distance; the length of Ellenbroek, van Hecke and van Saarloos
// (Phys. Rev. E 80, 061307 (2009)) is where a single packing's linear response stops being
// dominated by its disorder, and the linear response is a displacement field.
//
// The disorder average of the response of a statistically isotropic packing to an isotropic
// inflation is radial, <u>(x) = m(r) r_hat, r = |x - x_s|, and the continuum's centre of
// dilatation has r^2 m(r) = A: the measure works on the rescaled displacement v_i = r_i^2 u_i,
// as the stress profiles work on sigma h^2 / F. (In the fixed periodic box of side L the
// continuum form is r^2 m = A (1 - 4 pi r^3 / (3 L^3)): within 7 % of A for r <= L/4, which
// the shell means below absorb anyway.)
//
// In radial shells [r_min + k dr, r_min + (k + 1) dr) inside r_max (whole shells only), pooling the particles of
// every realisation given:
//   mean        M_k = < v . r_hat >                             the disorder-averaged response
//   fluctuation F_k = sqrt(< |v - M_k r_hat|^2 >)                a packing's departure from it
//   ratio       Q_k = F_k / sqrt(max(0, M_k^2 - F_k^2 / n_k))    the mean's own sampling noise removed
// n_k the particles in shell k. Q is dimensionless and does not depend on the source's
// amplitude or the units of u. Q > 1: a single packing's response is dominated by its disorder
// there; Q < 1: it is continuum-like.
//
// l* (fluctuation_length): the distance beyond which Q stays below a threshold (1 by default)
// out to r_max, linear interpolation between the last shell above it and the next one. The
// last crossing rather than the first, because next to an inflated particle the response is
// radial by construction (its contacts are pushed outward), so Q starts below 1, rises where
// the disorder takes over, and falls again where the continuum does.
#include <cstddef>
#include <vector>

namespace gp::analysis {

// One realisation's response, the source's particles and the rattlers left out by the caller.
struct DisplacementSample {
  std::vector<double> offset;        // 3n: x_i - x_source, minimum image, d
  std::vector<double> displacement;  // 3n: u_i, any unit common to every realisation
};

struct ShellGrid {
  double r_min = 0.5;  // d
  double r_max = 0;    // d, > r_min (L/4 in docs/jamming.md)
  double width = 0.5;  // dr, d
};

// Shells with at least min_shell_samples particles over the realisations, ascending in r.
inline constexpr std::size_t min_shell_samples = 10;

struct RadialFluctuation {
  std::vector<double> r;            // shell centres, d
  std::vector<double> mean;         // M_k, unit of u times d^2
  std::vector<double> fluctuation;  // F_k, same unit
  std::vector<double> ratio;        // Q_k; +inf where the mean is within its sampling noise
  std::vector<std::size_t> samples; // n_k
};

// Q(r) of the realisations `pick` of `all` (indices, repetitions allowed: the bootstrap's
// resamples). Throws AnalysisError for an empty pick, an index out of range, offset and
// displacement of different sizes or not multiples of 3, a non-finite value, a bad grid
// (r_min < 0, width <= 0, r_max < r_min + width) or no shell with min_shell_samples particles.
RadialFluctuation radial_fluctuation(const std::vector<DisplacementSample>& all, const std::vector<std::size_t>& pick,
                                     const ShellGrid& shells);
// The same over every realisation of `all`.
RadialFluctuation radial_fluctuation(const std::vector<DisplacementSample>& all, const ShellGrid& shells);

// l*: the distance beyond which ratio stays below threshold up to the last shell (linear
// interpolation between the last shell above it and the next). NaN when the last shell is at
// or above it (l* beyond r_max) or every shell is below it (l* below the first shell): the
// crossing is outside the measured range, said rather than clamped. Throws AnalysisError for
// mismatched sizes, no shells or threshold <= 0.
double fluctuation_length(const RadialFluctuation& f, double threshold = 1.0);

// The crossing rule of fluctuation_length on any ratio per shell (r ascending): the distance
// beyond which ratio stays below threshold, NaN when the crossing is outside the range. Shared
// with continuum_deviation.hpp's deviation_length. Throws AnalysisError for no shells,
// mismatched sizes or threshold <= 0.
double last_crossing(const std::vector<double>& r, const std::vector<double>& ratio, double threshold);

}  // namespace gp::analysis
