#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "render/offscreen_context.hpp"
#include "render/render_error.hpp"
#include "render/sphere_scene.hpp"

namespace gp::render {
namespace {

// The contract of every backend this build has.
class EveryBackend : public testing::TestWithParam<GlBackend> {};

// ctest runs every TEST in its own process, so this is the first context of the process and
// the thread budget given here is the one llvmpipe sees.
TEST_P(EveryBackend, RendersWithoutDisplayAndCapsRasteriserThreads) {
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  const auto context = create_offscreen_context(GetParam(), 64, 32, 1);
  EXPECT_EQ(context->backend(), GetParam());
  EXPECT_STREQ(rasteriser_thread_cap(), "1");
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "1");
  SphereRenderer renderer(*context);
  SceneOptions options;
  options.background = {10, 20, 30};
  renderer.draw({}, Camera{}, options);
  const ImageRGBA image = context->read_pixels();
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 32);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) ASSERT_EQ(image.rgb(x, y), options.background);
}

TEST_P(EveryBackend, BadSizeGivesClearError) {
  EXPECT_THROW(create_offscreen_context(GetParam(), 0, 10), RenderError);
  try {
    create_offscreen_context(GetParam(), 10, -1);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("10 x -1"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Built, EveryBackend, testing::ValuesIn(built_gl_backends()),
                         [](const testing::TestParamInfo<GlBackend>& info) { return to_string(info.param); });

}  // namespace
}  // namespace gp::render
