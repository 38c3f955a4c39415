#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/convection_wave.hpp"
#include "analysis/convection_wave_fit.hpp"
#include "analysis/source_force.hpp"
#include "gaussian_noise.hpp"

namespace gp::analysis {
namespace {

const double F = source_force(1e-4);  // the paper's smallest perturbation
const double c_true = 0.9, omega_true = 0.25;
const std::vector<double> depths{2 * std::sqrt(2.0), 3 * std::sqrt(2.0), 5 * std::sqrt(2.0)};

// A central cut across the paper's 22.6 d box at spacing 0.25 d; noise_fraction > 0 adds seeded
// Gaussian noise of that fraction of the peak height, with matching error bars.
Profile synthetic(double h, double noise_fraction = 0.0, testing::GaussianNoise* noise = nullptr) {
  Profile p;
  const double peak = convection_wave_stress(c_true * h, h, F, c_true, omega_true);
  for (int i = 0; i <= 90; ++i) {
    const double x = -11.25 + 0.25 * i;
    p.x.push_back(x);
    p.value.push_back(convection_wave_stress(x, h, F, c_true, omega_true));
    if (noise) {
      p.value.back() += noise_fraction * peak * (*noise)();
      p.error.push_back(noise_fraction * peak);
    }
  }
  return p;
}

std::vector<DepthProfile> synthetic_depths(double noise_fraction = 0.0,
                                           testing::GaussianNoise* noise = nullptr) {
  std::vector<DepthProfile> out;
  for (double h : depths) out.push_back({h, synthetic(h, noise_fraction, noise)});
  return out;
}

void expect_exact(const CwFit& fit) {
  ASSERT_TRUE(fit.converged) << fit.status;
  EXPECT_NEAR(fit.c_prime, c_true, 1e-8 * c_true);
  EXPECT_NEAR(fit.omega, omega_true, 1e-8 * omega_true);
  EXPECT_NEAR(fit.amplitude, F, 1e-8 * F);
}

TEST(ConvectionWaveFit, RecoversExactParametersPerDepth) {
  for (double h : depths) {
    SCOPED_TRACE("h = " + std::to_string(h));
    expect_exact(fit_convection_wave(synthetic(h), h, F));
    expect_exact(fit_convection_wave(synthetic(h), h, F, {.amplitude = CwAmplitude::free}));
    expect_exact(fit_convection_wave(synthetic(h), h, F, {.weighting = CwWeighting::peak}));
  }
}

TEST(ConvectionWaveFit, RecoversExactParametersGlobally) {
  const auto data = synthetic_depths();
  const CwFit fixed = fit_convection_wave_global(data, F);
  expect_exact(fixed);
  EXPECT_EQ(fixed.samples, 3u * 91u);
  EXPECT_GT(fixed.iterations, 0u);
  expect_exact(fit_convection_wave_global(data, F, {.amplitude = CwAmplitude::free}));
  // A start on the other side of the optimum (and a negative omega) converges alike.
  expect_exact(fit_convection_wave_global(data, F, {.c_prime_start = 0.6, .omega_start = -0.4}));
}

TEST(ConvectionWaveFit, NoisyFitsLieWithinTwoStandardErrors) {
  testing::GaussianNoise noise(7);
  for (double h : depths) {
    SCOPED_TRACE("h = " + std::to_string(h));
    const CwFit fit =
        fit_convection_wave(synthetic(h, 0.02, &noise), h, F, {.amplitude = CwAmplitude::free});
    ASSERT_TRUE(fit.converged) << fit.status;
    EXPECT_GT(fit.c_prime_error, 0.0);
    EXPECT_NEAR(fit.c_prime, c_true, 2 * fit.c_prime_error);
    EXPECT_NEAR(fit.omega, omega_true, 2 * fit.omega_error);
    EXPECT_NEAR(fit.amplitude, F, 2 * fit.amplitude_error);
  }
  const CwFit global = fit_convection_wave_global(synthetic_depths(0.02, &noise), F);
  ASSERT_TRUE(global.converged) << global.status;
  EXPECT_NEAR(global.c_prime, c_true, 2 * global.c_prime_error);
  EXPECT_NEAR(global.omega, omega_true, 2 * global.omega_error);
  // With correct error bars the normalised residual is chi ~ sqrt(dof).
  EXPECT_NEAR(global.residual_norm / std::sqrt(global.samples - 2.0), 1.0, 0.15);
}

TEST(ConvectionWaveFit, StandardErrorsHaveTheRightCoverage) {
  // Over 200 noise realisations the true c' lies within one standard error ~68% of the time
  // (binomial spread 3.3%): errors too small or too large by a factor 1.5 fail this.
  testing::GaussianNoise noise(12345);
  const double h = depths[1];
  int inside = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const CwFit fit = fit_convection_wave(synthetic(h, 0.05, &noise), h, F);
    ASSERT_TRUE(fit.converged) << fit.status;
    if (std::abs(fit.c_prime - c_true) <= fit.c_prime_error) ++inside;
  }
  const double fraction = static_cast<double>(inside) / trials;
  EXPECT_GT(fraction, 0.55);
  EXPECT_LT(fraction, 0.81);
}

// Noisy data without error bars, scaled per depth by arbitrary factors: the per-depth
// amplitudes absorb the factors and the per-depth normalised residuals do not see them, so
// c' and omega do not move. With one shared amplitude and residuals in raw sigma (the previous
// global fit) they do: the depths are not on an equal footing there.
TEST(ConvectionWaveFit, EqualFootingMakesTheFitBlindToEachDepthsScale) {
  testing::GaussianNoise noise(31);
  std::vector<DepthProfile> data = synthetic_depths(0.03, &noise);
  for (DepthProfile& d : data) d.profile.error.clear();
  const CwFitOptions footing{.amplitude = CwAmplitude::per_depth, .scale = CwScale::per_depth};
  const CwFitOptions previous{.amplitude = CwAmplitude::free, .scale = CwScale::raw};
  const CwFit a = fit_convection_wave_global(data, F, footing);
  const CwFit old_a = fit_convection_wave_global(data, F, previous);
  std::vector<DepthProfile> scaled = data;
  for (double& v : scaled[1].profile.value) v *= 3.7;
  for (double& v : scaled[2].profile.value) v *= 0.2;
  const CwFit b = fit_convection_wave_global(scaled, F, footing);
  const CwFit old_b = fit_convection_wave_global(scaled, F, previous);
  ASSERT_TRUE(a.converged && b.converged && old_a.converged && old_b.converged);
  EXPECT_NEAR(b.c_prime, a.c_prime, 1e-9);
  EXPECT_NEAR(b.omega, a.omega, 1e-9);
  EXPECT_NEAR(b.depth_amplitudes[1], 3.7 * a.depth_amplitudes[1], 1e-8 * a.depth_amplitudes[1]);
  EXPECT_NEAR(b.depth_amplitudes[2], 0.2 * a.depth_amplitudes[2], 1e-8 * a.depth_amplitudes[2]);
  EXPECT_GT(std::abs(old_b.c_prime - old_a.c_prime) + std::abs(old_b.omega - old_a.omega), 1e-3);
}

TEST(ConvectionWaveFit, EqualFootingRecoversTheParametersFromNoisyData) {
  // 100 noise realisations, no error bars: each fit's c', omega lie within three of its own
  // standard errors of the truth, and their means show no bias.
  testing::GaussianNoise noise(77);
  const CwFitOptions footing{.amplitude = CwAmplitude::per_depth, .scale = CwScale::per_depth};
  double sum_c = 0, sum_w = 0, se_c = 0, se_w = 0;
  const int trials = 100;
  for (int t = 0; t < trials; ++t) {
    std::vector<DepthProfile> data = synthetic_depths(0.03, &noise);
    for (DepthProfile& d : data) d.profile.error.clear();
    const CwFit fit = fit_convection_wave_global(data, F, footing);
    ASSERT_TRUE(fit.converged) << fit.status;
    EXPECT_NEAR(fit.c_prime, c_true, 3 * fit.c_prime_error);
    EXPECT_NEAR(fit.omega, omega_true, 3 * fit.omega_error);
    sum_c += fit.c_prime;
    sum_w += fit.omega;
    se_c = fit.c_prime_error;
    se_w = fit.omega_error;
  }
  // The mean of 100 fits has a tenth of one fit's error: unbiased within three of those.
  EXPECT_NEAR(sum_c / trials, c_true, 3 * se_c / std::sqrt(trials));
  EXPECT_NEAR(sum_w / trials, omega_true, 3 * se_w / std::sqrt(trials));
}

// Data smoothed with a Gaussian of width w along x (the true-position profiles): fitting the
// plain form widens omega; fitting the smoothed form gives back the field's omega.
TEST(ConvectionWaveFit, SmoothedFormUndoesTheCoarseGraining) {
  const double k = 0.75;
  std::vector<DepthProfile> data;
  for (double h : depths) {
    Profile p;
    for (int i = 0; i <= 90; ++i) {
      const double x = -11.25 + 0.25 * i;
      p.x.push_back(x);
      p.value.push_back(convection_wave_stress(x, h, F, c_true, omega_true, k));
    }
    data.push_back({h, p});
  }
  const CwFit plain = fit_convection_wave_global(data, F, {.amplitude = CwAmplitude::per_depth, .scale = CwScale::per_depth});
  const CwFit smoothed = fit_convection_wave_global(
      data, F, {.amplitude = CwAmplitude::per_depth, .scale = CwScale::per_depth, .kernel_width = k});
  ASSERT_TRUE(plain.converged && smoothed.converged);
  EXPECT_GT(plain.omega, omega_true + 0.02);
  EXPECT_NEAR(smoothed.omega, omega_true, 1e-8);
  EXPECT_NEAR(smoothed.c_prime, c_true, 1e-8);
  for (double a : smoothed.depth_amplitudes) EXPECT_NEAR(a, F, 1e-8 * F);
}

TEST(ConvectionWaveFit, PositiveWeightingDropsTheRegionsBelowZero) {
  // A CW profile whose flanks below 5% of the peak are replaced by tension, which the form
  // cannot describe: fitted where it is positive, c' and omega come back exactly; fitted
  // everywhere, the tension squeezes omega.
  std::vector<DepthProfile> data;
  for (double h : depths) {
    Profile p = synthetic(h);
    const double peak = convection_wave_stress(c_true * h, h, F, c_true, omega_true);
    for (std::size_t i = 0; i < p.x.size(); ++i)
      if (p.value[i] < 0.05 * peak) p.value[i] = -0.2 * peak;
    data.push_back({h, p});
  }
  const CwFitOptions o{.amplitude = CwAmplitude::per_depth, .weighting = CwWeighting::positive, .scale = CwScale::per_depth};
  const CwFit fit = fit_convection_wave_global(data, F, o);
  ASSERT_TRUE(fit.converged) << fit.status;
  EXPECT_NEAR(fit.c_prime, c_true, 1e-6);
  EXPECT_NEAR(fit.omega, omega_true, 1e-6);
  const CwFit all = fit_convection_wave_global(data, F, {.amplitude = CwAmplitude::per_depth, .scale = CwScale::per_depth});
  EXPECT_GT(std::abs(all.omega - omega_true), 1e-2);
}

TEST(ConvectionWaveFit, NonConvergenceIsFlaggedNotHidden) {
  const double h = depths[0];
  const CwFit fit = fit_convection_wave(synthetic(h), h, F, {.max_function_evaluations = 1});
  EXPECT_FALSE(fit.converged);
  EXPECT_NE(fit.status.find("not converged"), std::string::npos) << fit.status;
  EXPECT_TRUE(std::isnan(fit.c_prime_error));
  EXPECT_TRUE(std::isnan(fit.omega_error));
  EXPECT_TRUE(std::isnan(fit.residual_norm));
}

TEST(ConvectionWaveFit, WellDeterminedNeedsConvergenceAndBoundedErrors) {
  const double h = depths[0];
  const CwFit good = fit_convection_wave(synthetic(h), h, F);
  EXPECT_TRUE(well_determined(good));
  CwFit loose = good;  // what a single-peaked cut gives: c' ~ 0 with an enormous error
  loose.c_prime = 4e-5;
  loose.c_prime_error = 4e10;
  EXPECT_FALSE(well_determined(loose));
  CwFit wide = good;
  wide.omega_error = 2 * std::max(1.0, wide.omega);
  EXPECT_FALSE(well_determined(wide));
  CwFit unknown = good;
  unknown.omega_error = std::nan("");
  EXPECT_FALSE(well_determined(unknown));
  CwFit degenerate = good;  // a rank-deficient Jacobian's zero error is no error bar
  degenerate.c_prime_error = 0.0;
  EXPECT_FALSE(well_determined(degenerate));
  EXPECT_FALSE(well_determined(fit_convection_wave(synthetic(h), h, F, {.max_function_evaluations = 1})));
}

TEST(ConvectionWaveFit, UnfittableInputThrows) {
  const double h = depths[0];
  Profile zeros = synthetic(h);
  for (double& v : zeros.value) v = 0.0;
  EXPECT_THROW(fit_convection_wave(zeros, h, F), AnalysisError);
  EXPECT_THROW(fit_convection_wave(synthetic(h), -1.0, F), AnalysisError);
  EXPECT_THROW(fit_convection_wave(synthetic(h), h, 0.0), AnalysisError);
  EXPECT_THROW(fit_convection_wave(synthetic(h), h, F, {.omega_start = 0.0}), AnalysisError);
  EXPECT_THROW(fit_convection_wave_global({}, F), AnalysisError);
  // Error bars on some depths but not others mix units in one residual.
  testing::GaussianNoise noise(1);
  auto mixed = synthetic_depths();
  mixed[1].profile = synthetic(depths[1], 0.01, &noise);
  EXPECT_THROW(fit_convection_wave_global(mixed, F), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
