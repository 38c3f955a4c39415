// The deviation from the continuum response (continuum_deviation.hpp) against synthetic
// realisations whose answer is known exactly: u = a0 U_a + b0 U_b + xi, with two generic basis
// fields and xi Gaussian of RMS E_true(r) |u_c| per particle, so that the compliances are
// (a0, b0), E(r) is E_true(r) and l* is where E_true falls to 1.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis/continuum_deviation.hpp"
#include "analysis/error.hpp"
#include "gaussian_noise.hpp"

namespace gp::analysis {
namespace {

constexpr double a0 = 2.5, b0 = 0.9;  // compliances: G = 0.4, lambda + 2G = 1/0.9
constexpr double l_true = 2.5;        // d

// Close to the source the response follows the continuum (E = 0.4); disorder-dominated from
// r = 1, falling as (l_true / r)^2: E_true = 1 at l_true, the last crossing.
double e_true(double r) { return r < 1.0 ? 0.4 : (l_true / r) * (l_true / r); }

std::vector<ContinuumSample> synthetic(std::size_t realisations, std::size_t particles, bool noisy, std::uint64_t seed) {
  testing::GaussianNoise noise(seed);
  std::mt19937_64 position(seed + 1);
  std::uniform_real_distribution<double> cube(-6.0, 6.0);
  std::vector<ContinuumSample> out(realisations);
  for (ContinuumSample& s : out)
    while (s.offset.size() < 3 * particles) {
      const double x[3] = {cube(position), cube(position), cube(position)};
      const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      if (r < 0.5 || r > 6.0) continue;
      // Two independent fields: a dipole-like radial one and a rotating one.
      const double ua[3] = {x[1] / (r * r * r), -x[0] / (r * r * r), x[2] * x[0] / (r * r * r * r)};
      const double ub[3] = {x[0] / (r * r * r), x[1] / (r * r * r), x[2] / (r * r * r)};
      double uc[3], size = 0;
      for (int c = 0; c < 3; ++c) {
        uc[c] = a0 * ua[c] + b0 * ub[c];
        size += uc[c] * uc[c];
      }
      const double sd = noisy ? e_true(r) * std::sqrt(size / 3.0) : 0.0;
      for (int c = 0; c < 3; ++c) {
        s.offset.push_back(x[c]);
        s.transverse.push_back(ua[c]);
        s.longitudinal.push_back(ub[c]);
        s.displacement.push_back(uc[c] + sd * noise());
      }
    }
  return out;
}

std::vector<std::size_t> every(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

TEST(ContinuumDeviation, NoiseFreeResponseIsTheContinuumExactly) {
  const auto all = synthetic(3, 2000, false, 11);
  const Compliances c = fit_compliances(all, every(3), 1.0, 6.0);
  EXPECT_NEAR(c.transverse, a0, 1e-12 * a0);
  EXPECT_NEAR(c.longitudinal, b0, 1e-12 * b0);
  const ContinuumDeviation e = continuum_deviation(all, every(3), {0.5, 6.0, 0.5}, c);
  for (double v : e.ratio) EXPECT_LT(v, 1e-12);
  EXPECT_TRUE(std::isnan(deviation_length(e)));  // below 1 everywhere: "< first shell"
}

TEST(ContinuumDeviation, RecoversTheCompliancesTheRatioAndTheLength) {
  const std::size_t n = 8;
  const auto all = synthetic(n, 4000, true, 5);
  // The window where the noise is small relative to u_c: the compliances to ~1 %.
  const Compliances c = fit_compliances(all, every(n), 3.0, 6.0);
  EXPECT_NEAR(c.transverse, a0, 0.02 * a0);
  EXPECT_NEAR(c.longitudinal, b0, 0.02 * b0);
  const ContinuumDeviation e = continuum_deviation(all, every(n), {0.5, 6.0, 0.5}, c);
  ASSERT_EQ(e.r.size(), 11u);
  for (std::size_t k = 0; k < e.r.size(); ++k) {
    // Shell k lies between E_true at its edges, to the sampling noise.
    const double lo = e.r[k] < 1 ? 0.4 : e_true(e.r[k] + 0.25), hi = e.r[k] < 1 ? 0.4 : e_true(e.r[k] - 0.25);
    EXPECT_GT(e.ratio[k], 0.9 * lo) << e.r[k];
    EXPECT_LT(e.ratio[k], 1.1 * hi) << e.r[k];
  }
  EXPECT_NEAR(deviation_length(e), l_true, 0.25);
  // Per realisation, in the shell [2, 2.5): E_true from 1.56 down to 1.
  for (const ContinuumSample& s : all) {
    const double one = sample_deviation(s, 2.0, 2.5, c);
    EXPECT_GT(one, 0.9);
    EXPECT_LT(one, 1.7);
  }
  EXPECT_TRUE(std::isnan(sample_deviation(all[0], 7.0, 8.0, c)));  // no particle there
}

TEST(ContinuumDeviation, ModuliOfTheCompliances) {
  // G = 0.4, lambda + 2G = 1/0.9: lambda = 0.3111, B = lambda + 2G / 3, nu = lambda / (2 (lambda + G)).
  const ElasticModuli m = elastic_moduli({a0, b0});
  const double g = 1 / a0, lambda = 1 / b0 - 2 * g;
  EXPECT_NEAR(m.shear, g, 1e-15);
  EXPECT_NEAR(m.bulk, lambda + 2 * g / 3, 1e-14);
  EXPECT_NEAR(m.poisson, lambda / (2 * (lambda + g)), 1e-14);
  // nu from the two moduli by the other textbook route, (3B - 2G) / (2 (3B + G)).
  EXPECT_NEAR(m.poisson, (3 * m.bulk - 2 * g) / (2 * (3 * m.bulk + g)), 1e-14);
  EXPECT_THROW(elastic_moduli({-1, 1}), AnalysisError);
  EXPECT_THROW(elastic_moduli({1, 0}), AnalysisError);
}

TEST(ContinuumDeviation, RefusesBadInput) {
  auto all = synthetic(2, 200, false, 3);
  EXPECT_THROW(fit_compliances(all, {}, 1, 6), AnalysisError);
  EXPECT_THROW(fit_compliances(all, {2}, 1, 6), AnalysisError);
  EXPECT_THROW(fit_compliances(all, every(2), 6, 1), AnalysisError);
  EXPECT_THROW(fit_compliances(all, every(2), 7, 8), AnalysisError);  // nobody in the window
  ContinuumSample same = all[0];
  same.longitudinal = same.transverse;  // one basis field twice: a singular fit
  EXPECT_THROW(fit_compliances({same}, {0}, 1, 6), AnalysisError);
  all[1].transverse[4] = NAN;
  EXPECT_THROW(fit_compliances(all, every(2), 1, 6), AnalysisError);
  all[1].transverse.pop_back();
  EXPECT_THROW(continuum_deviation(all, every(2), {0.5, 6, 0.5}, {a0, b0}), AnalysisError);
  EXPECT_THROW(continuum_deviation(all, {0}, {0.5, 0.7, 0.5}, {a0, b0}), AnalysisError);  // r_max < r_min + width
  EXPECT_THROW(continuum_deviation(all, {0}, {0.5, 6, 0.5}, {NAN, b0}), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
