#include <gtest/gtest.h>

#include <cmath>

#include "render/colour_maps.hpp"
#include "render/render_error.hpp"

namespace gp::render {
namespace {

double distance(Rgb a, Rgb b) { return std::hypot(a.r - b.r, a.g - b.g, a.b - b.b); }

TEST(ColourMaps, NamesDefaultFirstAndUnknownNameError) {
  EXPECT_EQ(colour_map_names(), (std::vector<std::string>{"rdbu", "puor", "cividis", "gray"}));
  try {
    colour_map("jet");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(), "unknown colour map 'jet'; choose one of: rdbu, puor, cividis, gray");
  }
}

TEST(ColourMaps, DivergingMapsAreWhiteAtZeroAndSigned) {
  for (const char* name : {"rdbu", "puor"}) {
    const ColourMap& m = colour_map(name);
    EXPECT_TRUE(m.diverging);
    EXPECT_EQ(colour_at(m, 0.5), (Rgb{247, 247, 247})) << name;  // the centre: zero
    EXPECT_NE(colour_at(m, 0.0), colour_at(m, 1.0));
  }
  // RdBu: tension (negative) blue, compression (positive) red.
  EXPECT_GT(colour_at(colour_map("rdbu"), 0.0).b, colour_at(colour_map("rdbu"), 0.0).r);
  EXPECT_GT(colour_at(colour_map("rdbu"), 1.0).r, colour_at(colour_map("rdbu"), 1.0).b);
  EXPECT_FALSE(colour_map("cividis").diverging);
  EXPECT_EQ(colour_at(colour_map("gray"), 0.0), kWhite);  // the paper's: darker = larger
  EXPECT_EQ(colour_at(colour_map("gray"), 1.0), kBlack);
}

// The no-data colour is never a colour of its map: at least 40 levels (Euclidean, RGB) from
// every colour the map takes, the zero colour included.
TEST(ColourMaps, NoDataIsNoColourOfTheMap) {
  for (const std::string& name : colour_map_names()) {
    const ColourMap& m = colour_map(name);
    double nearest = 1e9;
    for (int k = 0; k <= 1000; ++k) nearest = std::min(nearest, distance(m.no_data, colour_at(m, k / 1000.0)));
    EXPECT_GT(nearest, 40.0) << name;
  }
}

// Lightness (Rec. 709 luma) rises monotonically along the sequential maps, and away from the
// centre on both sides of the diverging ones: no false boundaries.
TEST(ColourMaps, LightnessIsMonotonic) {
  const auto luma = [](Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
  for (const char* name : {"cividis", "rdbu", "puor"}) {
    const ColourMap& m = colour_map(name);
    for (int k = 0; k < 100; ++k) {
      const double t0 = k / 100.0, t1 = (k + 1) / 100.0;
      const double a = luma(colour_at(m, t0)), b = luma(colour_at(m, t1));
      const bool rising = !m.diverging || t1 <= 0.5;
      EXPECT_TRUE(rising ? a <= b + 1.0 : a + 1.0 >= b) << name << " at " << t0;
    }
  }
}

TEST(ColourMaps, InterpolatesBetweenStopsAndClamps) {
  const ColourMap& m = colour_map("rdbu");
  const Rgb a = m.stops[2], b = m.stops[3];
  const Rgb mid = colour_at(m, 2.5 / (m.stops.size() - 1));
  EXPECT_EQ(mid.r, static_cast<int>(std::lround(0.5 * (a.r + b.r))));
  EXPECT_EQ(colour_at(m, -3.0), m.stops.front());
  EXPECT_EQ(colour_at(m, 7.0), m.stops.back());
  EXPECT_EQ(colour_at(m, NAN), m.stops.front());
}

}  // namespace
}  // namespace gp::render
