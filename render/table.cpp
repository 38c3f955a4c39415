#include "render/table.hpp"

#include <plplot.h>

#include <algorithm>

#include "render/axes.hpp"
#include "render/render_error.hpp"
#include "render/text_metrics.hpp"

namespace gp::render {
namespace {

constexpr double kPad = 2.0;     // mm each side of a cell's text
constexpr double kMargin = 2.0;  // mm around the table

}  // namespace

TableLayout layout_table(const Table& t, double min_width_mm) {
  if (t.rows.empty() || t.rows.front().empty()) throw RenderError("layout_table: no header row");
  TableLayout L;
  std::size_t columns = 0;
  for (const auto& r : t.rows) columns = std::max(columns, r.size());
  L.widths_mm.assign(columns, 0.0);
  for (const auto& r : t.rows)
    for (std::size_t j = 0; j < r.size(); ++j)
      L.widths_mm[j] = std::max(L.widths_mm[j], 1.08 * text_width_mm(r[j], t.font_pt) + 2 * kPad);
  double total = 0;
  for (double w : L.widths_mm) total += w;
  L.row_mm = 1.7 * text_height_mm(t.font_pt);
  L.margin_mm = kMargin;
  L.page = {std::max(min_width_mm, total + 2 * kMargin), t.rows.size() * L.row_mm + 2 * kMargin + 1.5};
  L.x0_mm = 0.5 * (L.page.width_mm - total);
  return L;
}

void draw_table(const Page& page, const Table& t, const TableLayout& L) {
  page.page_window();
  const double H = page.size().height_mm;
  double total = 0;
  for (double w : L.widths_mm) total += w;
  const auto rule = [&](double y, double width_pt) {
    set_colour(kBlack);
    plwidth(width_pt);
    PLFLT xs[2] = {L.x0_mm, L.x0_mm + total}, ys[2] = {H - y, H - y};
    plline(2, xs, ys);
  };
  rule(L.margin_mm, 1.0);
  rule(L.margin_mm + L.row_mm, 0.5);
  rule(L.margin_mm + t.rows.size() * L.row_mm + 1.0, 1.0);
  set_colour(kBlack);
  set_font_size(t.font_pt);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    double x = L.x0_mm;
    const double y = L.margin_mm + (i + 0.5) * L.row_mm + (i > 0 ? 0.5 : 0.0);
    for (std::size_t j = 0; j < t.rows[i].size(); ++j) {
      if (j == 0) plptex(x + kPad, H - y, 1.0, 0.0, 0.0, t.rows[i][j].c_str());
      else plptex(x + 0.5 * L.widths_mm[j], H - y, 1.0, 0.0, 0.5, t.rows[i][j].c_str());
      x += L.widths_mm[j];
    }
  }
}

}  // namespace gp::render
