#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "kernels/core/random.hpp"
#include "kernels/stress/profiles.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A field whose normal component on every face, in that face's frame (u, v) (docs/maps.md:
// +x sees (r_y, r_z), +y (r_z, r_x), +z (r_x, r_y), the minus faces the negatives), is
// g(u, v): sigma_xx = g(r_y, r_z), sigma_yy = g(r_z, r_x), sigma_zz = g(r_x, r_y). For g even
// under (u, v) -> (-u, -v) the minus faces see the same g.
using Face2D = std::function<double(double u, double v)>;

// n particles uniformly at random in a box of side L (seeded), random volumes, the field g.
StressSample random_sample(std::size_t n, double L, const Face2D& g, std::uint64_t seed) {
  Rng rng(seed);
  StressSample s;
  s.box = PeriodicBox{L};
  s.source = {0.3 * L, 0.6 * L, 0.45 * L};
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 r;
    for (int a = 0; a < 3; ++a) r[static_cast<std::size_t>(a)] = L * uniform_unit(rng);
    s.positions.insert(s.positions.end(), {r.x, r.y, r.z});
    s.weights.push_back(0.5 + uniform_unit(rng));
    const Vec3 d = s.box.minimum_image(r - s.source);
    s.stress.push_back({g(d.y, d.z), g(d.z, d.x), g(d.x, d.y), 0.7, -0.2, 0.1});
  }
  return s;
}

double gaussian(double x, double sd) { return std::exp(-x * x / (2 * sd * sd)); }

TEST(TrueProfiles, ConstantFieldIsReproducedExactlyOnRandomPositions) {
  const StressSample s = random_sample(20000, 12.0, [](double, double) { return 2.5; }, 7);
  for (double w : {0.5, 1.0, 3.0}) {
    const ProfileSpec spec{2.0, 1.0, 1.0, w};
    const Profile1D cut = coarse_grained_cut(s, spec);
    const Profile1D radial = coarse_grained_radial(s, spec);
    ASSERT_EQ(cut.x.size(), 2 * 120 + 1u);  // |x| <= L/2 in steps of 0.05
    EXPECT_DOUBLE_EQ(cut.x.front(), -6.0);
    EXPECT_DOUBLE_EQ(cut.x[120], 0.0);
    ASSERT_EQ(radial.x.size(), 121u);
    for (const Profile1D* p : {&cut, &radial})
      for (std::size_t k = 0; k < p->x.size(); ++k) {
        ASSERT_TRUE(std::isfinite(p->value[k])) << "w " << w << " x " << p->x[k];
        EXPECT_NEAR(p->value[k], 2.5, 1e-13);
      }
  }
}

// With particles uniform along the cut, the Gaussian coarse-graining of a field g(u) is its
// convolution with the normalised Gaussian (the weights cancel in the ratio): for g a
// Gaussian of standard deviation a, one of standard deviation sqrt(a^2 + w^2) and height
// a / sqrt(a^2 + w^2). The random positions add a sampling scatter of ~1e-2 here.
TEST(TrueProfiles, CutOfAGaussianFieldIsItsConvolutionWithTheKernel) {
  const double L = 16.0, a = 1.2;
  const StressSample s = random_sample(80000, L, [&](double u, double) { return gaussian(u - 2.0, a) + gaussian(u + 2.0, a); }, 11);
  for (double w : {0.5, 0.75, 1.0}) {
    const Profile1D cut = coarse_grained_cut(s, {3.0, 1.0, 1.0, w});
    const double sd = std::hypot(a, w);
    double worst = 0;
    for (std::size_t k = 0; k < cut.x.size(); ++k) {
      const double x = cut.x[k];
      const double truth = a / sd * (gaussian(x - 2.0, sd) + gaussian(x + 2.0, sd));
      worst = std::max(worst, std::abs(cut.value[k] - truth));
    }
    EXPECT_LT(worst, 0.03) << "w = " << w;
  }
}

TEST(TrueProfiles, CutIsPeriodicAcrossTheBoxEdge) {
  // A bump centred on u = L/2 (= -L/2): the cut must show its two halves at both ends, as the
  // convolution of the periodised bump.
  const double L = 12.0, a = 0.8, w = 0.75;
  const auto bump = [&](double u, double) { return gaussian(std::remainder(u - L / 2, L), a); };
  const StressSample s = random_sample(60000, L, bump, 5);
  const Profile1D cut = coarse_grained_cut(s, {2.5, 1.0, 1.0, w});
  const double sd = std::hypot(a, w);
  for (std::size_t k = 0; k < cut.x.size(); ++k) {
    const double x = cut.x[k];
    const double truth = a / sd * (gaussian(x - L / 2, sd) + gaussian(x + L / 2, sd));
    EXPECT_NEAR(cut.value[k], truth, 0.03) << "x = " << x;
  }
  EXPECT_NEAR(cut.value.front(), cut.value.back(), 0.03);
}

// The azimuthal profile smooths in the in-plane radius; with a uniform areal density the number
// of particles at radius r grows as r, so it is int q(r') r' G(r - r') dr' / int r' G dr'
// (computed here by the trapezoidal rule, independently of the code).
TEST(TrueProfiles, RadialProfileOfARingField) {
  const double L = 16.0, w = 0.75;
  const auto q = [](double r) { return gaussian(r - 3.0, 0.9); };
  const StressSample s = random_sample(80000, L, [&](double u, double v) { return q(std::hypot(u, v)); }, 3);
  const Profile1D radial = coarse_grained_radial(s, {4.0, 1.0, 1.0, w});
  for (std::size_t k = 0; k < radial.x.size(); ++k) {
    const double r = radial.x[k];
    if (r > L / 2 - 5 * w) break;  // beyond, the square box clips the rings
    double num = 0, den = 0;
    for (double t = 0; t < r + 6 * w; t += 1e-3) {
      const double g = t * gaussian(r - t, w);
      num += g * q(t);
      den += g;
    }
    EXPECT_NEAR(radial.value[k], num / den, 0.03) << "r = " << r;
  }
}

TEST(TrueProfiles, OnlyTheStripAndTheSlabCount) {
  // Particles inside the strip and slab carry 1, all others 100: any leak shows.
  const double L = 10.0, h = 2.0;
  Rng rng(2);
  StressSample s;
  s.box = PeriodicBox{L};
  s.source = {5, 5, 5};
  for (int i = 0; i < 30000; ++i) {
    Vec3 r{L * uniform_unit(rng), L * uniform_unit(rng), L * uniform_unit(rng)};
    s.positions.insert(s.positions.end(), {r.x, r.y, r.z});
    s.weights.push_back(1.0);
    const Vec3 d = s.box.minimum_image(r - s.source);
    SymTensor t{};
    // face +x: depth r_x, v = r_z; the others by the cyclic frames; minus faces negated.
    for (int n = 0; n < 3; ++n) {
      const double depth = std::abs(d[static_cast<std::size_t>(n)]);
      const double v = d[static_cast<std::size_t>((n + 2) % 3)];
      t[static_cast<std::size_t>(n)] = std::abs(depth - h) < 0.5 && std::abs(v) < 0.4 ? 1.0 : 100.0;
    }
    s.stress.push_back(t);
  }
  const Profile1D cut = coarse_grained_cut(s, {h, 1.0, 0.8, 0.5});
  for (double v : cut.value) EXPECT_DOUBLE_EQ(v, 1.0);
}

TEST(TrueProfiles, BackgroundPoolsTheGlobalStressOfEachFaceBySlabVolume) {
  const double L = 10.0, h = 3.0, slab = 1.0;
  Rng rng(9);
  StressSample s;
  s.box = PeriodicBox{L};
  s.source = {1, 2, 3};
  std::array<double, 3> sum{0, 0, 0};
  for (int i = 0; i < 5000; ++i) {
    s.positions.insert(s.positions.end(), {L * uniform_unit(rng), L * uniform_unit(rng), L * uniform_unit(rng)});
    s.weights.push_back(0.5 + uniform_unit(rng));
    SymTensor t{uniform_unit(rng), 2 * uniform_unit(rng), -uniform_unit(rng), 0, 0, 0};
    for (int a = 0; a < 3; ++a) sum[static_cast<std::size_t>(a)] += t[static_cast<std::size_t>(a)];
    s.stress.push_back(t);
  }
  const std::array<double, 3> mean = mean_normal_stress(s);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(mean[static_cast<std::size_t>(a)], sum[static_cast<std::size_t>(a)] / 5000, 1e-15);
  // Slab membership counted here from the coordinates: axis n, either sign.
  double wb = 0, w = 0;
  for (std::size_t i = 0; i < s.weights.size(); ++i)
    for (int n = 0; n < 3; ++n)
      for (double sign : {1.0, -1.0}) {
        const double depth = sign * s.box.minimum_image(s.positions[3 * i + static_cast<std::size_t>(n)] - s.source[static_cast<std::size_t>(n)]);
        if (std::abs(s.box.minimum_image(depth - h)) < slab / 2) {
          wb += s.weights[i] * mean[static_cast<std::size_t>(n)];
          w += s.weights[i];
        }
      }
  EXPECT_NEAR(slab_background(s, h, slab), wb / w, 1e-14);
}

TEST(TrueProfiles, BadInputIsRejectedNamingTheParameter) {
  const StressSample s = random_sample(3000, 10.0, [](double, double) { return 1.0; }, 1);
  using test::invalid_argument_message;
  EXPECT_NE(invalid_argument_message([&] { coarse_grained_cut(s, {2.0, 1.0, 1.0, 0.0}); }).find("coarse-graining width 0"),
            std::string::npos);
  EXPECT_NE(invalid_argument_message([&] { coarse_grained_cut(s, {2.0, 1.0, 1.0, 2.6}); }).find("L/4 = 2.5"),
            std::string::npos);
  EXPECT_NE(invalid_argument_message([&] { coarse_grained_radial(s, {6.0, 1.0, 1.0, 1.0}); }).find("depth 6"),
            std::string::npos);
  EXPECT_NE(invalid_argument_message([&] { coarse_grained_cut(s, {2.0, 1.0, -1.0, 1.0}); }).find("strip"),
            std::string::npos);
  // Density 3 / d^3, slab 1: a strip of 0.02 d holds ~ 6 x 0.06 x 10 = 3.6 particles, below
  // one per width (10 for w = 1).
  const std::string thin = invalid_argument_message([&] { coarse_grained_cut(s, {2.0, 1.0, 0.02, 1.0}); });
  EXPECT_NE(thin.find("strip 0.02 holds"), std::string::npos) << thin;
  EXPECT_NE(thin.find("per coarse-graining width"), std::string::npos) << thin;
  EXPECT_NO_THROW(coarse_grained_cut(s, {2.0, 1.0, 1.0, 1.0}));
}

TEST(TrueProfiles, RescaleMultipliesByDepthSquaredOverForce) {
  Profile1D prof{{0, 1, 2}, {1.0, nan, -2.0}, {1, 0, 1}};
  rescale(prof, 3.0, 0.5);
  EXPECT_DOUBLE_EQ(prof.value[0], 18.0);
  EXPECT_TRUE(std::isnan(prof.value[1]));
  EXPECT_DOUBLE_EQ(prof.value[2], -36.0);
  EXPECT_EQ(prof.weight[0], 1.0);
  EXPECT_NE(test::invalid_argument_message([&] { rescale(prof, 2.0, 0.0); }).find("F"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { rescale(prof, -1.0, 1.0); }).find("depth"), std::string::npos);
}

}  // namespace
}  // namespace gp
