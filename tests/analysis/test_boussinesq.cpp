#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "analysis/amplitude_fit.hpp"
#include "analysis/boussinesq.hpp"
#include "analysis/dilatation_centre.hpp"
#include "analysis/peaks.hpp"
#include "analysis/source_force.hpp"

namespace gp::analysis {
namespace {

const double F = source_force(1e-3);
const double h = 3 * std::sqrt(2.0);

std::vector<double> grid(double half_width, double dx) {
  std::vector<double> x;
  for (double v = -half_width; v <= half_width + 1e-12; v += dx) x.push_back(v);
  return x;
}

TEST(Boussinesq, IntegratesOverThePlaneToTheSourceForce) {
  // int_0^inf sigma(r) 2 pi r dr with r = h tan(theta), theta in [0, pi/2): the whole plane on a
  // finite, smooth interval. Composite Simpson with 4000 panels: error ~ 1e-13 relative.
  const int n = 4000;
  const double a = 0.0, b = 0.5 * std::numbers::pi, step = (b - a) / n;
  auto integrand = [](double theta) {
    const double r = h * std::tan(theta);
    const double dr = h / (std::cos(theta) * std::cos(theta));
    return boussinesq_stress(r, h, F) * 2 * std::numbers::pi * r * dr;
  };
  double sum = integrand(a) + integrand(b - 1e-12);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * integrand(a + i * step);
  EXPECT_NEAR(sum * step / 3, F, 1e-10 * F);
}

TEST(Boussinesq, HalfWidthMatchesTheClosedForm) {
  // (1 + r^2/h^2)^{-5/2} = 1/2 at r = h sqrt(2^{2/5} - 1): an independent check of the shape,
  // and of the peak finder on a non-Gaussian peak.
  const Profile model = boussinesq_profile(grid(11.3, 0.02), h, F);
  const PeakAnalysis peaks = analyse_peaks(model, h, 0.0);
  ASSERT_EQ(peaks.shape, PeakShape::single);
  EXPECT_NEAR(peaks.width, 2 * h * std::sqrt(std::pow(2.0, 0.4) - 1), 1e-4);
  EXPECT_NEAR(peaks.maxima[0].height, 3 * F / (2 * std::numbers::pi * h * h), 1e-6 * F);
}

TEST(Boussinesq, FreeAmplitudeFitRecoversTheAmplitude) {
  // Data = 0.17 x Boussinesq for F (the plane sum rule's share of F): the fit gives A / F =
  // 0.17 with R^2 = 1; against a different shape R^2 falls.
  const std::vector<double> x = grid(11.3, 0.25);
  const Profile unit = boussinesq_profile(x, h, 1.0);
  Profile data = boussinesq_profile(x, h, 0.17 * F);
  for (double& v : data.value) v /= F;
  const AmplitudeFit fit = fit_amplitude(data, unit.value);
  EXPECT_NEAR(fit.amplitude, 0.17, 1e-14);
  EXPECT_NEAR(fit.r_squared, 1.0, 1e-14);
  EXPECT_LT(fit.amplitude_error, 1e-14);
  Profile wider = boussinesq_profile(x, 2 * h, 1.0);
  const AmplitudeFit poor = fit_amplitude(wider, unit.value);
  EXPECT_LT(poor.r_squared, 0.9);
  EXPECT_GT(poor.amplitude_error, 0.0);
  EXPECT_THROW(fit_amplitude(data, std::vector<double>(x.size(), 0.0)), AnalysisError);
  EXPECT_THROW(fit_amplitude(data, std::vector<double>(3, 1.0)), AnalysisError);
}

// The centre of dilatation: zero net force through every plane (integrated as the Boussinesq
// force above), compression M / (2 pi h^3) on the axis, tension beyond r = sqrt(2) h.
TEST(DilatationCentre, CarriesNoNetForceAndChangesSignAtRootTwoH) {
  const int n = 4000;
  const double b = 0.5 * std::numbers::pi, step = b / n, M = 2.0;
  auto integrand = [&](double theta) {
    const double r = h * std::tan(theta);
    return dilatation_centre_stress(r, h, M) * 2 * std::numbers::pi * r * h / (std::cos(theta) * std::cos(theta));
  };
  double sum = integrand(0) + integrand(b - 1e-12), scale = 0;
  for (int i = 1; i < n; ++i) {
    sum += (i % 2 ? 4.0 : 2.0) * integrand(i * step);
    scale = std::max(scale, std::abs(integrand(i * step)));
  }
  EXPECT_NEAR(sum * step / 3, 0.0, 1e-9 * scale);
  EXPECT_NEAR(dilatation_centre_stress(0.0, h, M), M / (2 * std::numbers::pi * h * h * h), 1e-15);
  EXPECT_GT(dilatation_centre_stress(std::sqrt(2.0) * h * 0.999, h, M), 0.0);
  EXPECT_LT(dilatation_centre_stress(std::sqrt(2.0) * h * 1.001, h, M), 0.0);
  EXPECT_THROW(dilatation_centre_stress(1.0, 0.0, M), AnalysisError);
  const Profile p = dilatation_centre_profile({-1.0, 0.0, 1.0}, h, M);
  EXPECT_DOUBLE_EQ(p.value[1], dilatation_centre_stress(0.0, h, M));
  EXPECT_DOUBLE_EQ(p.value[0], p.value[2]);
}

TEST(Boussinesq, PeriodicImagesSumTheNearestShell) {
  const double L = 22.6, x = 3.1, y = -1.4;
  EXPECT_DOUBLE_EQ(boussinesq_stress_periodic(x, y, h, F, {L, 0}),
                   boussinesq_stress(std::hypot(x, y), h, F));
  // shells = 1: the 27 images of the nearest cube shell, written out.
  double expected = 0.0;
  for (double depth : {h - L, h, h + L})
    for (double ox : {-L, 0.0, L})
      for (double oy : {-L, 0.0, L})
        expected += boussinesq_stress(std::hypot(x - ox, y - oy), std::abs(depth), F);
  EXPECT_NEAR(boussinesq_stress_periodic(x, y, h, F, {L, 1}), expected, 1e-15 * expected);
  // In a huge box each of the 124 other images lies at distance >= L - 10 and adds at most
  // 3F / (2 pi distance^2).
  const double single = boussinesq_stress(std::hypot(x, y), h, F);
  const double big = 1e4;
  EXPECT_NEAR(boussinesq_stress_periodic(x, y, h, F, {big, 2}), single,
              124 * 3 * F / (2 * std::numbers::pi * (big - 10) * (big - 10)));
  const Profile with_images = boussinesq_profile({-1.0, 0.0, 1.0}, h, F, PeriodicImages{L, 1});
  EXPECT_DOUBLE_EQ(with_images.value[0], boussinesq_stress_periodic(-1.0, 0.0, h, F, {L, 1}));
}

TEST(Boussinesq, InvalidArgumentsThrow) {
  EXPECT_THROW(boussinesq_stress(1.0, 0.0, F), AnalysisError);
  EXPECT_THROW(boussinesq_stress(std::nan(""), h, F), AnalysisError);
  EXPECT_THROW(boussinesq_stress_periodic(0, 0, 12.0, F, {22.6, 1}), AnalysisError);  // h > L/2
  EXPECT_THROW(boussinesq_stress_periodic(0, 0, h, F, {22.6, -1}), AnalysisError);
  EXPECT_THROW(fit_amplitude(Profile{{0.0}, {1.0}, {}}, {1.0}), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
