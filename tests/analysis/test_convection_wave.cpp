#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "analysis/convection_wave.hpp"
#include "analysis/error.hpp"

namespace gp::analysis {
namespace {

TEST(ConvectionWave, ValueMatchesTheFormulaAtAPoint) {
  // r = c'h exactly: the "-" Gaussian is 1, the "+" one exp(-(2 c'h)^2 / (2 omega^2 h^2)).
  const double F = 5e-5, h = 3 * std::sqrt(2.0), c = 0.9, w = 0.25;
  const double s2 = w * w * h * h;
  const double expected = F / (2 * std::pow(2 * std::numbers::pi, 1.5) * s2) *
                          (1.0 + std::exp(-4 * c * c * h * h / (2 * s2)));
  EXPECT_NEAR(convection_wave_stress(c * h, h, F, c, w), expected, 1e-15 * expected);
  // Even in r, c' and omega.
  EXPECT_DOUBLE_EQ(convection_wave_stress(-1.7, h, F, c, w),
                   convection_wave_stress(1.7, h, F, c, w));
  EXPECT_DOUBLE_EQ(convection_wave_stress(1.7, h, F, -c, -w),
                   convection_wave_stress(1.7, h, F, c, w));
}

TEST(ConvectionWave, AnalyticDerivativesMatchCentralDifferences) {
  const double F = 1.0, h = 5 * std::sqrt(2.0), c = 0.8, w = 0.3;
  const double e = 1e-6;
  for (double r : {-9.0, -5.5, -1.0, 0.0, 2.3, 5.7, 8.0}) {
    const ConvectionWaveGradient g = convection_wave_gradient(r, h, F, c, w);
    const double dc =
        (convection_wave_stress(r, h, F, c + e, w) - convection_wave_stress(r, h, F, c - e, w)) /
        (2 * e);
    const double dw =
        (convection_wave_stress(r, h, F, c, w + e) - convection_wave_stress(r, h, F, c, w - e)) /
        (2 * e);
    const double dA =
        (convection_wave_stress(r, h, F + e, c, w) - convection_wave_stress(r, h, F - e, c, w)) /
        (2 * e);
    const double scale = std::abs(g.value) / w;  // derivative scale, for a relative tolerance
    EXPECT_NEAR(g.d_c_prime, dc, 1e-7 * scale) << "r = " << r;
    EXPECT_NEAR(g.d_omega, dw, 1e-7 * scale) << "r = " << r;
    EXPECT_NEAR(g.d_amplitude, dA, 1e-7 * g.value / F) << "r = " << r;
  }
}

TEST(ConvectionWave, SmoothedDerivativesMatchCentralDifferences) {
  const double F = 1.0, h = 3 * std::sqrt(2.0), c = 0.8, w = 0.3, k = 0.75;
  const double e = 1e-6;
  for (double r : {-6.0, -3.4, 0.0, 1.1, 3.0, 7.5}) {
    const ConvectionWaveGradient g = convection_wave_gradient(r, h, F, c, w, k);
    auto at = [&](double cc, double ww) { return convection_wave_stress(r, h, F, cc, ww, k); };
    const double scale = std::abs(g.value) / w;
    EXPECT_NEAR(g.d_c_prime, (at(c + e, w) - at(c - e, w)) / (2 * e), 1e-7 * scale) << "r = " << r;
    EXPECT_NEAR(g.d_omega, (at(c, w + e) - at(c, w - e)) / (2 * e), 1e-7 * scale) << "r = " << r;
  }
}

// The smoothed form is the convolution of the form with a normalised Gaussian of width w along
// r: compared with that convolution done by quadrature (Simpson, 6000 panels over +-8 w).
TEST(ConvectionWave, SmoothedFormIsTheConvolutionWithTheKernel) {
  const double F = 1.0, h = 2 * std::sqrt(2.0), c = 0.9, om = 0.3, k = 0.75;
  for (double r : {-4.0, -2.5, 0.0, 0.7, 2.5, 5.0}) {
    const int n = 6000;
    const double a = -8 * k, step = 16 * k / n;
    auto integrand = [&](double t) {
      return convection_wave_stress(r - t, h, F, c, om) * std::exp(-t * t / (2 * k * k)) / (std::sqrt(2 * std::acos(-1.0)) * k);
    };
    double sum = integrand(a) + integrand(a + n * step);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * integrand(a + i * step);
    const double conv = sum * step / 3;
    EXPECT_NEAR(convection_wave_stress(r, h, F, c, om, k), conv, 1e-10 * convection_wave_stress(c * h, h, F, c, om)) << r;
  }
}

TEST(ConvectionWave, PaperNormalisationCarriesFOverRootTwoPiAtZeroSpeed) {
  // With c' = 0 the two Gaussians coincide and int sigma 2 pi r dr = 4 pi (omega h)^2 times the
  // prefactor = F / sqrt(2 pi): the paper's prefactor is not a force normalisation (docs).
  // Simpson on [0, 20 omega h] with 2000 panels: truncation and quadrature error < 1e-12.
  const double F = 1.0, h = 3 * std::sqrt(2.0), w = 0.3, R = 20 * w * h;
  const int n = 2000;
  const double step = R / n;
  auto integrand = [&](double r) {
    return convection_wave_stress(r, h, F, 0.0, w) * 2 * std::numbers::pi * r;
  };
  double sum = integrand(0.0) + integrand(R);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * integrand(i * step);
  EXPECT_NEAR(sum * step / 3, F / std::sqrt(2 * std::numbers::pi), 1e-10);
}

TEST(ConvectionWave, RejectsArgumentsOutsideTheModel) {
  EXPECT_THROW(convection_wave_stress(1.0, 0.0, 1.0, 1.0, 0.3), AnalysisError);
  EXPECT_THROW(convection_wave_stress(1.0, 2.0, 1.0, 1.0, 0.0), AnalysisError);
  EXPECT_THROW(convection_wave_stress(std::nan(""), 2.0, 1.0, 1.0, 0.3), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
