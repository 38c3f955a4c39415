#pragma once
// The figure phase's progress on stderr, for `run` and `render`: a count and an ETA, not a
// line per file. On a terminal one live line is redrawn; otherwise a line at the start, at each
// quarter and at the end.
#include "figures/figures.hpp"

namespace gp::cli {

// A callback for figures::render_figures; silent when quiet.
figures::FigureProgress figure_progress(bool quiet);

}  // namespace gp::cli
