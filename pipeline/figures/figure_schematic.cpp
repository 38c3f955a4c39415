// Fig. 1: the schematic of the first configuration's first packing.
#include <cmath>
#include <numbers>

#include "figures/figure_common.hpp"
#include "io/packing_file.hpp"
#include "kernels/response/perturbation.hpp"
#include "render/schematic.hpp"

namespace gp::figures::detail {

Paths schematic_figure(const EnsembleResults& results, const std::filesystem::path& run_dir,
                       const std::filesystem::path& out_dir, const FigureOptions& options) {
  if (results.configs.empty() || results.configs.front().packing_files.empty())
    throw NothingToDraw("figure 'schematic': the results list no packing file");
  const ConfigSummary& config = results.configs.front();
  const std::filesystem::path file = run_dir / config.packing_files.front();
  const RelaxedPacking rp = io::read_packing_file(file);

  // h: the first depth of the first response, else the paper's first depth 2 sqrt 2.
  double depth = 2 * std::numbers::sqrt2;
  for (const ResponseSummary& r : config.responses)
    if (!r.depths.empty()) {
      depth = r.depths.front().depth;
      break;
    }
  depth = std::min(depth, rp.packing.box.L / 2);

  render::SchematicInput in;
  in.box_side = rp.packing.box.L;
  in.positions = rp.packing.positions;
  in.diameters = rp.packing.diameters;
  in.source = central_particle(rp.packing);
  in.depth = depth;
  in.width = in.height = options.schematic_pixels;
  const render::SchematicImage img = render::render_schematic(in);

  const std::filesystem::path out = out_dir / "schematic.png";
  render::write_png(out, img.image,
                    png_text(results, "schematic",
                             "config=" + config.name + " packing=" + config.packing_files.front() +
                                 " source=" + std::to_string(in.source) + " h=" + number_token(depth) +
                                 " N=" + std::to_string(rp.packing.size())),
                    render::PngChannels::rgb);
  return {out};
}

}  // namespace gp::figures::detail
