// The analysis end to end on synthetic fields: particles at random positions (no lattice)
// carry a known analytic normal stress, plus a constant background; the true-position
// profiles of the stress stage and the ensemble stage's analysis must give back the shapes,
// peak positions, widths above the background and the convection-wave parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "analysis/convection_wave.hpp"
#include "kernels/core/random.hpp"
#include "stages/ensemble_stage.hpp"

namespace gp {
namespace {

const double F = 5e-5;  // the source force of delta_d = 1e-4
const double L = 16.0;
const std::vector<double> depths{2 * std::numbers::sqrt2, 3 * std::numbers::sqrt2, 5 * std::numbers::sqrt2};

// sigma^{ee} (k/d) as a function of the depth h and the face's in-plane u.
using Field = std::function<double(double h, double u)>;

// A realisation: 40000 particles uniformly at random (seeded), every face seeing field(h, u)
// in its own frame: sigma_xx = f(|r_x|, s r_y) with s the sign of r_x (the minus faces negate
// u, docs/maps.md), and cyclically; mapped by the stress stage's own profile functions at
// every depth, with the background the field was given.
RealisationPtr realisation(std::size_t index, const Field& field, double background, const ResponseSpec& spec) {
  Rng rng(1000 + index);
  StressSample s;
  s.box = PeriodicBox{L};
  s.source = {L / 2, L / 2, L / 2};
  for (int i = 0; i < 40000; ++i) {
    const Vec3 r{L * uniform_unit(rng), L * uniform_unit(rng), L * uniform_unit(rng)};
    s.positions.insert(s.positions.end(), {r.x, r.y, r.z});
    s.weights.push_back(std::numbers::pi / 6);
    const Vec3 d = s.box.minimum_image(r - s.source);
    const auto f = [&](double depth, double u) { return background + field(std::abs(depth), depth < 0 ? -u : u); };
    s.stress.push_back({f(d.x, d.y), f(d.y, d.z), f(d.z, d.x), 0, 0, 0});
  }
  auto u = std::make_shared<Realisation>();
  u->index = index;
  ResponseRun run;
  run.delta_d = 1e-4;
  run.force = F;
  for (double h : spec.depths) {
    DepthMaps d;
    d.depth = h;
    const ProfileSpec ps{h, spec.slab, spec.strip, spec.profile_width};
    d.cut = coarse_grained_cut(s, ps);
    d.radial = coarse_grained_radial(s, ps);
    rescale(d.cut, h, F);
    rescale(d.radial, h, F);
    for (double w : spec.coarse_graining) {
      WidthProfiles wp{w, coarse_grained_cut(s, {h, spec.slab, spec.strip, w}), {}};
      rescale(wp.cut, h, F);
      d.widths.push_back(std::move(wp));
    }
    d.background = background;
    run.depths.push_back(std::move(d));
  }
  std::vector<CutFeatures> features;
  for (const DepthMaps& d : run.depths) features.push_back(cut_features(d, d.cut, F, Baseline::global));
  u->features.push_back(std::move(features));
  u->response.runs.push_back(std::move(run));
  return u;
}

ResponseSummary summarise_field(const Field& field, double background, Baseline baseline = Baseline::global,
                                const std::vector<double>& at = depths) {
  Workflow w;
  w.name = "synthetic";
  w.configs = {{"S", 0}};
  w.realisations = 3;
  w.response.depths = at;
  w.response.slab = 1.0;
  w.response.profile_width = 0.75;
  w.response.coarse_graining = {0.75};
  w.analysis.baseline = baseline;
  w.analysis.bootstrap = 50;
  std::vector<RealisationPtr> all;
  for (std::size_t r = 0; r < w.realisations; ++r) all.push_back(realisation(r, field, background, w.response));
  const EnsembleResults results = summarise(w, all, std::filesystem::temp_directory_path());
  return results.configs.at(0).responses.at(0);
}

// The CW form along the cut with c' = 0.8, omega = 0.15 and A = F; background 30% of the
// shallowest peak (the deep end of the C2 range, relative to the deepest peak it is 3x).
const double c_true = 0.8, omega_true = 0.15;
double cw(double h, double u) { return analysis::convection_wave_stress(u, h, F, c_true, omega_true); }
const double cw_background = 0.3 * analysis::convection_wave_stress(c_true * depths[0], depths[0], F, c_true, omega_true);

// Tolerances (docs/analysis.md, "Tests"): 40000 particles in 16^3 d^3 put ~50 particles per
// d in the strip over the six faces; positions to 0.1 d, FWHM to 5%, c' to 3%, omega to 15%.
TEST(SyntheticFields, ConvectionWaveAboveABackgroundIsRecovered) {
  const ResponseSummary s = summarise_field(cw, cw_background);
  ASSERT_EQ(s.depths.size(), 3u);
  for (const DepthSummary& d : s.depths) {
    SCOPED_TRACE("h = " + std::to_string(d.depth));
    ASSERT_EQ(d.features.shape, "double") << d.features.note;
    for (const std::string& shape : d.realisation_shapes) EXPECT_EQ(shape, "double");
    EXPECT_NEAR(d.features.peak_x[0], -c_true * d.depth, 0.1);
    EXPECT_NEAR(d.features.peak_x[1], c_true * d.depth, 0.1);
    // Above the background each peak is the model's Gaussian smoothed by the kernel.
    const double fwhm = 2 * std::sqrt(2 * std::log(2.0)) * std::hypot(omega_true * d.depth, 0.75);
    EXPECT_NEAR(d.features.width, fwhm, 0.05 * fwhm);
    EXPECT_NEAR(d.background.mean, cw_background, 1e-15);
    EXPECT_FALSE(d.cw_peaks_missed);
  }
  ASSERT_TRUE(s.cw_global && s.cw_global->converged) << (s.cw_global ? s.cw_global->status : "no fit");
  EXPECT_TRUE(s.cw_global_well_determined);
  EXPECT_NEAR(s.cw_global->c_prime, c_true, 0.03 * c_true);
  EXPECT_NEAR(s.cw_global->omega, omega_true, 0.15 * omega_true);
  for (double a : s.cw_global->depth_amplitudes) EXPECT_NEAR(a, F, 0.15 * F);
  // W grows as sqrt((omega h)^2 + w^2), Delta r as 2 c' h: the exponents of the power laws.
  ASSERT_TRUE(s.separation_power);
  EXPECT_NEAR(s.separation_power->exponent, 1.0, 0.03);
  EXPECT_EQ(s.separation_power->dof, 1u);
}

// Near a finite source the cut is one lobe (the paper's Fig. 2 at 2 sqrt2), deeper the CW's
// double peak: the global fit takes the double-peaked depths only, and gives back their c' and
// omega as a well-determined fit (with the single lobe in it, it would be neither).
TEST(SyntheticFields, GlobalFitLeavesTheSingleLobeNearTheSourceOut) {
  const double s2 = std::numbers::sqrt2;
  const std::vector<double> at{2 * s2, 3 * s2, 4 * s2, 5 * s2};
  const auto field = [](double h, double u) {
    if (h < 3.5) return 2 * cw(h, 0.0) * std::exp(-0.5 * u * u / (0.4 * h * 0.4 * h));
    return cw(h, u);
  };
  const ResponseSummary s = summarise_field(field, cw_background, Baseline::global, at);
  ASSERT_EQ(s.depths.size(), 4u);
  EXPECT_EQ(s.depths[0].features.shape, "single");
  for (std::size_t k = 1; k < 4; ++k) EXPECT_EQ(s.depths[k].features.shape, "double");
  ASSERT_TRUE(s.cw_global && s.cw_global->converged) << (s.cw_global ? s.cw_global->status : "no fit");
  EXPECT_TRUE(s.cw_global_well_determined);
  EXPECT_EQ(s.cw_global->depth_amplitudes.size(), 3u);
  EXPECT_NEAR(s.cw_global->c_prime, c_true, 0.03 * c_true);
  EXPECT_NEAR(s.cw_global->omega, omega_true, 0.15 * omega_true);
  EXPECT_TRUE(s.intervals.at("c_prime").lo <= c_true * 1.03 && s.intervals.at("c_prime").hi >= c_true * 0.97);
}

TEST(SyntheticFields, MeasuredFromZeroTheBackgroundWidensTheDeepPeaks) {
  const ResponseSummary none = summarise_field(cw, cw_background, Baseline::none);
  const ResponseSummary global = summarise_field(cw, cw_background, Baseline::global);
  // At the deepest depth the background exceeds the peak's own height: from zero the half
  // height lies below the background and the "width" is far too large, or does not exist.
  const CutFeatures& deep_none = none.depths[2].features;
  const CutFeatures& deep_global = global.depths[2].features;
  EXPECT_TRUE(!std::isfinite(deep_none.width) || deep_none.width > 1.5 * deep_global.width);
}

TEST(SyntheticFields, GaussianOnTheAxisIsSingleAndASameSidePairIsOneSided) {
  const ResponseSummary axis = summarise_field([](double h, double u) { return F / (h * h) * std::exp(-u * u / (2 * 0.5 * h * 0.5 * h)); }, 0.0);
  for (const DepthSummary& d : axis.depths) {
    EXPECT_EQ(d.features.shape, "single") << d.depth;
    const double fwhm = 2 * std::sqrt(2 * std::log(2.0)) * std::hypot(0.5 * d.depth, 0.75);
    EXPECT_NEAR(d.features.width, fwhm, 0.05 * fwhm) << d.depth;
  }
  EXPECT_FALSE(axis.cw_global_well_determined);  // a single-peaked cut determines no c'
  // Two Gaussians on the same side, at 0.33 h and 0.8 h (C2 seed 1 at 5 sqrt2: 2.36 and 4.82):
  // one-sided, not double; the same pair mirrored to the other side as well: irregular.
  auto bump = [](double h, double u, double c) {
    const double s = std::max(0.1 * h, 0.6);
    return std::exp(-(u - c * h) * (u - c * h) / (2 * s * s));
  };
  const ResponseSummary pair = summarise_field([&](double h, double u) { return F / (h * h) * (bump(h, u, 0.33) + 0.9 * bump(h, u, 0.8)); }, 0.0);
  // (At the shallower depths the kernel merges the pair into one off-axis lobe: still
  // one-sided; at 5 sqrt2 both maxima are resolved.)
  for (const DepthSummary& d : pair.depths) {
    EXPECT_EQ(d.features.shape, "one-sided") << d.depth;
    EXPECT_TRUE(std::isnan(d.features.width));
  }
  const CutFeatures& deep = pair.depths[2].features;
  ASSERT_EQ(deep.peak_x.size(), 2u);
  EXPECT_NEAR(deep.peak_x[0], 0.33 * depths[2], 0.15);
  EXPECT_NEAR(deep.peak_x[1], 0.8 * depths[2], 0.15);
  const ResponseSummary both = summarise_field(
      [&](double h, double u) {
        return F / (h * h) * (bump(h, std::abs(u), 0.33) + 0.9 * bump(h, std::abs(u), 0.8));
      },
      0.0);
  EXPECT_EQ(both.depths[2].features.shape, "irregular");
}

}  // namespace
}  // namespace gp
