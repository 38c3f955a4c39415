// Table 1: the coordination table as Markdown (analysis::to_markdown) and as a typeset page of
// the same cells (render/table.hpp).
#include <sstream>

#include "figures/figure_common.hpp"
#include "io/atomic_file.hpp"
#include "render/table.hpp"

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

// Header names as a paper sets them (PLplot text).
std::string header_text(const std::string& cell) {
  if (cell == "z_nr") return "z#dnr#u";
  if (cell == "f_av") return "f#dav#u / (k d)";
  if (cell == "z (paper)") return "z, paper";
  return cell;
}

void write_markdown(const std::filesystem::path& md, const EnsembleResults& results, const std::string& markdown) {
  std::ostringstream f;
  f << "Coordination per configuration (workflow " << results.workflow_name << ", cells " << results.cells
    << ", phi " << results.phi << "): mean ± standard error over n realisations; z (paper) is the "
    << "paper's Table 1.\n\n"
    << markdown;
  io::write_file_atomically(md, f.str());
}

}  // namespace

Jobs plan_table(const FigureInput& in) {
  if (in.results.table.empty()) throw NothingToDraw("figure 'table': the results hold no coordination table");
  render::Table table;
  table.rows = cells_of(analysis::to_markdown(in.results.table));
  for (std::string& h : table.rows.front()) h = header_text(h);
  std::string names;
  for (const auto& r : in.results.table) append_item(names, r.config, ",");
  FigureJob job{"table", "table1", [table, names] {
                  BuiltPage page;
                  const render::TableLayout layout = render::layout_table(table, kColumnMm);
                  page.parameters = "configs=" + names;
                  page.size = layout.page;
                  page.draw = [table, layout](render::Page& p) { render::draw_table(p, table, layout); };
                  return page;
                },
                [&in](const std::filesystem::path& out) {
                  const std::filesystem::path md = out / "table1.md";
                  write_markdown(md, in.results, analysis::to_markdown(in.results.table));
                  return Paths{md};
                }};
  return {job};
}

}  // namespace gp::figures::detail
