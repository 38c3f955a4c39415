#pragma once
// The Boussinesq solution for a point force F on an isotropic elastic half space (paper Eq. 1):
// the normal stress at depth h (d) and in-plane distance r (d) from the force axis,
//
//   sigma = (3 F / (2 pi)) h^3 / (h^2 + r^2)^{5/2}     (k/d for F in k d),
//
// whose integral over the plane (2 pi r dr) is F at every depth. The paper compares it with the
// most disordered packing (Fig. 7), with F = k delta_d / 2 (source_force.hpp). No plane of a
// periodic box carries F for an inflated source (the plane sum rule, docs/analysis.md), so the
// comparison fits the amplitude (amplitude_fit.hpp) and reports it against F.
#include <optional>
#include <vector>

#include "analysis/profile.hpp"

namespace gp::analysis {

// Throws AnalysisError unless h > 0 and all arguments are finite.
double boussinesq_stress(double r, double h, double force);

// Periodic images of the source in the simulation cube of side L: image (i, j, n) sits at
// in-plane offset (i L, j L) and at depth offset n L, i.e. at distance |h + n L| from the plane
// (the dilated source pushes both ways along the depth axis, so an image above or below the plane
// compresses it alike). All images with max(|i|, |j|, |n|) <= shells are summed.
// The sum does NOT converge as shells grows: every image delivers F through the infinite plane,
// and the number of images per in-plane cell grows like 2 shells + 1. It estimates the effect of
// the nearest images only; shells = 0 is the single source.
struct PeriodicImages {
  double box_side = 0.0;  // L, d; the depth must satisfy 0 < h <= L / 2
  int shells = 1;
};

// The stress at in-plane position (x, y) relative to the source axis (d), depth h, summed over
// the images. Throws AnalysisError for h outside (0, L/2], L <= 0 or shells < 0.
double boussinesq_stress_periodic(double x, double y, double h, double force,
                                  const PeriodicImages& images);

// The prediction along a central cut (y = 0) at the profile's x, depth h: the single source, or
// with images. Returns a Profile on the same x with no error.
Profile boussinesq_profile(const std::vector<double>& x, double h, double force,
                           const std::optional<PeriodicImages>& images = std::nullopt);

}  // namespace gp::analysis
