#include <gtest/gtest.h>
#include <unistd.h>

#include <cairo.h>

#include <filesystem>
#include <fstream>
#include <plplot.h>
#include <sstream>

#include "render/page.hpp"
#include "render/png_reader.hpp"
#include "render/render_error.hpp"
#include "render/text_metrics.hpp"
#include "test_output.hpp"

namespace gp::render {
namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(Page, FormatsParse) {
  EXPECT_EQ(parse_formats("png,pdf,svg"), (std::vector<Format>{Format::png, Format::pdf, Format::svg}));
  EXPECT_EQ(parse_formats("svg"), std::vector<Format>{Format::svg});
  EXPECT_THROW(parse_formats("png,gif"), RenderError);
  EXPECT_THROW(parse_formats("png,png"), RenderError);
  EXPECT_THROW(parse_formats(""), RenderError);
}

// Text drawn through PLplot at set_font_size(p) is p points: a line of capital H at 20 pt is as
// wide on the page as cairo measures it at 20 pt (the pango resolution is divided out).
TEST(Page, FontSizeIsThePointSizeAsked) {
  PageOutput out;
  out.stem = test::output_path("page_font");
  out.formats = {Format::png};
  out.png_dpi = 72;  // one pixel per point
  write_page(out, {100, 30}, [](Page& page) {
    page.page_window();
    set_font_size(20);
    plcol0(1);  // PLplot's default cmap0 entry 1: red (green channel 0)
    plptex(5, 15, 1, 0, 0, "HHHHHHHH");
  });
  const PngFile png = read_png(out.stem.string() + ".png");
  int left = png.image.width, right = -1;
  for (int y = 0; y < png.image.height; ++y)
    for (int x = 0; x < png.image.width; ++x)
      if (png.image.rgb(x, y).g < 128) left = std::min(left, x), right = std::max(right, x);
  ASSERT_GT(right, left);
  const double drawn_mm = (right - left + 1) * kMmPerPoint;
  // Ink width of 8 H: the advance less the side bearings of the first and last glyph.
  EXPECT_NEAR(drawn_mm, text_width_mm("HHHHHHHH", 20), 0.08 * text_width_mm("HHHHHHHH", 20));
}

TEST(Page, WritesEachFormatAtomicallyWithMetadata) {
  PageOutput out;
  // A directory of its own: the check for left-over temporary files below must not see the
  // files of tests running beside it.
  const auto dir = test::output_path("page_meta");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  out.stem = dir / "page";
  out.text = {{"Software", "greenpack test"}, {"workflow", "w"}, {"figure", "fig9"}, {"parameters", "p=1"}};
  out.png_dpi = 150;
  const auto paths = write_page(out, {80, 40}, [](Page&) {});
  ASSERT_EQ(paths.size(), 3u);
  const PngFile png = read_png(paths[0]);
  EXPECT_EQ(png.image.width, 473);  // 227 pt at 150 dpi
  EXPECT_EQ(png.text, out.text);
  const std::string pdf = read_text(paths[1]);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/Title (fig9)"), std::string::npos);
  EXPECT_NE(pdf.find("/Creator (greenpack test)"), std::string::npos);
  EXPECT_NE(read_text(paths[2]).find("<svg"), std::string::npos);
  for (const auto& entry : std::filesystem::directory_iterator(out.stem.parent_path()))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(Page, NeverReplacesWhatIsNotARegularFile) {
  const auto dir = test::output_path("page_dir_target");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  PageOutput out;
  out.stem = dir / "fig";
  out.formats = {Format::pdf};
  std::filesystem::create_directories(dir / "fig.pdf");  // a directory where the file would go
  EXPECT_THROW(write_page(out, {80, 40}, [](Page&) {}), RenderError);
  EXPECT_TRUE(std::filesystem::is_directory(dir / "fig.pdf"));
  std::ofstream(dir / "elsewhere") << "keep";
  out.formats = {Format::png};
  std::filesystem::create_symlink(dir / "elsewhere", dir / "fig.png");
  EXPECT_THROW(write_page(out, {80, 40}, [](Page&) {}), RenderError);
  EXPECT_EQ(read_text(dir / "elsewhere"), "keep");
}

TEST(Page, BadInputAndPlplotAbortsAreErrors) {
  PageOutput out;
  out.stem = test::output_path("page_bad");
  EXPECT_THROW(write_page(out, {0, 40}, [](Page&) {}), RenderError);
  out.png_dpi = 10;
  EXPECT_THROW(write_page(out, {80, 40}, [](Page&) {}), RenderError);
  out.png_dpi = 300;
  out.formats.clear();
  EXPECT_THROW(write_page(out, {80, 40}, [](Page&) {}), RenderError);
  out.formats = {Format::png};
  // plimagefr before a window is set up is a PLplot abort.
  EXPECT_THROW(write_page(out, {80, 40}, [](Page&) { plimagefr(nullptr, 0, 0, 0, 1, 0, 1, 0, 1, 0, 1, nullptr, nullptr); }),
               RenderError);
}

}  // namespace
}  // namespace gp::render
