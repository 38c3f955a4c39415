#pragma once
// `greenpack render RESULTS [--figure NAME,...] [--out DIR] [--format png,pdf,svg]
// [--colormap NAME] [--range LO,HI] [--maps particles|pixels] [--dpi 300]
// [--schematic-pixels 1600] [--quiet]`: the paper's figures from a run's results folder or its
// results.h5 (pipeline/figures, docs/rendering.md).
#include <CLI/CLI.hpp>

namespace gp::cli {

void add_render_command(CLI::App& app);

}  // namespace gp::cli
