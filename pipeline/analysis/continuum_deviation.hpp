#pragma once
// The response length l* against each realisation's own continuum response (docs/jamming.md,
// "The response length against the source's own continuum field").
//
// Each realisation's displacement u is compared with the isotropic-elastic continuum's field of
// its own source's force dipole in the same periodic box, u_c = a U_a + b U_b
// (dipole_continuum.hpp: U_a, U_b the transverse and longitudinal basis fields, a = 1/G and
// b = 1/(lambda + 2G) the compliances). The random orientation and anisotropy of a one-particle
// source's dipole are then in u_c, so what is left, u - u_c, is the medium's own disorder.
//
//   compliances  (a, b) by linear least squares of the pooled realisations' u on a U_a + b U_b
//                over the particles with r in the fit window [r_min, r_max)
//   ratio        E_k = sqrt( sum |u - u_c|^2 / sum |u_c|^2 ) over the particles of shell k of
//                every realisation picked (pooled)
//   l*           the distance beyond which E stays below a threshold (1 by default), by the
//                crossing rule of the displacement-fluctuation measure (last_crossing)
//
// E is dimensionless and independent of the source's amplitude. E < 1: the packing's response
// is closer to the continuum's than the continuum's own size; E > 1: the disorder dominates.
#include <cmath>
#include <cstddef>
#include <vector>

#include "analysis/displacement_fluctuation.hpp"

namespace gp::analysis {

// One realisation, the source's particles and the rattlers left out by the caller.
struct ContinuumSample {
  std::vector<double> offset;        // 3n: x_i - x_source, minimum image, d
  std::vector<double> displacement;  // 3n: u_i, d
  std::vector<double> transverse;    // 3n: U_a at the particles, d per unit a
  std::vector<double> longitudinal;  // 3n: U_b at the particles, d per unit b
};

struct Compliances {
  double transverse = NAN;    // a = 1/G
  double longitudinal = NAN;  // b = 1/(lambda + 2G)
};

struct ElasticModuli {
  double shear = NAN;    // G = 1/a
  double bulk = NAN;     // B = lambda + 2G/3 = 1/b - 4/(3a)
  double poisson = NAN;  // nu = lambda / (2 (lambda + G))
};

// (a, b) over the picked realisations (indices, repetitions allowed: the bootstrap's resamples)
// and the particles with r in [r_min, r_max). Throws AnalysisError for an empty pick, an index
// out of range, fields of mismatched sizes, a non-finite value, an empty window or a singular
// fit (fewer than two independent basis values in it).
Compliances fit_compliances(const std::vector<ContinuumSample>& all, const std::vector<std::size_t>& pick, double r_min,
                            double r_max);

// The moduli of the compliances (units: the inverse of theirs). Throws AnalysisError unless
// a > 0 and b > 0 (a medium that resists shear and compression).
ElasticModuli elastic_moduli(const Compliances& c);

struct ContinuumDeviation {
  std::vector<double> r;             // shell centres, d
  std::vector<double> ratio;         // E_k; +inf where u_c vanishes in the shell
  std::vector<std::size_t> samples;  // particles in the shell, over the realisations
};

// E(r) of the picked realisations in whole shells of the grid (ShellGrid of the displacement
// fluctuation), the shells with at least min_shell_samples particles. Throws as fit_compliances
// and for a bad grid or no shell with enough particles.
ContinuumDeviation continuum_deviation(const std::vector<ContinuumSample>& all, const std::vector<std::size_t>& pick,
                                       const ShellGrid& shells, const Compliances& c);

// E of one realisation over its particles with r in [r_lo, r_hi); NaN when it has none there.
double sample_deviation(const ContinuumSample& s, double r_lo, double r_hi, const Compliances& c);

// l*: last_crossing of E below threshold (NaN: "> r_max" when the last shell is at or above it,
// "< first shell" when every shell is below it).
double deviation_length(const ContinuumDeviation& e, double threshold = 1.0);

}  // namespace gp::analysis
