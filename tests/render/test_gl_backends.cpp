#include <gtest/gtest.h>

#include <cstdlib>

#include "render/bench/fcc_lattice.hpp"
#include "render/offscreen_context.hpp"
#include "render/schematic.hpp"
#include "render/sphere_scene.hpp"

namespace gp::render {
namespace {

bool built(GlBackend b) {
  for (GlBackend x : built_gl_backends())
    if (x == b) return true;
  return false;
}

// The same scene through OSMesa and through EGL (both Mesa's llvmpipe): the images agree within
// one level per channel, wherever the build has both backends.
TEST(GlBackends, OsmesaAndEglDrawTheSameImage) {
  if (!built(GlBackend::osmesa) || !built(GlBackend::egl)) GTEST_SKIP() << "this build has one GL backend only";
  unsetenv("DISPLAY");
  SchematicInput in = bench::fcc_schematic_input(6, 240, 180);
  in.backend = GlBackend::osmesa;
  const SchematicImage a = render_schematic(in);
  in.backend = GlBackend::egl;
  const SchematicImage b = render_schematic(in);
  ASSERT_EQ(a.image.width, b.image.width);
  ASSERT_EQ(a.image.height, b.image.height);
  int worst = 0;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.image.pixels.size(); ++i) {
    const int d = std::abs(a.image.pixels[i] - b.image.pixels[i]);
    worst = std::max(worst, d);
    differing += d > 0;
  }
  EXPECT_LE(worst, 1) << differing << " channel values differ";
  // Not two blank images: the scene has spheres of several colours, right way up in both (the
  // source, on top, sits where the camera puts it).
  const CameraTransform t(a.camera, in.width, in.height);
  const auto px = t.view_to_pixel(t.to_view({in.positions[3 * in.source], in.positions[3 * in.source + 1],
                                             in.positions[3 * in.source + 2]}));
  for (const ImageRGBA* img : {&a.image, &b.image}) {
    const Rgb c = img->rgb(static_cast<int>(px.x()), static_cast<int>(px.y()));
    EXPECT_GT(c.r, c.g + 60) << "the red source at its projection";
  }
}

TEST(GlBackends, DefaultIsBuiltAndNamed) {
  const auto backends = built_gl_backends();
  ASSERT_FALSE(backends.empty());
  EXPECT_EQ(backends.front(), default_gl_backend());
  EXPECT_EQ(to_string(GlBackend::osmesa), "osmesa");
  EXPECT_EQ(to_string(GlBackend::egl), "egl");
}

}  // namespace
}  // namespace gp::render
