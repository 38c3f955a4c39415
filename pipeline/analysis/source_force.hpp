#pragma once
// The force scale of the perturbation (docs/protocol.md, "Perturb"): growing the source diameter by
// delta_d compresses each of its contacts by delta_d / 2, so F = k delta_d / 2. Boussinesq and
// convection-wave predictions are normalised by this F; defined once here so that every caller
// uses the same convention.

namespace gp::analysis {

// delta_d in d, k in k (spring stiffness); returns F in k d.
constexpr double source_force(double delta_d, double k = 1.0) {
  return 0.5 * k * delta_d;
}

}  // namespace gp::analysis
