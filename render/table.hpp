#pragma once
// A table typeset on a page (the paper's Table 1): a header row and body rows of text cells,
// booktabs rules (thick above and below, thin under the header), the first column left-aligned
// and the others centred.
#include <string>
#include <vector>

#include "render/page.hpp"

namespace gp::render {

struct Table {
  std::vector<std::vector<std::string>> rows;  // rows[0] is the header; PLplot text
  double font_pt = 8.0;
};

struct TableLayout {
  PageSize page;                  // the table's page: at least min_width_mm wide
  std::vector<double> widths_mm;  // per column
  double x0_mm = 0, row_mm = 0, margin_mm = 0;
};

// RenderError for a table without rows or with an empty header.
TableLayout layout_table(const Table& table, double min_width_mm);
void draw_table(const Page& page, const Table& table, const TableLayout& layout);

}  // namespace gp::render
