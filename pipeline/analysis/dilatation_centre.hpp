#pragma once
// The isotropic-elastic reference for an inflation source: a centre of dilatation (three
// orthogonal force dipoles of moment D each) in an infinite isotropic medium. Its normal stress
// on a plane at depth h, compression positive, at in-plane distance r from the axis:
//
//   sigma_zz(r, h) = M (2 h^2 - r^2) / (4 pi (r^2 + h^2)^{5/2}),   M = D (1 - 2 nu) / (1 - nu)
//
// (derivation in docs/analysis.md, "Centre of dilatation"): compressive on the axis
// (M / (2 pi h^3)), tensile beyond r = sqrt(2) h, and zero net force through every plane, as
// the plane sum rule's infinite-medium limit requires. M (k d^2 = force times length) is fitted
// (amplitude_fit.hpp) and reported as M / F, a length in d.
#include <vector>

#include "analysis/profile.hpp"

namespace gp::analysis {

// Throws AnalysisError unless h > 0 and all arguments are finite. strength M in k d^2.
double dilatation_centre_stress(double r, double h, double strength);

// The prediction along a central cut at the profile's x, depth h, for strength M; no error.
Profile dilatation_centre_profile(const std::vector<double>& x, double h, double strength);

}  // namespace gp::analysis
