// Table 1: the coordination table as Markdown (analysis::to_markdown) and as a PNG of the same
// cells, typeset with FreeType.
#include <algorithm>
#include <sstream>

#include "figures/figure_common.hpp"
#include "io/atomic_file.hpp"
#include "render/text.hpp"

namespace gp::figures::detail {
namespace {

// The cells of a Markdown table, without the |---| separator row.
std::vector<std::vector<std::string>> cells_of(const std::string& markdown) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("|---", 0) == 0 || line.empty()) continue;
    std::vector<std::string> row;
    std::size_t start = line.find('|');
    while (start != std::string::npos) {
      const std::size_t end = line.find('|', start + 1);
      if (end == std::string::npos) break;
      std::string cell = line.substr(start + 1, end - start - 1);
      cell.erase(0, cell.find_first_not_of(' '));
      cell.erase(cell.find_last_not_of(' ') + 1);
      row.push_back(cell);
      start = end;
    }
    rows.push_back(row);
  }
  return rows;
}

// Header names as a paper sets them.
std::string header_text(const std::string& cell) {
  if (cell == "z_nr") return "z (non-rattlers)";
  if (cell == "f_av") return "f_av (k d)";
  if (cell == "z (paper)") return "z (paper, Table 1)";
  return cell;
}

}  // namespace

Paths table_figure(const EnsembleResults& results, const std::filesystem::path& out_dir) {
  if (results.table.empty()) throw NothingToDraw("figure 'table': the results hold no coordination table");
  const std::string markdown = analysis::to_markdown(results.table);
  const std::filesystem::path md = out_dir / "table1.md";
  {
    std::ostringstream f;
    f << "Coordination per configuration (workflow " << results.workflow_name << ", cells " << results.cells
      << ", phi " << results.phi << "): mean ± standard error over n realisations; z (paper) is the "
      << "paper's Table 1.\n\n"
      << markdown;
    io::write_file_atomically(md, f.str());
  }

  const auto rows = cells_of(markdown);
  const int font = 18, pad_x = 18, row_h = 34, margin = 20;
  render::TextRenderer text;
  std::size_t columns = 0;
  for (const auto& r : rows) columns = std::max(columns, r.size());
  std::vector<int> widths(columns, 0);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      const std::string s = i == 0 ? header_text(rows[i][j]) : rows[i][j];
      widths[j] = std::max(widths[j], text.measure(s, font).width + 2 * pad_x);
    }
  int total = 0;
  for (int w : widths) total += w;
  const int width = total + 2 * margin, height = static_cast<int>(rows.size()) * row_h + 2 * margin + 6;
  render::ImageRGBA image(width, height, render::kWhite);
  // Booktabs style: a thick rule on top and bottom, a thin one under the header.
  fill_rect(image, margin, margin, total, 2, render::kBlack);
  fill_rect(image, margin, margin + row_h + 2, total, 1, render::kBlack);
  fill_rect(image, margin, margin + static_cast<int>(rows.size()) * row_h + 4, total, 2, render::kBlack);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    int x = margin;
    const int baseline = margin + 2 + static_cast<int>(i) * row_h + row_h / 2 + font / 3 + (i > 0 ? 2 : 0);
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      const std::string s = i == 0 ? header_text(rows[i][j]) : rows[i][j];
      if (j == 0)
        text.draw(image, s, x + pad_x, baseline, font, render::kBlack, render::HAlign::left);
      else
        text.draw(image, s, x + widths[j] / 2, baseline, font, render::kBlack, render::HAlign::centre);
      x += widths[j];
    }
  }
  const std::filesystem::path png = out_dir / "table1.png";
  std::string names;
  for (const auto& r : results.table) append_item(names, r.config, ",");
  render::write_png(png, image, png_text(results, "table", "configs=" + names), render::PngChannels::rgb);
  return {md, png};
}

}  // namespace gp::figures::detail
