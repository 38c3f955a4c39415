#pragma once
// Map figures (Figs. 2 and 6 and the maps and side families): panels from the results' pixel
// maps or from per-particle data, one colour scale per page.
//
// Scale: every panel shows sigma h^2 / F, the normal stress change times the square of the
// depth over the source force, the rescaling of the paper's profiles. On one shared scale the
// raw maps fade with depth as 1/h^2 (a map at 5 sqrt2 is 3 % of one at 2 sqrt2 near its peak);
// rescaled, the three depths are comparable and the shape's change with depth is what shows.
// The side view is rescaled row by row with the row's depth (a particle's own depth in the
// per-particle view), so that it shows the same quantity along the depth axis.
#include <string>
#include <vector>

#include "figures/figure_common.hpp"
#include "figures/figure_particles.hpp"
#include "render/map_plot.hpp"

namespace gp::figures::detail {

inline constexpr const char* kRescaledStress = "σ h² / F";

// Panels of one (configuration, response): face maps at depth h and the side view.
render::MapPanel face_panel(const FigureInput& in, const ConfigSummary& c, const ResponseSummary& r,
                            const DepthSummary& d, MapStyle style, std::string title);
render::MapPanel side_panel(const FigureInput& in, const ConfigSummary& c, const ResponseSummary& r, MapStyle style,
                            std::string title);

// Fig. 6's middle panel when the results have no C11 (no configuration of the plain protocol
// reaches its z, docs/reproduction.md): the most disordered configuration of the crystalline
// branch, the lowest mean z among the labels C1-C10; nullptr when that is C8 (the first panel)
// or there is none.
const ConfigSummary* c11_stand_in(const EnsembleResults& results);

// Rows of at most three panels.
std::vector<std::vector<render::MapPanel>> in_rows(std::vector<render::MapPanel> panels);

// The figure with the options' colour map and range over all its panels, under `title`.
render::MapFigure map_figure(const FigureInput& in, std::vector<std::vector<render::MapPanel>> rows,
                             std::string title = {});

// The style of the other rendering, and its file-name suffix ("_pixels", "_particles").
MapStyle other_style(MapStyle style);
std::string style_suffix(MapStyle style);
std::string style_name(MapStyle style);  // "particles", "pixels"

}  // namespace gp::figures::detail
