// Fig. 1 (and the schematic family): the simulation cube of a configuration's first packing,
// the two visualisation planes, the source and the marks L and h.
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "figures/figure_common.hpp"
#include "io/packing_file.hpp"
#include "kernels/response/perturbation.hpp"
#include "kernels/response/response_state.hpp"
#include "render/schematic.hpp"

namespace gp::figures::detail {
namespace {

std::string length_label(const char* name, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s = %.1f d", name, value);
  return buf;
}

// C2 (the paper's packing of Figs. 2-4) if the results have it with a packing file, else the
// first configuration that has one.
const ConfigSummary* schematic_config(const EnsembleResults& r) {
  const ConfigSummary* c2 = find_config(r, "C2");
  if (c2 && !c2->packing_files.empty()) return c2;
  for (const ConfigSummary& c : r.configs)
    if (!c.packing_files.empty()) return &c;
  return nullptr;
}

// The light gray plane's depth: 3 sqrt2 (the depth of Figs. 5-7) when the configuration's
// responses have it, else their first depth, else 3 sqrt2.
double schematic_depth(const ConfigSummary& c) {
  const double paper = 3 * std::numbers::sqrt2;
  double first = -1;
  for (const ResponseSummary& r : c.responses)
    for (const DepthSummary& d : r.depths) {
      if (std::abs(d.depth - paper) < 1e-6) return d.depth;
      if (first < 0) first = d.depth;
    }
  return first > 0 ? first : paper;
}

Jobs plan(const FigureInput& in, const std::string& family, const std::string& stem) {
  const ConfigSummary* c = schematic_config(in.results);
  if (!c) throw NothingToDraw("figure '" + family + "': the results list no packing file");
  Jobs jobs;
  jobs.push_back({family, stem, [&in, c] {
                    // Drawn, not computed on: a packing shown as it is stored, balanced or not.
                    const RelaxedPacking rp = io::read_packing_file(in.run_dir / c->packing_files.front(), {.require_equilibrium = false});
                    render::SchematicInput s;
                    s.box_side = rp.packing.box.L;
                    s.positions = rp.packing.positions;
                    s.diameters = rp.packing.diameters;
                    // The source as the perturb stage picks it: nearest the centre, not a rattler.
                    s.source = central_particle(rp.packing, response_state(rp.packing, rp.spec.contact_law()).network.rattler);
                    s.depth = std::min(schematic_depth(*c), rp.packing.box.L / 2);
                    s.width = s.height = in.options.schematic_pixels;
                    const auto img = std::make_shared<render::SchematicImage>(render::render_schematic(s));
                    const double key_pt = 7.0;
                    const double key_h = render::schematic_key_height(kColumnMm - 4, key_pt);
                    const render::SchematicLabels labels{depth_label(s.depth), length_label("L", s.box_side), 8.0};
                    BuiltPage page;
                    page.parameters = "config=" + c->name + " packing=" + c->packing_files.front() +
                                      " source=" + std::to_string(s.source) + " h=" + number_token(s.depth) +
                                      " N=" + std::to_string(rp.packing.size());
                    page.size = {kColumnMm, kColumnMm + key_h + 1};
                    page.draw = [s, img, labels, key_h, key_pt](render::Page& p) {
                      render::draw_schematic(p, {0, 0, kColumnMm, kColumnMm}, s, *img, labels);
                      render::draw_schematic_key(p, {2, kColumnMm, kColumnMm - 4, key_h}, key_pt);
                    };
                    return page;
                  }, {}});
  return jobs;
}

}  // namespace

Jobs plan_fig1(const FigureInput& in) { return plan(in, "fig1", "fig1"); }
Jobs plan_schematic(const FigureInput& in) { return plan(in, "schematic", "schematic"); }

}  // namespace gp::figures::detail
