#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "analysis/peaks.hpp"

namespace gp::analysis {
namespace {

using Function = std::function<double(double)>;

// Samples f on x = x0 + i dx, i = 0..n-1.
Profile sample(const Function& f, double x0, double dx, int n) {
  Profile p;
  for (int i = 0; i < n; ++i) {
    p.x.push_back(x0 + i * dx);
    p.value.push_back(f(p.x.back()));
  }
  return p;
}

// Root of g on [a, b] by bisection (g changes sign), to round-off: the independent truth for
// half-height crossings and maxima.
double bisect(const Function& g, double a, double b) {
  double ga = g(a);
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (a + b);
    const double gm = g(m);
    if ((gm < 0) == (ga < 0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

double gaussian(double x, double centre, double sigma) {
  return std::exp(-(x - centre) * (x - centre) / (2 * sigma * sigma));
}
double gaussian_slope(double x, double centre, double sigma) {
  return -(x - centre) / (sigma * sigma) * gaussian(x, centre, sigma);
}

TEST(Peaks, GaussianFwhmToInterpolationAccuracy) {
  const double sigma = 1.0, centre = 0.013, dx = 0.05;  // centre off the grid on purpose
  const Profile p = sample([&](double x) { return gaussian(x, centre, sigma); }, -6.0, dx, 241);
  const PeakAnalysis a = analyse_peaks(p, 4.0, 0.0);
  ASSERT_EQ(a.shape, PeakShape::single);
  ASSERT_EQ(a.maxima.size(), 1u);
  // Linear interpolation misplaces each crossing by at most (dx^2 / 8) max|f''| / min|f'| over
  // the bracketing interval; near x = 1.18 sigma, |f''| <= 0.24 and |f'| >= 0.57, so each edge is
  // within 1.4e-4 and the FWHM within 2.7e-4 (the parabolic height error is ~1e-7, negligible).
  const double bound = 2 * dx * dx / 8 * 0.24 / 0.57;
  EXPECT_NEAR(a.width, 2 * std::sqrt(2 * std::log(2.0)) * sigma, bound);
  EXPECT_NEAR(a.maxima[0].x, centre, 1e-4);
  EXPECT_NEAR(a.maxima[0].height, 1.0, 1e-5);
  EXPECT_FALSE(a.maxima[0].inner_edge_at_dip);
  EXPECT_THROW(a.separation(), AnalysisError);
}

TEST(Peaks, HeightsAndWidthsAreMeasuredAboveTheBaseline) {
  // A Gaussian on a constant background b: measured from zero its FWHM is far too wide; above
  // b it is the Gaussian's, and the height is the Gaussian's amplitude.
  const double b = 0.7, amplitude = 0.4, sigma = 0.9;
  const Profile p = sample([&](double x) { return b + amplitude * gaussian(x, 0.0, sigma); }, -8.0, 0.05, 321);
  const PeakAnalysis above = analyse_peaks(p, 5.0, b);
  ASSERT_EQ(above.shape, PeakShape::single);
  EXPECT_NEAR(above.width, 2 * std::sqrt(2 * std::log(2.0)) * sigma, 3e-4);
  EXPECT_NEAR(above.maxima[0].height, amplitude, 1e-5);
  EXPECT_DOUBLE_EQ(above.baseline, b);
  // From zero the half height b/2 + amplitude/2 is never reached: no width.
  const PeakAnalysis from_zero = analyse_peaks(p, 5.0, 0.0);
  EXPECT_TRUE(std::isnan(from_zero.width));
  EXPECT_FALSE(from_zero.note.empty());
}

TEST(Peaks, TwoOverlappingGaussiansGivePositionsSeparationAndWidths) {
  const double c = 2.0, s = 0.8;
  const Function f = [&](double x) { return gaussian(x, c, s) + gaussian(x, -c, s); };
  const Function slope = [&](double x) {
    return gaussian_slope(x, c, s) + gaussian_slope(x, -c, s);
  };
  const Profile p = sample(f, -8.0, 0.05, 321);
  const PeakAnalysis a = analyse_peaks(p, 3.0, 0.0);
  ASSERT_EQ(a.shape, PeakShape::double_peak);
  ASSERT_EQ(a.maxima.size(), 2u);

  // Truth: maxima of the sum (pulled slightly inwards by the overlap) and its half-height
  // crossings, solved to round-off on the analytic function.
  const double x_plus = bisect(slope, 1.5, 2.5);
  const double half = 0.5 * f(x_plus);
  const Function above_half = [&](double x) { return f(x) - half; };
  const double inner = bisect(above_half, 0.2, x_plus);
  const double outer = bisect(above_half, x_plus, 5.0);
  EXPECT_LT(x_plus, c);  // the overlap is visible: not simply the Gaussian centre

  EXPECT_NEAR(a.maxima[1].x, x_plus, 1e-4);
  EXPECT_NEAR(a.maxima[0].x, -x_plus, 1e-4);
  EXPECT_NEAR(a.separation(), 2 * x_plus, 2e-4);
  ASSERT_TRUE(a.dip.has_value());
  EXPECT_NEAR(a.dip->x, 0.0, 1e-9);
  EXPECT_NEAR(a.dip->height, f(0.0), 1e-4);
  // Edge bound as in the single-Gaussian test, for this sigma: < 3e-4 per FWHM.
  EXPECT_NEAR(a.maxima[1].fwhm, outer - inner, 3e-4);
  EXPECT_NEAR(a.maxima[0].fwhm, outer - inner, 3e-4);
  EXPECT_NEAR(a.width, outer - inner, 3e-4);
  EXPECT_FALSE(a.maxima[0].inner_edge_at_dip);
  EXPECT_FALSE(a.maxima[1].inner_edge_at_dip);
}

TEST(Peaks, DipAboveHalfHeightUsesTwiceTheOuterHalfWidthAndFlagsIt) {
  const double c = 1.2, s = 0.8;  // dip at ~0.62 of the peak height
  const Function f = [&](double x) { return gaussian(x, c, s) + gaussian(x, -c, s); };
  const Function slope = [&](double x) {
    return gaussian_slope(x, c, s) + gaussian_slope(x, -c, s);
  };
  const PeakAnalysis a = analyse_peaks(sample(f, -6.0, 0.05, 241), 2.0, 0.0);
  ASSERT_EQ(a.shape, PeakShape::double_peak);
  const double x_plus = bisect(slope, 0.6, 2.0);
  const double half = 0.5 * f(x_plus);
  ASSERT_GT(f(0.0), half);
  const double outer = bisect([&](double x) { return f(x) - half; }, x_plus, 5.0);
  // At dx = 0.05 the outer edge is within dx^2/8 |f''|/|f'| < 1.7e-4 and the refined peak
  // position within 1.5e-4 (the top of this merged peak is flat and skewed, so the parabolic
  // vertex is less exact than on a Gaussian): twice the half-width is within 6.4e-4.
  for (const Peak& peak : a.maxima) {
    EXPECT_TRUE(peak.inner_edge_at_dip);
    EXPECT_NEAR(peak.fwhm, 2 * (outer - x_plus), 6.4e-4);
  }
  EXPECT_NEAR(a.maxima[1].left, a.dip->x, 1e-12);
  EXPECT_NEAR(a.maxima[0].right, a.dip->x, 1e-12);
}

TEST(Peaks, DipFractionDecidesWhetherTwoMaximaAreTwoPeaks) {
  // Maxima at x = -2 (1.0) and +2 (0.9), both off the axis (h = 4: 0.25 h = 1). A dip to 0.85
  // lies less than 10% below the lower maximum: one lobe, off the axis on one side. A dip to
  // 0.5 separates them: double; unless the dip must reach 50% below the lower (0.45).
  Profile shallow{{-4, -3, -2, -1, 0, 1, 2, 3, 4}, {0.0, 0.4, 1.0, 0.9, 0.86, 0.85, 0.9, 0.4, 0.0}, {}};
  const PeakAnalysis merged = analyse_peaks(shallow, 4.0, 0.0);
  EXPECT_EQ(merged.shape, PeakShape::one_sided);
  ASSERT_EQ(merged.maxima.size(), 1u);
  Profile deep = shallow;
  deep.value[4] = 0.5;
  const PeakAnalysis a = analyse_peaks(deep, 4.0, 0.0);
  EXPECT_EQ(a.shape, PeakShape::double_peak);
  ASSERT_TRUE(a.dip.has_value());
  EXPECT_NEAR(a.dip->height, 0.5, 0.05);
  EXPECT_EQ(analyse_peaks(deep, 4.0, 0.0, PeakOptions{0.25, 0.5, 0.5}).shape, PeakShape::one_sided);
}

TEST(Peaks, ASplitLobeOnTheAxisIsSingle) {
  // Two resolved maxima at -0.7 and +0.7 with a deep dip between, at h = 2.83 (0.25 h = 0.71):
  // both near the axis, so one lobe (as C12's shallow cut at w = 0.5); at h = 2 they are off
  // the axis on either side: double.
  const Function f = [](double x) { return gaussian(x, -0.7, 0.3) + gaussian(x, 0.7, 0.3); };
  const Profile p = sample(f, -6.0, 0.05, 241);
  const PeakAnalysis lobe = analyse_peaks(p, 2.83, 0.0);
  EXPECT_EQ(lobe.shape, PeakShape::single);
  ASSERT_EQ(lobe.maxima.size(), 1u);
  EXPECT_TRUE(std::isfinite(lobe.width));
  EXPECT_EQ(analyse_peaks(p, 2.0, 0.0).shape, PeakShape::double_peak);
}

TEST(Peaks, ComparableFractionDecidesWhetherAWeakMaximumCounts) {
  // Maxima at -2 (height 1) and +2 (height 0.3), a deep dip between: the weak one is not
  // comparable at 0.5, so one off-axis maximum remains: one-sided; at 0.25 it counts: double.
  Profile p{{-4, -3, -2, -1, 0, 1, 2, 3, 4}, {0.0, 0.4, 1.0, 0.3, 0.05, 0.1, 0.3, 0.1, 0.0}, {}};
  EXPECT_EQ(analyse_peaks(p, 3.0, 0.0).shape, PeakShape::one_sided);
  EXPECT_EQ(analyse_peaks(p, 3.0, 0.0, PeakOptions{0.25, 0.25, 0.1}).shape, PeakShape::double_peak);
}

TEST(Peaks, ShapesInThePapersSense) {
  const double h = 4.0;
  auto shape = [&](const Function& f) { return analyse_peaks(sample(f, -10.0, 0.05, 401), h, 0.0).shape; };
  // One maximum on the axis, or within 0.25 h = 1 of it: single.
  EXPECT_EQ(shape([](double x) { return gaussian(x, 0.0, 1.0); }), PeakShape::single);
  EXPECT_EQ(shape([](double x) { return gaussian(x, 0.9, 1.0); }), PeakShape::single);
  // One maximum off the axis: one-sided, not single (C2 seed 1 at h = 2 sqrt2, x = 2.59).
  EXPECT_EQ(shape([](double x) { return gaussian(x, 2.6, 1.0); }), PeakShape::one_sided);
  // Two maxima on the same side: one-sided, not double (C2 seed 1 at 5 sqrt2: 2.36, 4.82).
  EXPECT_EQ(shape([](double x) { return gaussian(x, 2.36, 0.6) + 0.9 * gaussian(x, 4.82, 0.6); }), PeakShape::one_sided);
  // One on each side: double, also when unequal but comparable.
  EXPECT_EQ(shape([](double x) { return gaussian(x, -3.0, 1.0) + 0.6 * gaussian(x, 3.2, 1.0); }), PeakShape::double_peak);
  // Each side and a third on the axis: irregular.
  EXPECT_EQ(shape([](double x) { return gaussian(x, -3.0, 0.7) + gaussian(x, 0.0, 0.7) + gaussian(x, 3.0, 0.7); }),
            PeakShape::irregular);
  // Two on one side and one on the other: irregular.
  EXPECT_EQ(shape([](double x) { return gaussian(x, -3.0, 0.7) + gaussian(x, 2.0, 0.6) + gaussian(x, 5.0, 0.6); }),
            PeakShape::irregular);
  EXPECT_EQ(to_string(PeakShape::single), "single");
  EXPECT_EQ(to_string(PeakShape::double_peak), "double");
  EXPECT_EQ(to_string(PeakShape::one_sided), "one-sided");
  EXPECT_EQ(to_string(PeakShape::irregular), "irregular");
}

TEST(Peaks, NoiseWigglesOnOnePeakAreNotPeaks) {
  // A single on-axis Gaussian with a 3% ripple: its extra maxima dip by less than 10% below
  // themselves, so they are not resolved; the shape stays single.
  const Profile p = sample([](double x) { return gaussian(x, 0.0, 1.5) * (1 + 0.03 * std::sin(9 * x)); }, -8, 0.05, 321);
  const PeakAnalysis a = analyse_peaks(p, 5.0, 0.0);
  EXPECT_EQ(a.shape, PeakShape::single);
  EXPECT_EQ(a.maxima.size(), 1u);
}

TEST(Peaks, DegenerateProfilesThrow) {
  const Profile flat{{0, 1, 2, 3, 4}, {2, 2, 2, 2, 2}, {}};
  EXPECT_THROW(analyse_peaks(flat, 1.0, 2.0), AnalysisError);  // nothing above the baseline
  Profile with_nan{{0, 1, 2, 3, 4}, {0, 1, 2, 1, 0}, {}};
  with_nan.value[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(analyse_peaks(with_nan, 1.0, 0.0), AnalysisError);
  const Profile too_few{{0, 1, 2}, {0, 1, 0}, {}};
  EXPECT_THROW(analyse_peaks(too_few, 1.0, 0.0), AnalysisError);
  const Profile monotonic{{0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}, {}};
  EXPECT_THROW(analyse_peaks(monotonic, 1.0, 0.0), AnalysisError);
  const Profile negative{{0, 1, 2, 3, 4}, {-3, -2, -1, -2, -3}, {}};
  EXPECT_THROW(analyse_peaks(negative, 1.0, 0.0), AnalysisError);
  EXPECT_NO_THROW(analyse_peaks(negative, 1.0, -4.0));  // above a lower baseline it is a peak
  const Profile ok{{0, 1, 2, 3, 4}, {0, 0.5, 1.0, 0.5, 0}, {}};
  EXPECT_THROW(analyse_peaks(ok, 0.0, 0.0), AnalysisError);  // h = 0
  EXPECT_THROW(analyse_peaks(ok, 1.0, 0.0, PeakOptions{1.5, 0.5, 0.1}), AnalysisError);
  EXPECT_THROW(analyse_peaks(ok, 1.0, 0.0, PeakOptions{0.25, 0.0, 0.1}), AnalysisError);
  EXPECT_THROW(analyse_peaks(ok, 1.0, std::nan(""), PeakOptions{}), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
