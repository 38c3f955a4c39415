// The scatter-to-mean ratio of a response over realisations, against synthetic ensembles whose
// mean and scatter are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/error.hpp"
#include "analysis/realisation_scatter.hpp"
#include "gaussian_noise.hpp"

namespace gp::analysis {
namespace {

// n realisations of signal(x) = a cos(x) on 200 samples plus independent noise of sd sigma.
std::vector<std::vector<double>> ensemble(std::size_t n, double a, double sigma, std::uint64_t seed) {
  testing::GaussianNoise noise(seed);
  std::vector<std::vector<double>> out(n);
  for (auto& p : out)
    for (std::size_t i = 0; i < 200; ++i) p.push_back(a * std::cos(0.05 * static_cast<double>(i)) + sigma * noise());
  return out;
}

TEST(RealisationScatter, RecoversTheKnownSignalAndScatter) {
  // RMS of a cos over the grid (x from 0 to 9.95: close to a / sqrt 2).
  double rms = 0;
  for (std::size_t i = 0; i < 200; ++i) rms += std::pow(std::cos(0.05 * static_cast<double>(i)), 2);
  rms = std::sqrt(rms / 200);
  for (double sigma : {0.2, 1.0, 3.0}) {
    const ScatterRatio r = scatter_ratio(ensemble(40, 1.0, sigma, 7));
    EXPECT_NEAR(r.scatter, sigma, 0.05 * sigma) << sigma;
    EXPECT_NEAR(r.signal, rms, 0.05 + 0.03 * sigma) << sigma;
    EXPECT_NEAR(r.ratio, sigma / rms, 0.1 * sigma / rms) << sigma;
    EXPECT_EQ(r.samples, 200u);
  }
}

TEST(RealisationScatter, TheMeansOwnNoiseIsNotCountedAsSignal) {
  // Pure noise: the naive RMS of the mean is sigma / sqrt(n), the corrected signal about 0.
  const ScatterRatio r = scatter_ratio(ensemble(4, 0.0, 1.0, 3));
  EXPECT_LT(r.signal, 0.2);
  EXPECT_GT(r.ratio, 5);
}

TEST(RealisationScatter, UndefinedSamplesAreLeftOutAndBadInputRefused) {
  auto e = ensemble(5, 1.0, 0.1, 1);
  e[2][10] = NAN;
  EXPECT_EQ(scatter_ratio(e).samples, 199u);
  EXPECT_THROW(scatter_ratio({{1.0, 2.0}}), AnalysisError);
  EXPECT_THROW(scatter_ratio({{1.0, 2.0}, {1.0}}), AnalysisError);
  EXPECT_THROW(scatter_ratio({{NAN}, {1.0}}), AnalysisError);
}

TEST(RealisationScatter, CrossingIsInterpolatedAndNeverClamped) {
  EXPECT_DOUBLE_EQ(scale_where_ratio_reaches_one({1, 2, 3}, {3, 2, 0}), 2.5);
  EXPECT_DOUBLE_EQ(scale_where_ratio_reaches_one({1, 2, 3}, {2, 1, 0.5}), 2.0);
  EXPECT_TRUE(std::isnan(scale_where_ratio_reaches_one({1, 2, 3}, {0.9, 0.5, 0.2})));  // below 1 already
  EXPECT_TRUE(std::isnan(scale_where_ratio_reaches_one({1, 2, 3}, {3, 2, 1.5})));      // never reaches 1
  EXPECT_THROW(scale_where_ratio_reaches_one({1, 2}, {3}), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
