#include <gtest/gtest.h>

#include <cmath>

#include "render/axes.hpp"
#include "render/render_error.hpp"
#include "render/text_metrics.hpp"

namespace gp::render {
namespace {

TEST(Axes, TicksAreNiceMultiplesWhoseLabelsDoNotTouch) {
  for (const auto& [lo, hi, length] : {std::tuple{-11.3, 11.3, 20.0}, {0.0, 7.8, 60.0}, {-0.061, 0.061, 55.0},
                                       {1e-5, 3.7e-5, 40.0}, {0.0, 15000.0, 60.0}}) {
    SCOPED_TRACE(std::to_string(lo) + " .. " + std::to_string(hi));
    const Ticks t = choose_ticks(lo, hi, length, 7.0);
    ASSERT_GE(t.values.size(), 2u);
    const double mantissa = t.step / std::pow(10.0, std::floor(std::log10(t.step)));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9);
    for (std::size_t k = 0; k < t.values.size(); ++k) {
      EXPECT_GE(t.values[k], lo - 1e-9 * (hi - lo));
      EXPECT_LE(t.values[k], hi + 1e-9 * (hi - lo));
      EXPECT_NEAR(std::remainder(t.values[k], t.step), 0.0, 1e-9 * t.step);
    }
    // Neighbouring labels keep a gap of at least a label height.
    const double spacing = t.step / (hi - lo) * length;
    for (std::size_t k = 0; k + 1 < t.labels.size(); ++k)
      EXPECT_GE(spacing - 0.5 * (text_width_mm(t.labels[k], 7) + text_width_mm(t.labels[k + 1], 7)),
                text_height_mm(7.0));
    // Labels differ.
    for (std::size_t k = 0; k + 1 < t.labels.size(); ++k) EXPECT_NE(t.labels[k], t.labels[k + 1]);
  }
  EXPECT_THROW(choose_ticks(1, 1, 10, 7), RenderError);
  EXPECT_THROW(choose_ticks(0, NAN, 10, 7), RenderError);
}

TEST(Axes, TickLabels) {
  EXPECT_EQ(tick_label(0.0, 5), "0");
  EXPECT_EQ(tick_label(-10, 5), "−10");
  EXPECT_EQ(tick_label(0.05, 0.05), "0.05");
  EXPECT_EQ(tick_label(0.1, 0.05), "0.10");
  EXPECT_EQ(tick_label(2e-5, 1e-5), "2×10#u−5#d");
  EXPECT_EQ(tick_label(1e-5, 1e-5), "10#u−5#d");
  EXPECT_EQ(tick_label(20000, 10000), "2×10#u4#d");
}

TEST(Axes, LabelsNameAQuantityAndAUnit) {
  EXPECT_EQ((AxisLabel{"h", "d"}.text()), "h / d");
  EXPECT_EQ((AxisLabel{"σ h² / F", "", true}.text()), "σ h² / F");
  EXPECT_THROW((AxisLabel{"σ", ""}.text()), RenderError);
  EXPECT_THROW((AxisLabel{"", "d"}.text()), RenderError);
}

TEST(Axes, TextWidthFollowsFontSizeAndScripts) {
  const double w8 = text_width_mm("x / d", 8), w16 = text_width_mm("x / d", 16);
  EXPECT_NEAR(w16, 2 * w8, 0.05 * w8);
  // A superscript is set smaller than the line.
  EXPECT_LT(text_width_mm("h#u2#d", 8), text_width_mm("h2", 8));
  // "##" is one '#': as wide as its pieces measured apart (up to kerning).
  EXPECT_NEAR(text_width_mm("a##b", 8),
              text_width_mm("a", 8) + text_width_mm("##", 8) + text_width_mm("b", 8), 0.02 * text_width_mm("a##b", 8));
  EXPECT_GT(text_width_mm("a##b", 8), text_width_mm("ab", 8));
  EXPECT_THROW(text_width_mm("#gs", 8), RenderError);
}

}  // namespace
}  // namespace gp::render
