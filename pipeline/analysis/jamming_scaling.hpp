#pragma once
// Scaling near jamming (docs/jamming.md): the jamming point phi_J of a protocol from the
// pressure, and the power laws of Delta z = z_nr - 6 and of the pressure p against phi - phi_J
// (expected for Hookean contacts: exponents 1/2 and 1), with intervals from a bootstrap over
// realisations.
//
// phi_J: the line p = b (phi - phi_J) through the ensemble-mean pressures at the `points`
// lowest volume fractions (unweighted least squares), phi_J = -intercept / slope. The power
// laws: fit_power_law (fits.hpp) of the ensemble means, weighted by their standard errors,
// against phi - phi_J at every volume fraction above phi_J; exponents tested against 1/2 and 1
// with the t distribution of the fit's degrees of freedom (test_exponent).
// Bootstrap (bootstrap.hpp) over realisation numbers r: realisation r has the same seed, so the
// same start in box units, at every phi (kernels/generation/random_packing.hpp), which makes
// it one sample path through the volume fractions; a resample takes the drawn r at every phi
// (those that are jammed there), then refits phi_J and both power laws, so the intervals carry
// phi_J's uncertainty and the correlation between volume fractions into the exponents. A
// resample whose fit is undefined (fewer than 2 distinct jammed draws at a phi, a volume
// fraction at or below its phi_J, a non-positive slope) counts as undefined.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "analysis/bootstrap.hpp"
#include "analysis/fits.hpp"

namespace gp::analysis {

// Per realisation number r (the same count at every phi): NaN where it did not jam.
struct PhiSamples {
  double phi = 0;
  std::vector<double> delta_z;   // z_nr - 6
  std::vector<double> pressure;  // k/d
};

struct JammingScaling {
  double phi_j = 0;
  Interval phi_j_interval;
  std::size_t phi_j_points = 0;
  PowerLawFit delta_z, pressure;           // against phi - phi_J
  Interval delta_z_exponent, pressure_exponent;
  ExponentTest delta_z_half, pressure_one;  // against 1/2 and 1
};

// Throws AnalysisError for fewer than 3 volume fractions (each with at least 2 jammed
// realisations), realisation counts that differ, points < 3 (a line with a degree of freedom)
// or > their number, phi not
// strictly ascending, or a non-positive fitted slope.
JammingScaling fit_jamming_scaling(const std::vector<PhiSamples>& data, std::size_t points, std::size_t resamples,
                                   std::uint64_t seed);

}  // namespace gp::analysis
