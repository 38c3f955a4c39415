#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

#include "kernels/core/box.hpp"
#include "kernels/core/fast_image.hpp"

namespace gp {

TEST(PeriodicBox, MinimumImageAtEdgesAndCorners) {
  const PeriodicBox box{10.0};
  // Across one face: 9.9 and 0.1 are 0.2 apart through the boundary.
  EXPECT_NEAR(box.separation({9.9, 5, 5}, {0.1, 5, 5}).x, 0.2, 1e-12);
  EXPECT_NEAR(box.separation({0.1, 5, 5}, {9.9, 5, 5}).x, -0.2, 1e-12);
  // Corner to opposite corner: every component wraps.
  const Vec3 d = box.separation({0.05, 0.05, 0.05}, {9.95, 9.95, 9.95});
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(d[a], -0.1, 1e-12);
  EXPECT_NEAR(norm(d), std::sqrt(3.0) * 0.1, 1e-12);
  // Separations far beyond one box still fold into [-L/2, L/2).
  EXPECT_NEAR(box.minimum_image(37.0), -3.0, 1e-12);
  EXPECT_NEAR(box.minimum_image(-26.0), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(box.minimum_image(5.0), -5.0);  // the half-open convention
}

TEST(PeriodicBox, WrapStaysInHalfOpenBox) {
  const PeriodicBox box{22.6};
  for (double x : {-1e-17, -22.6, 22.6, 45.2 - 1e-14, 0.0, 11.3, 1e5}) {
    const double w = box.wrap(x);
    EXPECT_GE(w, 0.0) << x;
    EXPECT_LT(w, box.L) << x;
  }
}

// The hot loops' image (multiply by 1/L, round to nearest) must give the box's image to the bit
// for every separation whose image lies within the neighbour cut-off (< L/2), scalar and in
// lanes. Separations come from coordinates in [0, L), so dx lies in (-L, L).
TEST(FastImage, HasTheBoxBitsInReach) {
  std::mt19937_64 rng(5);
  for (const double L : {2.7, 7.3, 22.90071, 40.0}) {
    const PeriodicBox box{L};
    const FastImage image(L);
    const double reach = 0.4999 * L;
    std::uniform_real_distribution<double> x(0.0, L), offset(-reach, reach);
    std::size_t checked = 0;
    for (int t = 0; t < 200000; ++t) {
      const double xi = x(rng);
      const double xj = box.wrap(xi + offset(rng));  // a partner within reach, through the edges
      const double dx = xj - xi;
      const double want = box.minimum_image(dx);
      ASSERT_LT(std::abs(want), 0.5 * L);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(image(dx)), std::bit_cast<std::uint64_t>(want))
          << "L " << L << " dx " << dx;
      Lanes lanes(dx);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(static_cast<double>(image(lanes)[0])),
                std::bit_cast<std::uint64_t>(want));
      ++checked;
    }
    // Edge cases: a whisker inside the box on either side, and zero (x - x is +0, never -0).
    for (const double dx : {0.0, L - 1e-12, -(L - 1e-12), 1e-300, -1e-300, reach, -reach}) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(image(dx)), std::bit_cast<std::uint64_t>(box.minimum_image(dx)))
          << "L " << L << " dx " << dx;
    }
    EXPECT_EQ(checked, 200000u);
  }
}

}  // namespace gp
