#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "kernels/stress/profiles.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A square map with centres at -K p .. K p and value/weight given by functions of the
// integer pixel offsets (ku, kv).
template <class Value, class Weight>
StressMap make_map(std::ptrdiff_t K, double p, const Value& value, const Weight& weight) {
  StressMap m;
  m.nu = m.nv = static_cast<std::size_t>(2 * K + 1);
  m.pixel = p;
  m.first_u = m.first_v = -K;
  for (std::ptrdiff_t kv = -K; kv <= K; ++kv)
    for (std::ptrdiff_t ku = -K; ku <= K; ++ku) {
      const double w = weight(ku, kv);
      m.weight.push_back(w);
      m.value.push_back(w > 0 ? value(ku, kv) : nan);
    }
  return m;
}

TEST(Profiles, CentralCutOfASeparableFieldPoolsTheStripRows) {
  // value A(u) B(v), weight depending on the row; column ku = 3 is empty in row kv = 1.
  const auto A = [](double u) { return 1 + u * u; };
  const auto B = [](double v) { return 2 - v; };
  const auto Wrow = [](std::ptrdiff_t kv) { return 1.0 + static_cast<double>(kv + 10); };
  const double p = 0.5;
  const StressMap m = make_map(
      10, p, [&](std::ptrdiff_t ku, std::ptrdiff_t kv) { return A(ku * p) * B(kv * p); },
      [&](std::ptrdiff_t ku, std::ptrdiff_t kv) { return ku == 3 && kv == 1 ? 0.0 : Wrow(kv); });
  // strip 1.6: rows |kv| p < 0.8, i.e. kv = -1, 0, 1 (kv = +-2 at |v| = 1 would change the result).
  const Profile1D cut = central_cut(m, 1.6);
  ASSERT_EQ(cut.x.size(), 21u);
  for (std::size_t i = 0; i < 21; ++i) {
    const std::ptrdiff_t ku = static_cast<std::ptrdiff_t>(i) - 10;
    EXPECT_DOUBLE_EQ(cut.x[i], ku * p);
    double sw = 0, swb = 0;
    for (std::ptrdiff_t kv = -1; kv <= 1; ++kv) {
      if (ku == 3 && kv == 1) continue;
      sw += Wrow(kv);
      swb += Wrow(kv) * B(kv * p);
    }
    EXPECT_NEAR(cut.value[i], A(ku * p) * swb / sw, 1e-13) << "u = " << cut.x[i];
    EXPECT_NEAR(cut.weight[i], sw, 1e-13);
  }
  // strip 1 = 2 p: |v| < 0.5 strictly, so only the row through the source.
  const Profile1D narrow = central_cut(m, 1.0);
  for (std::size_t i = 0; i < 21; ++i) EXPECT_NEAR(narrow.value[i], A(narrow.x[i]) * B(0), 1e-13);
}

TEST(Profiles, CentralCutIsNaNWhereTheStripIsEmpty) {
  const StressMap m = make_map(
      3, 1.0, [](std::ptrdiff_t, std::ptrdiff_t) { return 4.0; },
      [](std::ptrdiff_t ku, std::ptrdiff_t kv) { return ku == -2 && kv == 0 ? 0.0 : 1.0; });
  const Profile1D cut = central_cut(m, 1.0);
  EXPECT_TRUE(std::isnan(cut.value[1]));
  EXPECT_EQ(cut.weight[1], 0.0);
  EXPECT_EQ(cut.value[0], 4.0);
}

TEST(Profiles, AzimuthalMeanOfARadialField) {
  // value r^2 with unit weights: ring k holds the pixels with k b <= r < (k+1) b, and its
  // mean is counted here with integer arithmetic on (ku, kv).
  const double p = 0.25, b = 0.61;  // (b/p k)^2 is never an integer: no pixel on a ring edge
  const std::ptrdiff_t K = 20;      // inscribed radius (K + 1/2) p = 5.125: 8 complete rings
  const StressMap m = make_map(
      K, p,
      [&](std::ptrdiff_t ku, std::ptrdiff_t kv) { return static_cast<double>(ku * ku + kv * kv) * p * p; },
      [](std::ptrdiff_t, std::ptrdiff_t) { return 1.0; });
  const Profile1D prof = azimuthal_mean(m, b);
  ASSERT_EQ(prof.x.size(), 8u);
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_DOUBLE_EQ(prof.x[k], (static_cast<double>(k) + 0.5) * b);
    long count = 0, sum = 0;
    for (long ku = -K; ku <= K; ++ku)
      for (long kv = -K; kv <= K; ++kv) {
        const long n2 = ku * ku + kv * kv;  // r^2 / p^2; ring bounds (k b / p)^2 = (2.44 k)^2
        const double lo = 2.44 * static_cast<double>(k), hi = 2.44 * static_cast<double>(k + 1);
        if (static_cast<double>(n2) >= lo * lo && static_cast<double>(n2) < hi * hi) ++count, sum += n2;
      }
    ASSERT_GT(count, 0);
    EXPECT_NEAR(prof.value[k], static_cast<double>(sum) / static_cast<double>(count) * p * p, 1e-12) << k;
    EXPECT_DOUBLE_EQ(prof.weight[k], static_cast<double>(count));
  }
}

TEST(Profiles, AzimuthalMeanOfARingConstantFieldIsExactWithAnyWeights) {
  const double p = 0.5, b = 1.0;
  const StressMap m = make_map(
      9, p, [&](std::ptrdiff_t ku, std::ptrdiff_t kv) { return std::floor(std::hypot(ku * p, kv * p) / b); },
      [](std::ptrdiff_t ku, std::ptrdiff_t kv) {
        return 1.0 + static_cast<double>((ku * 7 + kv * 3 + 100) % 5);
      });
  const Profile1D prof = azimuthal_mean(m, b);
  ASSERT_EQ(prof.x.size(), 4u);  // inscribed radius 4.75
  for (std::size_t k = 0; k < prof.x.size(); ++k) EXPECT_DOUBLE_EQ(prof.value[k], static_cast<double>(k));
}

TEST(Profiles, RescaleMultipliesByDepthSquaredOverForce) {
  Profile1D prof{{0, 1, 2}, {1.0, nan, -2.0}, {1, 0, 1}};
  rescale(prof, 3.0, 0.5);
  EXPECT_DOUBLE_EQ(prof.value[0], 18.0);
  EXPECT_TRUE(std::isnan(prof.value[1]));
  EXPECT_DOUBLE_EQ(prof.value[2], -36.0);
  EXPECT_EQ(prof.weight[0], 1.0);
}

TEST(Profiles, BadInputIsRejectedNamingTheParameter) {
  const StressMap m = make_map(
      3, 1.0, [](std::ptrdiff_t, std::ptrdiff_t) { return 1.0; },
      [](std::ptrdiff_t, std::ptrdiff_t) { return 1.0; });
  EXPECT_NE(test::invalid_argument_message([&] { central_cut(m, 0.0); }).find("strip"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { azimuthal_mean(m, -1.0); }).find("bin"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { azimuthal_mean(m, 4.0); }).find("inscribed radius 3.5"), std::string::npos);
  StressMap bad = m;
  bad.value.pop_back();
  EXPECT_NE(test::invalid_argument_message([&] { central_cut(bad, 1.0); }).find("sizes"), std::string::npos);
  StressMap side = m;
  side.first_v = 1;  // rows at v = 1 .. 7: none within the strip
  EXPECT_NE(test::invalid_argument_message([&] { central_cut(side, 1.0); }).find("strip"), std::string::npos);
  Profile1D prof{{0}, {1}, {1}};
  EXPECT_NE(test::invalid_argument_message([&] { rescale(prof, 2.0, 0.0); }).find("F"), std::string::npos);
  EXPECT_NE(test::invalid_argument_message([&] { rescale(prof, -1.0, 1.0); }).find("depth"), std::string::npos);
}

}  // namespace
}  // namespace gp
