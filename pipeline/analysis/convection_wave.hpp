#pragma once
// The convection-wave (CW) profile in 3D, the paper's Eq. (2) as fixed by docs/protocol.md:
//
//   sigma(r, h) = A / (2 (2 pi)^{3/2} omega^2 h^2)
//                 * (exp(-(r - c'h)^2 / (2 omega^2 h^2)) + exp(-(r + c'h)^2 / (2 omega^2 h^2)))
//
// r: signed in-plane distance from the source axis along a central cut (d); the profile is even
// in r, so an azimuthal distance r >= 0 works too. h: depth below the source (d), > 0.
// c' (dimensionless): the peaks sit at r = +-c'h. omega (dimensionless): each peak is a Gaussian
// of standard deviation omega h, so the peak FWHM is 2 sqrt(2 ln 2) omega h (the paper's "W =
// omega h" is the scaling, not the prefactor). A: amplitude in k d; the paper's normalisation is
// A = F = k delta_d / 2 (source_force.hpp). Result: normal stress in k/d.
//
// Smoothed form: a profile coarse-grained along r by a normalised Gaussian of standard
// deviation w (kernels/stress/profiles.hpp) samples the convolution of the form with it, which
// is the same form with each Gaussian of variance s^2 = omega^2 h^2 + w^2 and the prefactor
// multiplied by omega h / s:
//
//   sigma_w(r, h) = A / (2 (2 pi)^{3/2} omega h s) (exp(-(r - c'h)^2 / (2 s^2)) + ...).
//
// Fitting sigma_w with the profile's own w gives the unsmoothed c', omega and A (exactly for a
// uniform particle density along the cut). kernel_width = 0 is the form itself.

namespace gp::analysis {

struct ConvectionWaveGradient {
  double value = 0.0;        // sigma, k/d
  double d_c_prime = 0.0;    // d sigma / d c'
  double d_omega = 0.0;      // d sigma / d omega
  double d_amplitude = 0.0;  // d sigma / d A = sigma / A
};

// Throws AnalysisError unless h > 0, omega != 0, A != 0 and kernel_width >= 0 (all finite).
double convection_wave_stress(double r, double h, double amplitude, double c_prime, double omega,
                              double kernel_width = 0.0);

// The value and its analytic partial derivatives, for the Levenberg-Marquardt Jacobian.
ConvectionWaveGradient convection_wave_gradient(double r, double h, double amplitude, double c_prime, double omega,
                                                double kernel_width = 0.0);

}  // namespace gp::analysis
