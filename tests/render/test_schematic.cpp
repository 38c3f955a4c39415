#include <gtest/gtest.h>

#include "render/bench/fcc_lattice.hpp"
#include "render/png_reader.hpp"
#include "render/png_writer.hpp"
#include "render/render_error.hpp"
#include "render/schematic.hpp"
#include "test_output.hpp"

namespace gp::render {
namespace {

// Pixels of the source's red hue; shading scales the colour, so the test is on channel
// differences (nothing else in the schematic is red).
int reddish_pixels(const ImageRGBA& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.rgb(x, y);
      if (c.r > c.g + 60 && std::abs(c.g - c.b) < 30) ++n;
    }
  return n;
}

TEST(Schematic, PlanesAndSourceAreMarked) {
  SchematicInput in = bench::fcc_schematic_input(6, 500, 500);
  in.depth = 2.0 * in.box_side / 6;
  const std::vector<Sphere> spheres = schematic_spheres(in);
  std::size_t dark = 0, light = 0, reduced = 0;
  for (const Sphere& s : spheres) {
    if (s.colour == SchematicColours::parallel_plane) ++dark;
    if (s.colour == SchematicColours::perpendicular_plane) ++light;
    if (s.radius < 0.5) ++reduced;
  }
  // One (001) layer of a 6-cell FCC crystal holds 2 * 6^2 = 72 sites; the two layers share
  // the sites on their intersection line (6), which go to the light gray plane.
  EXPECT_EQ(light, 72u);
  EXPECT_EQ(dark, 72u - 6u - 1u);  // less the shared line and the source
  EXPECT_EQ(spheres[in.source].colour, SchematicColours::source);
  EXPECT_DOUBLE_EQ(spheres[in.source].radius, 0.5 * in.source_scale);
  EXPECT_TRUE(spheres[in.source].on_top);
  EXPECT_EQ(reduced, spheres.size() - light - dark - 1);
}

// The source sits in the middle of the cube, behind other spheres from any view; drawn on top,
// its whole disc shows: the red pixels cover (nearly) the area of its projected circle.
TEST(Schematic, TheSourceIsNeverHidden) {
  SchematicInput in = bench::fcc_schematic_input(6, 500, 500);
  in.projection = Projection::orthographic;
  const SchematicImage img = render_schematic(in);
  const CameraTransform t(img.camera, in.width, in.height);
  const double radius_px = 0.5 * in.source_scale * t.pixels_per_unit(1.0);
  const double disc = 3.14159265 * radius_px * radius_px;
  EXPECT_GT(reddish_pixels(img.image), 0.9 * disc) << "disc of " << disc << " pixels";
  // Drawn like the others it is partly hidden: the test can tell.
  std::vector<Sphere> spheres = schematic_spheres(in);
  spheres[in.source].on_top = false;
  const auto context = create_offscreen_context(in.width, in.height);
  SphereRenderer renderer(*context);
  renderer.draw(spheres, img.camera);
  EXPECT_LT(reddish_pixels(context->read_pixels()), 0.75 * disc);
}

// The page: h runs from the source down to the light gray plane, and the files are written.
TEST(Schematic, PageMarksHFromTheSourceToThePlane) {
  SchematicInput in = bench::fcc_schematic_input(6, 500, 500);
  const SchematicImage img = render_schematic(in);
  SchematicMarks marks;
  PageOutput out;
  out.stem = test::output_path("schematic_page");
  const double key = schematic_key_height(80, 7);
  write_page(out, {80, 80 + key}, [&](Page& page) {
    marks = draw_schematic(page, {0, 0, 80, 80}, in, img, {"h = 3√2 d", "L = 11.3 d"});
    draw_schematic_key(page, {2, 80, 76, key}, 7);
  });
  // z points up on the page (the camera looks from above), so the plane is lower.
  EXPECT_GT(marks.floor_y, marks.source_y + 5.0);
  EXPECT_NEAR(marks.source_x, 40.0, 10.0);
  const PngFile png = read_png(out.stem.string() + ".png");
  EXPECT_GT(reddish_pixels(png.image), 20);
}

TEST(Schematic, RendersAPaperStyleFigureAndCullingChangesNoPixel) {
  SchematicInput in = bench::fcc_schematic_input(6, 500, 500);
  const SchematicImage culled = render_schematic(in);
  in.cull = false;
  const SchematicImage full = render_schematic(in);
  EXPECT_EQ(culled.image.width, 500);
  EXPECT_EQ(culled.image.height, 500);
  EXPECT_GT(culled.stats.culled_occluded, 0u);
  EXPECT_EQ(full.stats.drawn, in.diameters.size());
  EXPECT_EQ(culled.image.pixels, full.image.pixels);
  EXPECT_GT(reddish_pixels(culled.image), 20);  // the red source shows
  const auto path = test::output_path("schematic.png");
  write_png(path, culled.image, {{"workflow", "fig1_schematic"}, {"cells", "6"}});
  EXPECT_EQ(read_png(path).text.size(), 2u);
}

TEST(Schematic, BadInputGivesClearError) {
  SchematicInput good = bench::fcc_schematic_input(2, 64, 64);
  good.depth = 0.5 * good.box_side;  // the deepest plane a two-cell box has
  ASSERT_NO_THROW(schematic_spheres(good));
  SchematicInput in = good;
  in.depth = 0.51 * good.box_side;
  EXPECT_THROW(schematic_spheres(in), RenderError);
  in = good;
  in.positions.pop_back();
  EXPECT_THROW(schematic_spheres(in), RenderError);
  in = good;
  in.source = in.diameters.size();
  EXPECT_THROW(schematic_spheres(in), RenderError);
  in = good;
  in.positions[0] = in.box_side;  // outside [0, L)
  EXPECT_THROW(schematic_spheres(in), RenderError);
  in = good;
  in.plane_thickness = 0.0;
  EXPECT_THROW(schematic_spheres(in), RenderError);
  in = good;
  in.width = 0;
  EXPECT_THROW(render_schematic(in), RenderError);
}

}  // namespace
}  // namespace gp::render
