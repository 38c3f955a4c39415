// phi_J and the scaling exponents near jamming, against synthetic ensembles drawn from known
// laws p = b (phi - phi_J), Delta z = A (phi - phi_J)^(1/2) with multiplicative noise.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/error.hpp"
#include "analysis/jamming_scaling.hpp"
#include "gaussian_noise.hpp"

namespace gp::analysis {
namespace {

constexpr double phi_j = 0.648;

std::vector<PhiSamples> synthetic(double dz_exponent, double noise, std::size_t n, std::uint64_t seed) {
  testing::GaussianNoise g(seed);
  std::vector<PhiSamples> out;
  for (double x : {0.002, 0.005, 0.01, 0.02, 0.05, 0.1}) {
    PhiSamples s{phi_j + x, {}, {}};
    for (std::size_t r = 0; r < n; ++r) {
      s.pressure.push_back(0.1 * x * (1 + noise * g()));
      s.delta_z.push_back(3.0 * std::pow(x, dz_exponent) * (1 + noise * g()));
    }
    out.push_back(s);
  }
  return out;
}

TEST(JammingScaling, RecoversTheJammingPointAndTheExponents) {
  const JammingScaling s = fit_jamming_scaling(synthetic(0.5, 0.02, 8, 1), 3, 400, 7);
  EXPECT_NEAR(s.phi_j, phi_j, 2e-4);
  EXPECT_NEAR(s.delta_z.exponent, 0.5, 0.03);
  EXPECT_NEAR(s.pressure.exponent, 1.0, 0.03);
  EXPECT_EQ(s.delta_z.dof, 4u);
  EXPECT_LT(s.phi_j_interval.lo, phi_j + 2e-4);
  EXPECT_GT(s.phi_j_interval.hi, phi_j - 2e-4);
  EXPECT_LT(s.pressure_exponent.lo, 1.0);
  EXPECT_GT(s.pressure_exponent.hi, 1.0);
  EXPECT_LT(s.delta_z_exponent.lo, s.delta_z.exponent);
  EXPECT_GT(s.delta_z_exponent.hi, s.delta_z.exponent);
  EXPECT_EQ(s.pressure_one.verdict, "consistent with");
  EXPECT_NE(s.delta_z_half.verdict, "undetermined");
}

TEST(JammingScaling, ResamplesWithoutAnErrorAreUndefinedNotFatal) {
  // Two realisations: half of the resamples draw the same one twice (at every phi).
  const JammingScaling s = fit_jamming_scaling(synthetic(0.5, 0.02, 2, 5), 3, 200, 1);
  EXPECT_LT(s.pressure_exponent.defined, 1.0);
  EXPECT_GT(s.pressure_exponent.defined, 0.0);
}

TEST(JammingScaling, AWrongExponentIsExcluded) {
  const JammingScaling s = fit_jamming_scaling(synthetic(1.0, 0.01, 8, 2), 3, 0, 7);
  EXPECT_NEAR(s.delta_z.exponent, 1.0, 0.03);
  EXPECT_EQ(s.delta_z_half.verdict, "excluded (p < 0.05)");
}

TEST(JammingScaling, UnjammedRealisationsAreLeftOutAndBadInputRefused) {
  std::vector<PhiSamples> d = synthetic(0.5, 1e-7, 4, 3);
  d[0].pressure[1] = d[0].delta_z[1] = NAN;  // realisation 1 did not jam at the lowest phi
  const JammingScaling s = fit_jamming_scaling(d, 3, 0, 1);
  EXPECT_NEAR(s.phi_j, phi_j, 1e-7);
  EXPECT_NEAR(s.delta_z.exponent, 0.5, 1e-5);
  EXPECT_THROW(fit_jamming_scaling(d, 2, 0, 1), AnalysisError);
  EXPECT_THROW(fit_jamming_scaling({d[0], d[1]}, 3, 0, 1), AnalysisError);
  std::vector<PhiSamples> unordered = d;
  std::swap(unordered[2], unordered[3]);
  EXPECT_THROW(fit_jamming_scaling(unordered, 3, 0, 1), AnalysisError);
  d[2].pressure[0] = d[2].pressure[1] = d[2].pressure[2] = NAN;
  EXPECT_THROW(fit_jamming_scaling(d, 3, 0, 1), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
