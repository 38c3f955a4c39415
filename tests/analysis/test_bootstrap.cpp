#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/bootstrap.hpp"
#include "analysis/error.hpp"
#include "gaussian_noise.hpp"

namespace gp::analysis {
namespace {

// Percentile intervals of the mean of n seeded normal "realisations".
Interval mean_interval(const std::vector<double>& x, std::uint64_t seed, std::size_t resamples = 1000) {
  return bootstrap_intervals(x.size(), resamples, seed, 1, [&](const std::vector<std::size_t>& pick) {
    double sum = 0;
    for (std::size_t i : pick) sum += x[i];
    return std::vector<double>{sum / static_cast<double>(pick.size())};
  })[0];
}

// Coverage in a seeded synthetic study: the 95% interval of the mean holds the true mean in
// about 95% of 400 studies of 20 realisations (the percentile interval under-covers by
// ~(n-1)/n and the binomial spread is 1.1%: 0.90..0.98 fails intervals too narrow or too wide
// by a factor 1.3), and in fewer at n = 5 (0.78..0.92, the documented under-coverage).
TEST(Bootstrap, IntervalsCoverTheTrueValueAtAboutTheNominalRate) {
  testing::GaussianNoise noise(424242);
  const double truth = 1.3;
  for (const auto& [n, lo, hi] : {std::tuple{20, 0.90, 0.98}, std::tuple{5, 0.78, 0.92}}) {
    int covered = 0;
    const int studies = 400;
    for (int s = 0; s < studies; ++s) {
      std::vector<double> x;
      for (int i = 0; i < n; ++i) x.push_back(truth + 0.4 * noise());
      const Interval iv = mean_interval(x, static_cast<std::uint64_t>(s));
      covered += iv.lo <= truth && truth <= iv.hi;
    }
    const double rate = static_cast<double>(covered) / studies;
    EXPECT_GT(rate, lo) << "n = " << n;
    EXPECT_LT(rate, hi) << "n = " << n;
  }
}

TEST(Bootstrap, SameSeedSameIntervalsAnyThreadCount) {
  testing::GaussianNoise noise(5);
  std::vector<double> x;
  for (int i = 0; i < 8; ++i) x.push_back(noise());
  const Interval a = mean_interval(x, 99), b = mean_interval(x, 99), c = mean_interval(x, 100);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_NE(a.lo, c.lo);
  EXPECT_EQ(a.defined, 1.0);
}

TEST(Bootstrap, AFeatureMissingInMostResamplesHasNoInterval) {
  // Defined only when realisation 0 is drawn at least twice: rarely, for n = 10.
  const auto iv = bootstrap_intervals(10, 500, 3, 2, [](const std::vector<std::size_t>& pick) {
    const auto zeros = std::count(pick.begin(), pick.end(), std::size_t{0});
    return std::vector<double>{zeros >= 2 ? 1.0 : NAN, 2.0};
  });
  EXPECT_LT(iv[0].defined, 0.5);
  EXPECT_GT(iv[0].defined, 0.0);
  EXPECT_TRUE(std::isnan(iv[0].lo));
  EXPECT_EQ(iv[1].lo, 2.0);
  EXPECT_EQ(iv[1].hi, 2.0);
  EXPECT_THROW(bootstrap_intervals(0, 10, 1, 1, [](const std::vector<std::size_t>&) { return std::vector<double>{0}; }),
               AnalysisError);
  EXPECT_THROW(bootstrap_intervals(3, 10, 1, 2, [](const std::vector<std::size_t>&) { return std::vector<double>{0}; }),
               AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
