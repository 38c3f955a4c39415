#pragma once
// A model of known shape and free amplitude fitted to a profile: the Boussinesq and
// centre-of-dilatation comparisons (boussinesq.hpp, dilatation_centre.hpp). Linear least
// squares in the one parameter, unweighted on the profile's samples:
//
//   A = sum y m / sum m^2,   R^2 = 1 - sum (y - A m)^2 / sum (y - mean y)^2,
//
// m the model for unit amplitude. R^2 is the fraction of the profile's variance about its mean
// the model explains; it can be negative (worse than a constant), never above 1.
#include <cmath>
#include <vector>

#include "analysis/profile.hpp"

namespace gp::analysis {

struct AmplitudeFit {
  double amplitude = NAN;        // A, in units of the unit-amplitude model
  double amplitude_error = NAN;  // standard error, sqrt(s^2 / sum m^2), s^2 = SS_res / (n - 1)
  double r_squared = NAN;
};

// model: the unit-amplitude prediction at data.x. Throws AnalysisError for a bad profile
// (fewer than 3 samples), a size mismatch, a model that vanishes everywhere, or flat data.
AmplitudeFit fit_amplitude(const Profile& data, const std::vector<double>& model);

}  // namespace gp::analysis
