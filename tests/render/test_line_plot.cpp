#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "render/line_plot.hpp"
#include "render/png_reader.hpp"
#include "render/render_error.hpp"
#include "test_output.hpp"

namespace gp::render {
namespace {

constexpr RectMm kPanel{0, 0, 80, 60};

Series curve(std::string label, double centre, double height, Rgb colour, Marker m, LineStyle line = LineStyle::none) {
  Series s;
  s.label = std::move(label);
  s.style = {colour, m, false, line};
  for (int i = -20; i <= 20; ++i) {
    const double x = 0.5 * i;
    s.x.push_back(x);
    s.y.push_back(height * (std::exp(-(x - centre) * (x - centre) / 2) + std::exp(-(x + centre) * (x + centre) / 2)));
    s.y_error.push_back(0.03 * height);
  }
  return s;
}

LinePlot double_peaks(int n) {
  LinePlot plot;
  plot.x = {"x", "d"};
  plot.y = {"σ h#u2#d / F", "", true};
  for (int k = 0; k < n; ++k)
    plot.series.push_back(curve("C" + std::to_string(2 + k), 3.0 + 0.3 * k, 1.0 - 0.08 * k,
                                {static_cast<std::uint8_t>(30 * k), 80, 160}, Marker::circle, LineStyle::solid));
  return plot;
}

// The legend box in data coordinates, computed here from the frame (not by the layout code).
struct DataBox {
  double x0, x1, y0, y1;
};
DataBox legend_in_data(const LinePlotLayout& L) {
  const Frame& f = L.frame;
  const RectMm& b = L.legend_box;
  return {f.x0 + (b.x - f.box.x) / f.box.w * (f.x1 - f.x0), f.x0 + (b.right() - f.box.x) / f.box.w * (f.x1 - f.x0),
          f.y0 + (f.box.bottom() - b.bottom()) / f.box.h * (f.y1 - f.y0),
          f.y0 + (f.box.bottom() - b.y) / f.box.h * (f.y1 - f.y0)};
}

// Every point, error bar end and line sample of every series is outside the legend box; line
// segments are sampled finely, so one that crosses the box is caught too.
void expect_legend_clear(const LinePlot& plot, const LinePlotLayout& L) {
  if (!L.legend_inside) {
    EXPECT_GE(L.legend_box.y, L.frame.box.bottom()) << "an outside legend sits below the axes";
    return;
  }
  const DataBox b = legend_in_data(L);
  const auto inside = [&](double x, double y) { return x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1; };
  for (const Series& s : plot.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double e = s.y_error.empty() ? 0.0 : s.y_error[i];
      for (double t = -1; t <= 1; t += 0.05) EXPECT_FALSE(inside(s.x[i], s.y[i] + t * e)) << s.label << " point " << i;
      if (s.style.line != LineStyle::none && i + 1 < s.x.size()) {
        for (double t = 0; t <= 1; t += 0.01)
          EXPECT_FALSE(inside(s.x[i] + t * (s.x[i + 1] - s.x[i]), s.y[i] + t * (s.y[i + 1] - s.y[i])))
              << s.label << " segment " << i;
      }
    }
}

TEST(LinePlot, LegendGoesWhereThereIsNoData) {
  const LinePlot plot = double_peaks(4);
  const LinePlotLayout L = layout_line_plot(plot, kPanel);
  ASSERT_EQ(L.legend.size(), 4u);
  EXPECT_TRUE(L.legend_inside);
  expect_legend_clear(plot, L);
  // The double peaks leave the top centre free only above the dip... the legend is at a corner
  // or an edge of the axes, inside them.
  EXPECT_GE(L.legend_box.x, L.frame.box.x);
  EXPECT_LE(L.legend_box.right(), L.frame.box.right());
}

TEST(LinePlot, LegendLeavesTheAxesWhenDataFillThem) {
  LinePlot plot;
  plot.x = {"x", "d"};
  plot.y = {"y", "k/d"};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  Series noise;
  noise.label = "noise";
  noise.style.marker = Marker::square;
  for (int i = 0; i < 400; ++i) {
    noise.x.push_back(u(rng));
    noise.y.push_back(u(rng));
  }
  plot.series = {noise};
  plot.x_range = std::pair{0.0, 1.0};
  plot.y_range = std::pair{0.0, 1.0};
  const LinePlotLayout L = layout_line_plot(plot, kPanel);
  EXPECT_FALSE(L.legend_inside);
  expect_legend_clear(plot, L);
  EXPECT_LE(L.legend_box.bottom(), kPanel.bottom() + 1e-9);
}

TEST(LinePlot, RangesComeFromTheDataNotFromModelCurves) {
  LinePlot plot = double_peaks(2);
  Series model = curve("model", 3.0, 50.0, kBlack, Marker::none, LineStyle::dashed);
  for (double& x : model.x) x *= 10;  // far wider and higher than the data
  model.data = false;
  plot.series.push_back(model);
  const LinePlotLayout L = layout_line_plot(plot, kPanel);
  EXPECT_NEAR(L.frame.x0, -10 - 1.0, 1e-9);  // data x in [-10, 10], padded 5 %
  EXPECT_NEAR(L.frame.x1, 10 + 1.0, 1e-9);
  EXPECT_LT(L.frame.y1, 2.0);
  EXPECT_TRUE(L.off_scale.empty());
}

TEST(LinePlot, OneOutlierSeriesIsLeftOffScaleAndSaysSo) {
  LinePlot plot = double_peaks(4);
  plot.series[2].y[20] = 40.0;  // one series spikes far above the rest
  const LinePlotLayout L = layout_line_plot(plot, kPanel);
  ASSERT_EQ(L.off_scale, std::vector<std::size_t>{2});
  EXPECT_LT(L.frame.y1, 3.0);
  EXPECT_NE(L.legend[2].label.find("off scale"), std::string::npos) << L.legend[2].label;
  // Two normal series and no outlier: nothing is left out.
  const LinePlotLayout M = layout_line_plot(double_peaks(4), kPanel);
  EXPECT_TRUE(M.off_scale.empty());
}

// A reference curve (Boussinesq at F beside one measured cut) sets the range, unless it alone
// stretches it more than 3 times: then it is the one left off scale, with how far it goes.
TEST(LinePlot, AReferenceCurveSetsTheRangeUnlessItIsTheOutlier) {
  LinePlot plot = double_peaks(1);  // y in [-0.03, 1.03] with its error bars
  Series ref = curve("reference", 0.0, 1.0, kBlack, Marker::none, LineStyle::dashed);
  ref.y_error.clear();
  for (double& y : ref.y) y = 0.5 + y;  // up to 2.5: stretches the range 2.4 times
  ref.data = ref.reference = true;
  plot.series.push_back(ref);
  const LinePlotLayout L = layout_line_plot(plot, kPanel);
  EXPECT_TRUE(L.off_scale.empty());
  EXPECT_GE(L.frame.y1, 2.5);
  for (double& y : plot.series[1].y) y *= 4;  // up to 10: 9.7 times
  const LinePlotLayout M = layout_line_plot(plot, kPanel);
  ASSERT_EQ(M.off_scale, std::vector<std::size_t>{1});
  EXPECT_LT(M.frame.y1, 1.5);  // the data's range (and headroom for the legend), not 10
  EXPECT_EQ(M.legend[1].label, "reference (off scale, up to 10)");
  // A plain data series beside one other is never left off scale (which one would be odd?).
  plot.series[1].reference = false;
  EXPECT_TRUE(layout_line_plot(plot, kPanel).off_scale.empty());
}

// Markers at one point per step: the point nearest each x = phase + k step, so a dense
// profile carries a readable row of markers; the line still joins every point.
TEST(LinePlot, MarkersAtOnePointPerStep) {
  Series s;
  for (int i = -200; i <= 200; ++i) {
    s.x.push_back(0.05 * i + 0.01);
    s.y.push_back(1.0);
  }
  EXPECT_EQ(marker_points(s).size(), s.x.size());
  s.marker_step = 1.0;
  s.marker_phase = 0.5;
  const std::vector<std::size_t> m = marker_points(s);
  ASSERT_EQ(m.size(), 20u);  // x = -9.99 .. 10.01: nearest to -9.5, ..., 9.5 (10.5 is beyond the end)
  for (std::size_t k = 0; k < 20; ++k) EXPECT_NEAR(s.x[m[k]], -9.5 + static_cast<double>(k), 0.025 + 1e-12) << k;
  EXPECT_TRUE(std::is_sorted(m.begin(), m.end()));
  LinePlot plot = double_peaks(1);
  plot.series[0].marker_step = -1;
  EXPECT_THROW(layout_line_plot(plot, kPanel), RenderError);
}

TEST(LinePlot, AxisLabelsNeedAQuantityAndAUnit) {
  LinePlot plot = double_peaks(1);
  EXPECT_NO_THROW(layout_line_plot(plot, kPanel));
  plot.y = {"σ", ""};  // neither a unit nor declared dimensionless
  EXPECT_THROW(layout_line_plot(plot, kPanel), RenderError);
  plot.y = {"", "k/d"};
  EXPECT_THROW(layout_line_plot(plot, kPanel), RenderError);
  EXPECT_EQ((AxisLabel{"x", "d"}.text()), "x / d");
  EXPECT_EQ((AxisLabel{"c′", "", true}.text()), "c′");
}

TEST(LinePlot, TextIsAtLeastSevenPointAtPrintSize) {
  const LinePlotLayout L = layout_line_plot(double_peaks(3), kPanel);
  EXPECT_GE(L.fonts.tick_pt, 7.0);
  EXPECT_GE(L.fonts.legend_pt, 7.0);
  EXPECT_GE(L.fonts.label_pt, 7.0);
  // The axes leave room for their labels inside the panel.
  EXPECT_GT(L.frame.box.x, kPanel.x + 5.0);
  EXPECT_LT(L.frame.box.bottom(), kPanel.bottom() - 5.0);
}

TEST(LinePlot, BadInputGivesClearError) {
  LinePlot plot = double_peaks(1);
  plot.series[0].y.pop_back();
  EXPECT_THROW(layout_line_plot(plot, kPanel), RenderError);
  plot = double_peaks(1);
  plot.series[0].y[3] = NAN;
  EXPECT_THROW(layout_line_plot(plot, kPanel), RenderError);
  plot = double_peaks(1);
  EXPECT_THROW(layout_line_plot(plot, {0, 0, 12, 10}), RenderError);  // no room for the labels
  EXPECT_THROW(layout_line_plot(LinePlot{}, kPanel), RenderError);
}

TEST(LinePlot, LogAxesLabelDecades) {
  LinePlot plot;
  plot.x = {"δd", "d"};
  plot.y = {"difference", "", true};
  plot.log_x = plot.log_y = true;
  Series s;
  s.label = "data";
  s.style.marker = Marker::circle;
  for (double x : {1e-4, 1e-3, 1e-2}) {
    s.x.push_back(x);
    s.y.push_back(3 * x);
  }
  plot.series = {s};
  const LinePlotLayout L = layout_line_plot(plot, kPanel);
  EXPECT_NEAR(L.frame.x0, -4 - 0.1, 1e-9);  // log10, padded 5 % of the two decades
  EXPECT_NEAR(L.frame.x1, -2 + 0.1, 1e-9);
  EXPECT_EQ(L.x_ticks.labels, (std::vector<std::string>{"10#u−4#d", "10#u−3#d", "10#u−2#d"}));
  plot.series[0].y[1] = 0.0;
  EXPECT_THROW(layout_line_plot(plot, kPanel), RenderError);
  plot.series[0].y[1] = 1e-3;
  plot.series[0].y_error = {1e-4, 1e-4, 1e-4};
  EXPECT_THROW(layout_line_plot(plot, kPanel), RenderError);
}

TEST(LinePlot, WritesPngPdfAndSvgAtPrintSize) {
  const LinePlot plot = double_peaks(4);
  const LinePlotLayout L = layout_line_plot(plot, kPanel);
  PageOutput out;
  out.stem = test::output_path("line_plot");
  out.text = {{"figure", "test"}, {"workflow", "unit"}};
  const auto paths = write_page(out, {80, 60}, [&](Page& page) { draw_line_plot(page, plot, L); });
  ASSERT_EQ(paths.size(), 3u);
  for (const auto& p : paths) EXPECT_GT(std::filesystem::file_size(p), 1000u) << p;
  const PngFile png = read_png(paths[0]);
  EXPECT_EQ(png.image.width, 946);  // 227 pt at 300 dpi
  EXPECT_EQ(png.text.front().first, "figure");
}

}  // namespace
}  // namespace gp::render
