#include "analysis/convection_wave.hpp"

#include <cmath>
#include <numbers>

#include "analysis/error.hpp"

namespace gp::analysis {

ConvectionWaveGradient convection_wave_gradient(double r, double h, double amplitude, double c_prime, double omega,
                                                double kernel_width) {
  if (!(std::isfinite(r) && std::isfinite(h) && std::isfinite(amplitude) && std::isfinite(c_prime) &&
        std::isfinite(omega) && std::isfinite(kernel_width)))
    throw AnalysisError("convection-wave profile: non-finite argument");
  if (!(h > 0.0) || omega == 0.0 || amplitude == 0.0 || kernel_width < 0.0)
    throw AnalysisError("convection-wave profile: needs h > 0, omega != 0, A != 0 and kernel width >= 0");

  const double q = omega * omega * h * h;                // variance of each model Gaussian, d^2
  const double s2 = q + kernel_width * kernel_width;     // after the smoothing, d^2
  const double P = q * s2;                               // (omega h s)^2
  const double norm = amplitude / (2.0 * std::pow(2.0 * std::numbers::pi, 1.5) * std::sqrt(P));
  const double dm = r - c_prime * h;  // Delta_-
  const double dp = r + c_prime * h;  // Delta_+
  const double gm = std::exp(-dm * dm / (2.0 * s2));
  const double gp = std::exp(-dp * dp / (2.0 * s2));

  ConvectionWaveGradient g;
  g.value = norm * (gm + gp);
  // d(Delta_-^2)/dc' = -2 h Delta_-, d(Delta_+^2)/dc' = +2 h Delta_+.
  g.d_c_prime = norm * h / s2 * (dm * gm - dp * gp);
  // dq/domega = 2 omega h^2; the prefactor goes as P^{-1/2}, dP/dq = 2 q + w^2; each exponent's
  // argument as 1 / s2, ds2/dq = 1.
  const double dq = 2.0 * omega * h * h;
  g.d_omega = -0.5 * g.value * (2.0 * q + kernel_width * kernel_width) / P * dq +
              norm * dq / (2.0 * s2 * s2) * (dm * dm * gm + dp * dp * gp);
  g.d_amplitude = g.value / amplitude;
  return g;
}

double convection_wave_stress(double r, double h, double amplitude, double c_prime, double omega,
                              double kernel_width) {
  return convection_wave_gradient(r, h, amplitude, c_prime, omega, kernel_width).value;
}

}  // namespace gp::analysis
