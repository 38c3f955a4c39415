#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "analysis/fits.hpp"
#include "gaussian_noise.hpp"

namespace gp::analysis {
namespace {

// The paper's depths, 2a, 3a, 5a of FCC, plus 4a.
const std::vector<double> depths{2 * std::sqrt(2.0), 3 * std::sqrt(2.0), 4 * std::sqrt(2.0),
                                 5 * std::sqrt(2.0)};

Profile power_law_data(double A, double p) {
  Profile data{depths, {}, {}};
  for (double h : depths) data.value.push_back(A * std::pow(h, p));
  return data;
}

TEST(Fits, LineRecoversSlopeAndInterceptFromExactData) {
  Profile data{depths, {}, {}};
  for (double h : depths) data.value.push_back(1.5 + 0.75 * h);
  const LineFit fit = fit_line(data);
  EXPECT_NEAR(fit.intercept, 1.5, 1e-12);
  EXPECT_NEAR(fit.slope, 0.75, 1e-12);
  EXPECT_LT(fit.slope_error, 1e-12);
  EXPECT_EQ(fit.dof, 2u);
  // Error bars change the weights, not the answer on exact data.
  data.error = {0.1, 0.2, 0.3, 0.4};
  EXPECT_NEAR(fit_line(data).slope, 0.75, 1e-12);
}

TEST(Fits, LineStandardErrorsMatchHandComputation) {
  // y = (0, 1, 3) at x = (0, 1, 2): b = 3/2, a = -1/6, residual variance s^2 = (1/6) / 1,
  // se(b) = sqrt(s^2 / Sxx) = sqrt(1/12), se(a) = sqrt(s^2 (1/n + xbar^2 / Sxx)) = sqrt(5/36).
  const LineFit fit = fit_line(Profile{{0, 1, 2}, {0, 1, 3}, {}});
  EXPECT_NEAR(fit.slope, 1.5, 1e-14);
  EXPECT_NEAR(fit.intercept, -1.0 / 6.0, 1e-14);
  EXPECT_NEAR(fit.slope_error, std::sqrt(1.0 / 12.0), 1e-14);
  EXPECT_NEAR(fit.intercept_error, std::sqrt(5.0 / 36.0), 1e-14);
  EXPECT_NEAR(fit.residual_norm, std::sqrt(1.0 / 6.0), 1e-14);
}

TEST(Fits, PowerLawRecoversLinearAndDiffusiveExponents) {
  const PowerLawFit linear = fit_power_law(power_law_data(0.8, 1.0));
  EXPECT_NEAR(linear.exponent, 1.0, 1e-12);
  EXPECT_NEAR(linear.prefactor, 0.8, 1e-12);
  EXPECT_EQ(test_exponent(linear, 1.0).verdict, "consistent with");
  EXPECT_EQ(test_exponent(linear, 0.5).verdict, "excluded (p < 0.05)");

  const PowerLawFit diffusive = fit_power_law(power_law_data(1.3, 0.5));
  EXPECT_NEAR(diffusive.exponent, 0.5, 1e-12);
  EXPECT_NEAR(diffusive.prefactor, 1.3, 1e-12);
  EXPECT_EQ(test_exponent(diffusive, 0.5).verdict, "consistent with");
  EXPECT_EQ(test_exponent(diffusive, 1.0).verdict, "excluded (p < 0.05)");
}

// The t statistic against the t distribution with the fit's degrees of freedom: closed forms
// for 1 dof (Cauchy, p = 1 - 2 atan(t) / pi) and 2 dof (p = 1 - t / sqrt(2 + t^2)).
TEST(Fits, SignificanceUsesTheTDistributionOfTheFit) {
  PowerLawFit fit;
  fit.exponent = 0.89;
  fit.exponent_error = 0.1;
  fit.dof = 2;
  const ExponentTest half = test_exponent(fit, 0.5);  // t = 3.9: "3.9 sigma", but p = 0.06
  EXPECT_NEAR(half.t, 3.9, 1e-12);
  EXPECT_NEAR(half.p_value, 1 - 3.9 / std::sqrt(2 + 3.9 * 3.9), 1e-9);
  EXPECT_EQ(half.verdict, "consistent with");
  EXPECT_EQ(half.dof, 2u);
  fit.dof = 1;
  const ExponentTest one = test_exponent(fit, 1.0);  // t = -1.1
  EXPECT_NEAR(one.p_value, 1 - 2 * std::atan(1.1) / std::acos(-1.0), 1e-9);
  EXPECT_EQ(one.verdict, "consistent with");
  fit.dof = 40;
  EXPECT_EQ(test_exponent(fit, 0.5).verdict, "excluded (p < 0.05)");  // near-normal tails
}

TEST(Fits, VerdictIsUndeterminedWithoutDegreesOfFreedomOrError) {
  PowerLawFit fit;
  fit.exponent = 0.8;
  fit.exponent_error = 0.1;
  fit.dof = 0;
  EXPECT_EQ(test_exponent(fit, 1.0).verdict, "undetermined");
  fit.dof = 3;
  fit.exponent_error = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(test_exponent(fit, 1.0).verdict, "undetermined");
  // An exact fit: consistent only with its own exponent.
  fit.exponent = 1.0;
  fit.exponent_error = 0.0;
  EXPECT_EQ(test_exponent(fit, 1.0).verdict, "consistent with");
  EXPECT_EQ(test_exponent(fit, 0.5).verdict, "excluded (p < 0.05)");
}

TEST(Fits, NoisyPowerLawKeepsTheRightVerdict) {
  testing::GaussianNoise noise(20240611);
  Profile data = power_law_data(1.0, 1.0);
  for (double& y : data.value) {
    data.error.push_back(0.01 * y);
    y *= 1.0 + 0.01 * noise();
  }
  const PowerLawFit fit = fit_power_law(data);
  EXPECT_NEAR(fit.exponent, 1.0, 2 * fit.exponent_error);
  EXPECT_GT(fit.exponent_error, 0.0);
  EXPECT_EQ(test_exponent(fit, 1.0).verdict, "consistent with");
  EXPECT_EQ(test_exponent(fit, 0.5).verdict, "excluded (p < 0.05)");
}

TEST(Fits, DegenerateInputThrows) {
  EXPECT_THROW(fit_line(Profile{{1, 2}, {1, 2}, {}}), AnalysisError);  // no residual dof
  EXPECT_THROW(fit_line(Profile{{1, 2, 3}, {1, std::nan(""), 3}, {}}), AnalysisError);
  EXPECT_THROW(fit_line(Profile{{1, 2, 3}, {1, 2, 3}, {0.1, 0.0, 0.1}}), AnalysisError);
  EXPECT_THROW(fit_power_law(Profile{{1, 2, 3}, {1, 0, 3}, {}}), AnalysisError);
  EXPECT_THROW(fit_power_law(Profile{{0, 2, 3}, {1, 2, 3}, {}}), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
