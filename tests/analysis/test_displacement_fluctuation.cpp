// The response length l* from displacement fields (displacement_fluctuation.hpp,
// displacement_coarse_graining.hpp), against synthetic fields whose disorder-averaged part and
// fluctuation are known exactly: u = (A r_hat + xi) / r^2 with xi Gaussian of a prescribed
// RMS Q_true(r) A, so that the exact fluctuation ratio is Q_true and l* is where it falls to 1.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis/displacement_coarse_graining.hpp"
#include "analysis/displacement_fluctuation.hpp"
#include "analysis/error.hpp"
#include "gaussian_noise.hpp"

namespace gp::analysis {
namespace {

constexpr double amplitude = 3e-5;  // A, d^3 (any value: the ratio is scale-free)
constexpr double l_true = 2.5;      // d

// Radial near the source (as an inflated particle's contacts), disorder-dominated from r = 1,
// falling as (l_true / r)^2 beyond: Q_true = 1 exactly at l_true, and the last crossing.
double q_true(double r) { return r < 1.0 ? 0.4 : (l_true / r) * (l_true / r); }

std::vector<DisplacementSample> synthetic(std::size_t realisations, std::size_t particles, double a, std::uint64_t seed) {
  testing::GaussianNoise noise(seed);
  std::mt19937_64 position(seed + 1);
  std::uniform_real_distribution<double> cube(-6.0, 6.0);
  std::vector<DisplacementSample> out(realisations);
  for (DisplacementSample& s : out)
    while (s.offset.size() < 3 * particles) {
      const double x = cube(position), y = cube(position), z = cube(position);
      const double r = std::sqrt(x * x + y * y + z * z);
      if (r < 0.5 || r > 6.0) continue;
      const double sd = q_true(r) * amplitude / std::sqrt(3.0);
      const double n[3] = {x / r, y / r, z / r};
      for (int c = 0; c < 3; ++c) {
        s.offset.push_back(c == 0 ? x : c == 1 ? y : z);
        s.displacement.push_back((a * n[c] + sd * noise()) / (r * r));
      }
    }
  return out;
}

// sqrt(<Q_true^2>) over the shell [lo, hi) with the r^2 density of uniform positions: the
// exact ratio of that shell (midpoint rule, 2000 steps).
double shell_ratio(double lo, double hi) {
  double num = 0, den = 0;
  for (int i = 0; i < 2000; ++i) {
    const double r = lo + (i + 0.5) * (hi - lo) / 2000;
    num += q_true(r) * q_true(r) * r * r;
    den += r * r;
  }
  return std::sqrt(num / den);
}

TEST(DisplacementFluctuation, RecoversTheKnownRatioAndLength) {
  const std::vector<DisplacementSample> all = synthetic(8, 12000, amplitude, 11);
  const ShellGrid grid{0.5, 5.0, 0.25};
  const RadialFluctuation f = radial_fluctuation(all, grid);
  ASSERT_EQ(f.r.size(), 18u);
  for (std::size_t k = 0; k < f.r.size(); ++k) {
    // Four standard errors: the mean's is Q / sqrt(n) of A, and it carries into Q's relative
    // error beside the fluctuation's own 1 / sqrt(6 n) (3 components).
    const double q = shell_ratio(f.r[k] - 0.125, f.r[k] + 0.125), n = static_cast<double>(f.samples[k]);
    EXPECT_NEAR(f.mean[k] / amplitude, 1.0, 4 * q / std::sqrt(n)) << "r = " << f.r[k];
    EXPECT_NEAR(f.ratio[k] / q, 1.0, 4 * std::sqrt(1 / (6 * n) + q * q / n)) << "r = " << f.r[k];
  }
  // The shells straddle l_true; interpolating between their centres moves it by < 0.1 d.
  EXPECT_NEAR(fluctuation_length(f), l_true, 0.1);
  // A threshold of 2 crosses where Q_true = 2: r = l_true / sqrt 2.
  EXPECT_NEAR(fluctuation_length(f, 2.0), l_true / std::sqrt(2.0), 0.1);
}

TEST(DisplacementFluctuation, BootstrapPicksUseTheirRealisationsOnly) {
  std::vector<DisplacementSample> all = synthetic(3, 20000, amplitude, 5);
  // Realisation 2 reversed: picking it twice with 0 gives a mean of A / 3, not A.
  for (double& u : all[2].displacement) u = -u;
  const ShellGrid grid{2.0, 3.0, 1.0};
  const RadialFluctuation f = radial_fluctuation(all, {0, 2, 2}, grid);
  ASSERT_EQ(f.r.size(), 1u);
  EXPECT_NEAR(f.mean[0] / amplitude, -1.0 / 3.0, 0.1);
  EXPECT_NEAR(radial_fluctuation(all, {0, 0}, grid).mean[0] / amplitude, 1.0, 0.1);
}

TEST(DisplacementFluctuation, ShellsEndAtTheLastWholeOneInsideRmax) {
  const std::vector<DisplacementSample> all = synthetic(2, 3000, amplitude, 9);
  const RadialFluctuation f = radial_fluctuation(all, ShellGrid{0.5, 3.6, 0.5});
  ASSERT_FALSE(f.r.empty());
  EXPECT_DOUBLE_EQ(f.r.back(), 3.25);  // [3, 3.5): the sliver [3.5, 3.6) is no shell
  EXPECT_DOUBLE_EQ(radial_fluctuation(all, ShellGrid{0.5, 3.5, 0.5}).r.back(), 3.25);
}

TEST(DisplacementFluctuation, NoDisorderAveragedResponseMeansNoLength) {
  // Pure noise: the mean is its own sampling noise, the ratio infinite or far above 1, and the
  // ratio never falls below 1.
  const RadialFluctuation f = radial_fluctuation(synthetic(4, 3000, 0.0, 3), ShellGrid{0.5, 5.0, 0.5});
  for (double q : f.ratio) EXPECT_GT(q, 3.0);
  EXPECT_TRUE(std::isnan(fluctuation_length(f)));
}

TEST(DisplacementFluctuation, LengthIsTheLastCrossingAndSaysWhenOutOfRange) {
  RadialFluctuation f;
  f.r = {1, 2, 3, 4, 5, 6};
  f.ratio = {0.5, 2, 3, 1.5, 0.5, 0.8};
  EXPECT_DOUBLE_EQ(fluctuation_length(f), 4.5);
  f.ratio = {0.5, 2, 0.5, 3, 0.5, 0.8};  // two falls through 1: the last one counts
  EXPECT_DOUBLE_EQ(fluctuation_length(f), 4.8);
  f.ratio = {0.5, 2, INFINITY, 0.5, 0.5, 0.8};
  EXPECT_DOUBLE_EQ(fluctuation_length(f), 4.0);
  f.ratio = {0.5, 2, 3, 1.5, 0.5, 1.2};  // above 1 at r_max: beyond the range
  EXPECT_TRUE(std::isnan(fluctuation_length(f)));
  f.ratio = {0.5, 0.9, 0.3, 0.5, 0.5, 0.2};  // below 1 everywhere: below the first shell
  EXPECT_TRUE(std::isnan(fluctuation_length(f)));
  EXPECT_THROW(fluctuation_length(f, 0.0), AnalysisError);
  f.ratio.pop_back();
  EXPECT_THROW(fluctuation_length(f), AnalysisError);
}

TEST(DisplacementFluctuation, BadInputIsRefused) {
  std::vector<DisplacementSample> all = synthetic(2, 100, amplitude, 1);
  EXPECT_THROW(radial_fluctuation(all, {}, ShellGrid{0.5, 5.0, 0.5}), AnalysisError);
  EXPECT_THROW(radial_fluctuation(all, {0, 2}, ShellGrid{0.5, 5.0, 0.5}), AnalysisError);
  EXPECT_THROW(radial_fluctuation(all, ShellGrid{0.5, 0.9, 0.5}), AnalysisError);  // not one whole shell
  EXPECT_THROW(radial_fluctuation(all, ShellGrid{0.5, 5.0, 0.0}), AnalysisError);
  EXPECT_THROW(radial_fluctuation(all, ShellGrid{7.0, 8.0, 0.5}), AnalysisError);  // no particle there
  all[1].displacement[4] = NAN;
  EXPECT_THROW(radial_fluctuation(all, ShellGrid{0.5, 5.0, 0.5}), AnalysisError);
  all[1].displacement.pop_back();
  EXPECT_THROW(radial_fluctuation(all, ShellGrid{0.5, 5.0, 0.5}), AnalysisError);
}

TEST(DisplacementCoarseGraining, AveragesThroughThePeriodicBoundary) {
  // Two particles 0.2 d apart through the face x = 0 of a box of side 10, a third far away.
  const std::vector<double> x = {0.1, 5, 5, 9.9, 5, 5, 5, 5, 5};
  const std::vector<double> u = {1, 0, 0, 3, 0, 0, 100, 0, 0};
  const double w = 0.5, g = std::exp(-0.04 / (2 * w * w));
  const std::vector<double> cg = coarse_grain_displacement(x, u, {true, true, true}, 10.0, w, {0, 1});
  ASSERT_EQ(cg.size(), 6u);
  EXPECT_NEAR(cg[0], (1 + 3 * g) / (1 + g), 1e-15);
  EXPECT_NEAR(cg[3], (3 + 1 * g) / (1 + g), 1e-15);
  EXPECT_EQ(cg[1], 0.0);
  // A particle left out of `use` does not count, but its own place is still averaged.
  const std::vector<double> without = coarse_grain_displacement(x, u, {false, true, true}, 10.0, w, {0});
  EXPECT_NEAR(without[0], 3.0, 1e-15);
}

TEST(DisplacementCoarseGraining, KeepsAUniformFieldAndRefusesBadInput) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> box(0.0, 8.0);
  std::vector<double> x(300), u(300);
  for (std::size_t i = 0; i < 300; ++i) {
    x[i] = box(rng);
    u[i] = i % 3 == 0 ? 0.25 : i % 3 == 1 ? -1.5 : 2.0;
  }
  const std::vector<double> cg = coarse_grain_displacement(x, u, std::vector<bool>(100, true), 8.0, 1.0, {0, 17, 99});
  for (std::size_t i = 0; i < cg.size(); ++i) EXPECT_NEAR(cg[i], u[i % 3], 1e-14);
  EXPECT_THROW(coarse_grain_displacement(x, u, std::vector<bool>(99, true), 8.0, 1.0, {0}), AnalysisError);
  EXPECT_THROW(coarse_grain_displacement(x, u, std::vector<bool>(100, true), 8.0, 1.5, {0}), AnalysisError);
  EXPECT_THROW(coarse_grain_displacement(x, u, std::vector<bool>(100, true), 8.0, 1.0, {100}), AnalysisError);
  EXPECT_THROW(coarse_grain_displacement(x, u, std::vector<bool>(100, false), 8.0, 1.0, {0}), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
