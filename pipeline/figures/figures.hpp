#pragma once
// The paper's figures (docs/protocol.md, "The paper's figures"; docs/rendering.md), drawn from a
// run's results (results/ensemble_results.hpp), and the extra families that show every
// configuration, delta_d and depth the results hold.
//
//  - fig1 ... fig7: the paper's Figs. 1-7 as their captions describe them (fig2 and fig6 also
//    in the other map rendering, fig2_pixels / fig6_pixels, see docs/rendering.md);
//  - schematic, maps, side, profiles, peaks, cw, boussinesq, table: the extra families.
//
// Every figure is written as PNG (at FigureOptions::png_dpi, 300 by default, at its print
// size: 8 cm wide, the paper's column), PDF and SVG, or the formats asked for; every file
// carries the metadata Software (greenpack version), workflow, figure and parameters (PNG
// tEXt chunks, PDF document information). A render also writes figures/manifest.json, the
// files it made, and removes files of greenpack's own naming in the output folder that it did
// not make for the figures it drew (stale ones of an earlier run), naming each.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "render/page.hpp"
#include "results/ensemble_results.hpp"

namespace gp::figures {

// The results hold nothing a figure can be drawn from (e.g. no response data for "maps", no
// double-peaked depth for "peaks"). An invalid_argument: the request does not fit the input.
struct NothingToDraw : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The two renderings of a stress map (docs/rendering.md has the comparison).
enum class MapStyle {
  particles,  // each particle of the slab at its true position, coloured by its own stress
              // change: one realisation, one face (the default)
  pixels,     // the ensemble-mean six-face pixel map of the results
};

struct FigureOptions {
  std::vector<render::Format> formats{render::Format::png, render::Format::pdf, render::Format::svg};
  std::string colormap = "rdbu";  // render/colour_maps.hpp
  // Colour range of every map, in the unit its colour bar shows; default: from the maps (zero
  // at the centre for a diverging map).
  std::optional<std::pair<double, double>> range;
  double png_dpi = 300.0;
  MapStyle map_style = MapStyle::particles;  // of the maps family and of fig2/fig6
  int schematic_pixels = 1600;               // width and height of the schematic's rendering
};

// Progress of a render: `done` of `total` figure files (pages) made so far.
using FigureProgress = std::function<void(std::size_t done, std::size_t total)>;

// {"fig1", ..., "fig7", "schematic", "maps", "side", "profiles", "peaks", "cw", "boussinesq", "table"}.
std::vector<std::string> figure_names();

// Throws std::invalid_argument("unknown figure 'X'; choose one of: ...") unless name is one of
// figure_names().
void check_figure_name(const std::string& name);

struct RenderReport {
  std::vector<std::filesystem::path> written;
  std::vector<std::string> skipped;  // "fig4: <why>", for figures the results cannot support
  std::vector<std::filesystem::path> removed;  // stale files of the drawn figures' naming
  // Wall time of each drawn family's pages (building, reading their files, writing every
  // format), s, in the order asked; also in figures/manifest.json as "render_seconds".
  std::vector<std::pair<std::string, double>> seconds;
};

// Draws the named figures into out_dir (created if missing). run_dir resolves the results'
// relative paths (packing and response files). A figure the results cannot support, or whose
// input file is gone, is skipped and listed, unless it is the only one asked for: then that is
// the error (NothingToDraw, io::FileError). Throws std::invalid_argument for an unknown name or
// colour map, render::RenderError when drawing fails.
RenderReport render_figures(const std::vector<std::string>& names, const EnsembleResults& results,
                            const std::filesystem::path& run_dir, const std::filesystem::path& out_dir,
                            const FigureOptions& options = {}, const FigureProgress& progress = {});

}  // namespace gp::figures
