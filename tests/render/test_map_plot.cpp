#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/map_plot.hpp"
#include "render/png_reader.hpp"
#include "render/render_error.hpp"
#include "test_output.hpp"

namespace gp::render {
namespace {

// A signed field on a 45 x 45 grid of 0.5 d over [-11.25, 11.25]^2: a ring of compression of
// radius r0 with tension on the axis; every other pixel empty, as a one-layer slab leaves them.
// A small tilt breaks the grid's eightfold symmetry, so that no two values tie at a quantile.
double field(double x, double y, double r0) {
  const double r = std::hypot(x, y);
  return std::exp(-(r - r0) * (r - r0) / 2) - 0.4 * std::exp(-r * r / 2) + 1e-3 * (x + 0.37 * y);
}

MapPanel pixel_panel(double r0, std::string title, bool checker = true) {
  MapPanel p;
  p.title = std::move(title);
  p.x = {"x", "d"};
  p.y = {"y", "d"};
  p.x_min = p.y_min = -11.25;
  p.x_max = p.y_max = 11.25;
  PixelGrid g;
  g.nx = g.ny = 45;
  g.x_min = g.y_min = -11.25;
  g.x_max = g.y_max = 11.25;
  for (int iy = 0; iy < 45; ++iy)
    for (int ix = 0; ix < 45; ++ix)
      g.values.push_back(checker && (ix + iy) % 2 ? NAN : field(-11 + 0.5 * ix, -11 + 0.5 * iy, r0));
  p.pixels = g;
  p.marks = {{0.0, 0.0}};
  return p;
}

MapPanel disc_panel(double r0, std::string title) {
  MapPanel p = pixel_panel(r0, std::move(title));
  p.pixels.reset();
  for (int i = -11; i <= 11; ++i)
    for (int j = -11; j <= 11; ++j)
      if ((i + j) % 2 == 0) p.discs.push_back({0.7 * i, 0.7 * j, 0.49, field(0.7 * i, 0.7 * j, r0)});
  return p;
}

MapFigure fig2_like(bool discs) {
  MapFigure fig;
  std::vector<MapPanel> row;
  for (double r0 : {2.0, 3.0, 5.0})
    row.push_back(discs ? disc_panel(r0, "h = " + std::to_string(static_cast<int>(r0)) + " d")
                        : pixel_panel(r0, "h = " + std::to_string(static_cast<int>(r0)) + " d"));
  fig.rows.push_back(row);
  MapPanel side = pixel_panel(3, "side view", false);
  side.y = {"depth", "d"};
  side.y_min = side.pixels->y_min = 0;
  side.y_down = true;
  side.pixels->ny = 23;
  side.pixels->values.resize(45 * 23);
  side.y_max = side.pixels->y_max = 11.5;
  fig.rows.push_back({side});
  std::vector<MapPanel> all = fig.rows[0];
  all.push_back(side);
  fig.scale = colour_scale(colour_map("rdbu"), all, std::nullopt, "σ h#u2#d / F");
  return fig;
}

TEST(MapPlot, DivergingScaleIsSymmetricAboutZeroAndRobustToOutliers) {
  MapFigure fig = fig2_like(false);
  EXPECT_DOUBLE_EQ(fig.scale.lo, -fig.scale.hi);
  std::vector<double> magnitudes;
  for (const auto& row : fig.rows)
    for (const MapPanel& p : row)
      for (double v : p.pixels->values)
        if (std::isfinite(v)) magnitudes.push_back(std::abs(v));
  std::sort(magnitudes.begin(), magnitudes.end());
  // kScaleQuantile of the values inside, the rest in the end colours (and marked so).
  std::size_t inside = 0;
  for (double m : magnitudes) inside += m <= fig.scale.hi;
  EXPECT_NEAR(static_cast<double>(inside) / magnitudes.size(), kScaleQuantile, 0.002);
  EXPECT_TRUE(fig.scale.clipped_high);
  // One particle a hundred times hotter than the rest does not move the scale.
  std::vector<MapPanel> panels = fig.rows[0];
  const double before = colour_scale(colour_map("rdbu"), panels, std::nullopt, "σ").hi;
  panels[0].pixels->values[100] = 100.0;
  EXPECT_NEAR(colour_scale(colour_map("rdbu"), panels, std::nullopt, "σ").hi, before, 0.05 * before);
  // A sequential map takes the data's own extent; a given range wins.
  const ColourScale seq = colour_scale(colour_map("cividis"), fig.rows[0], std::nullopt, "σ");
  EXPECT_LT(seq.lo, 0.0);
  EXPECT_GT(seq.hi + seq.lo, 0.0);
  const ColourScale given = colour_scale(colour_map("rdbu"), fig.rows[0], std::pair{-0.2, 0.3}, "σ");
  EXPECT_EQ(given.lo, -0.2);
  EXPECT_EQ(given.hi, 0.3);
  EXPECT_THROW(colour_scale(colour_map("rdbu"), fig.rows[0], std::pair{0.3, 0.3}, "σ"), RenderError);
}

TEST(MapPlot, PanelsKeepTheDataAspectAndTheTextSize) {
  const MapFigure fig = fig2_like(false);
  const MapFigureLayout L = layout_map_figure(fig, 80);
  ASSERT_EQ(L.frames.size(), 2u);
  ASSERT_EQ(L.frames[0].size(), 3u);
  for (const auto& row : L.frames)
    for (const Frame& f : row) EXPECT_NEAR(f.x_per_mm(), std::abs(f.y_per_mm()), 1e-9);  // circles stay round
  EXPECT_LE(L.frames[1][0].box.right(), 80.0);
  EXPECT_LE(L.colour_bar.right(), L.no_data_key.x);
  EXPECT_LE(L.no_data_key.right(), 80.0);
  EXPECT_GT(L.page_height_mm, L.colour_bar.bottom());
  EXPECT_GE(L.fonts.tick_pt, 7.0);
  EXPECT_GE(L.fonts.label_pt, 7.0);
}

// Pixel checks where the layout cannot tell: an empty pixel shows the no-data grey, a value of
// zero the map's centre, and these differ.
TEST(MapPlot, EmptyPixelsAreNotTheColourOfZero) {
  MapFigure fig;
  MapPanel p = pixel_panel(3, "");
  p.marks.clear();
  for (int iy = 0; iy < 45; ++iy)
    for (int ix = 0; ix < 45; ++ix) {
      double& v = p.pixels->values[static_cast<std::size_t>(iy) * 45 + ix];
      v = ix < 15 ? NAN : ix < 30 ? 0.0 : 1.0;
    }
  fig.rows = {{p}};
  fig.scale = colour_scale(colour_map("rdbu"), fig.rows[0], std::nullopt, "σ / (k/d)");
  const MapFigureLayout L = layout_map_figure(fig, 80);
  PageOutput out;
  out.stem = test::output_path("map_zero_and_empty");
  out.formats = {Format::png};
  write_page(out, {80, L.page_height_mm}, [&](Page& page) { draw_map_figure(page, fig, L); });
  const PngFile png = read_png(out.stem.string() + ".png");
  const double px_per_mm = png.image.width / 80.0;
  const Frame& f = L.frames[0][0];
  const auto at = [&](double x, double y) {
    return png.image.rgb(static_cast<int>(f.page_x(x) * px_per_mm), static_cast<int>(f.page_y(y) * px_per_mm));
  };
  const Rgb empty = at(-8, 0), zero = at(0, 0), one = at(8, 0);
  const Rgb centre = colour_at(colour_map("rdbu"), 0.5), top = colour_at(colour_map("rdbu"), 1.0);
  const auto near = [](Rgb a, Rgb b) { return std::abs(a.r - b.r) <= 2 && std::abs(a.g - b.g) <= 2 && std::abs(a.b - b.b) <= 2; };
  EXPECT_TRUE(near(empty, colour_map("rdbu").no_data)) << int(empty.r) << "," << int(empty.g) << "," << int(empty.b);
  EXPECT_TRUE(near(zero, centre)) << int(zero.r) << "," << int(zero.g) << "," << int(zero.b);
  EXPECT_TRUE(near(one, top)) << int(one.r) << "," << int(one.g) << "," << int(one.b);
  EXPECT_FALSE(near(empty, zero));
}

TEST(MapPlot, WritesPixelAndParticleFigures) {
  for (bool discs : {false, true}) {
    const MapFigure fig = fig2_like(discs);
    const MapFigureLayout L = layout_map_figure(fig, 80);
    PageOutput out;
    out.stem = test::output_path(discs ? "map_particles" : "map_pixels");
    const auto paths = write_page(out, {80, L.page_height_mm}, [&](Page& page) { draw_map_figure(page, fig, L); });
    ASSERT_EQ(paths.size(), 3u);
    for (const auto& path : paths) EXPECT_GT(std::filesystem::file_size(path), 1000u);
  }
}

TEST(MapPlot, BadInputGivesClearError) {
  MapFigure fig = fig2_like(false);
  fig.rows[0][1].pixels->values.pop_back();
  EXPECT_THROW(layout_map_figure(fig, 80), RenderError);
  fig = fig2_like(false);
  fig.rows[0][0].pixels.reset();
  EXPECT_THROW(layout_map_figure(fig, 80), RenderError);
  fig = fig2_like(false);
  fig.rows[0][0].y.unit.clear();
  EXPECT_THROW(layout_map_figure(fig, 80), RenderError);
  fig = fig2_like(false);
  EXPECT_THROW(layout_map_figure(fig, 15), RenderError);
  EXPECT_THROW(colour_scale(colour_map("rdbu"), std::vector<MapPanel>{}, std::nullopt, "σ"), RenderError);
}

}  // namespace
}  // namespace gp::render
