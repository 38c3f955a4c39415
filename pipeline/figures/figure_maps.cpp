// Figs. 2 and 6 and the maps and side families: face maps and side views, one colour scale per
// page (figure_map_pages.hpp).
#include <cmath>
#include <cstdio>
#include <numbers>

#include "figures/figure_map_pages.hpp"

namespace gp::figures::detail {
namespace {

constexpr double kSqrt2 = std::numbers::sqrt2;

std::string response_text(const ConfigSummary& c, const ResponseSummary& r) {
  return "config=" + c.name + " M=" + std::to_string(c.removed) + " method=" + r.method +
         " delta_d=" + number_token(r.delta_d) + " F=" + number_token(r.force) +
         " realisations=" + std::to_string(r.realisations);
}

// Under a panel: how many realisations its mean map holds when not all of them (those outside
// the linear regime at this delta_d are left out of the means: "5 of 20 linear"; when all are,
// the mean is over every one and the verdicts are void: "all 20 nonlinear"). Empty when every
// realisation entered. Short, to fit under a third of the page.
std::string realisations_note(const ConfigSummary& c, const ResponseSummary& r) {
  const std::string all = std::to_string(c.realisations_ok);
  if (r.nonlinear_regime) return "all " + all + " nonlinear";
  if (r.realisations >= c.realisations_ok) return "";
  return std::to_string(r.realisations) + " of " + all + " linear";
}

// Notes on lines of their own (render/map_plot.hpp).
std::string joined_note(const std::string& a, const std::string& b) { return a.empty() || b.empty() ? a + b : a + "\n" + b; }

std::string style_text(MapStyle style) {
  return style == MapStyle::pixels ? "rendering=pixels (ensemble-mean six-face map)"
                                   : "rendering=particles (per-site mean over faces and realisations on a lattice, "
                                     "else the first realisation's -z face)";
}

// One page of a configuration's response: the face maps at `depths` in rows of three, then the
// side view (Fig. 2's layout).
BuiltPage depth_page(const FigureInput& in, const ConfigSummary& c, const ResponseSummary& r,
                     const std::vector<const DepthSummary*>& depths, MapStyle style, std::string title) {
  std::vector<render::MapPanel> faces;
  std::string list = "depths=";
  for (const DepthSummary* d : depths) {
    faces.push_back(face_panel(in, c, r, *d, style, depth_label(d->depth)));
    append_item(list, number_token(d->depth), ",");
  }
  auto rows = in_rows(std::move(faces));
  rows.push_back({side_panel(in, c, r, style, "side view")});
  render::MapFigure fig = map_figure(in, std::move(rows), std::move(title));
  const std::string parameters = response_text(c, r) + " " + list + " " + style_text(style) +
                                 " colour_range=" + number_token(fig.scale.lo) + "," + number_token(fig.scale.hi);
  return map_page(std::move(fig), parameters);
}

// One page of several configurations at one (method, delta_d, depth), rows of three (Fig. 6).
// Each panel is titled with its configuration's name (and, with `with_z`, its mean z) and
// carries the entry's note under it.
struct AtDepth {
  const ConfigSummary* config;
  const ResponseSummary* response;
  const DepthSummary* depth;
  std::string note;
};
std::string name_and_z(const ConfigSummary& c) {
  char z[32];
  std::snprintf(z, sizeof z, "%.2f", c.z.mean);
  return c.name + ", z = " + z;
}
BuiltPage configs_page(const FigureInput& in, const std::vector<AtDepth>& entries, MapStyle style, std::string title,
                       bool with_z = false) {
  std::vector<render::MapPanel> panels;
  std::string names;
  for (const AtDepth& e : entries) {
    panels.push_back(face_panel(in, *e.config, *e.response, *e.depth, style,
                                with_z ? name_and_z(*e.config) : e.config->name));
    panels.back().note = e.note;
    append_item(names, e.config->name, ",");
  }
  render::MapFigure fig = map_figure(in, in_rows(std::move(panels)), std::move(title));
  const AtDepth& e = entries.front();
  const std::string parameters = "configs=" + names + " method=" + e.response->method +
                                 " delta_d=" + number_token(e.response->delta_d) + " h=" + number_token(e.depth->depth) +
                                 " " + style_text(style) + " colour_range=" + number_token(fig.scale.lo) + "," +
                                 number_token(fig.scale.hi);
  return map_page(std::move(fig), parameters);
}

bool has_map(const DepthSummary& d) { return d.map.mean.nu > 0 && d.map.mean.nv > 0; }

// The paper figure in the chosen rendering as `stem`, and in the other as stem + its suffix.
Jobs both_styles(const FigureInput& in, const std::string& stem, const std::function<BuiltPage(MapStyle)>& build) {
  const MapStyle main = in.options.map_style, other = other_style(main);
  return {{stem, stem, [=] { return build(main); }, {}},
          {stem, stem + style_suffix(other), [=] { return build(other); }, {}}};
}

}  // namespace

const ConfigSummary* c11_stand_in(const EnsembleResults& results) {
  const ConfigSummary* best = nullptr;
  for (const ConfigSummary& c : results.configs) {
    int k = 0;
    char rest = 0;
    if (std::sscanf(c.name.c_str(), "C%d%c", &k, &rest) != 1 || k <= 0 || k >= 11 || c.z.n == 0) continue;
    if (!best || c.z.mean < best->z.mean) best = &c;
  }
  // C8 is the first panel: a stand-in must be more disordered than it.
  return best && best->name != "C8" ? best : nullptr;
}

Jobs plan_fig2(const FigureInput& in) {
  const ConfigSummary* c = find_config(in.results, "C2");
  if (!c) throw NothingToDraw("figure 'fig2': the results hold no configuration C2");
  const ResponseSummary* r = find_response(*c, 1e-4);
  if (!r) throw NothingToDraw("figure 'fig2': C2 has no response at delta_d = 1e-4");
  std::vector<const DepthSummary*> depths;
  for (double m : {2.0, 3.0, 5.0})
    if (const DepthSummary* d = find_depth(*r, m * kSqrt2); d && has_map(*d)) depths.push_back(d);
  if (depths.empty()) throw NothingToDraw("figure 'fig2': C2 has no map at h = 2√2, 3√2 or 5√2");
  return both_styles(in, "fig2", [&in, c, r, depths](MapStyle style) { return depth_page(in, *c, *r, depths, style, ""); });
}

Jobs plan_fig6(const FigureInput& in) {
  std::vector<AtDepth> entries;
  const auto add = [&](const ConfigSummary* c, std::string note) {
    const ResponseSummary* r = c ? find_response(*c, 1e-3) : nullptr;
    const DepthSummary* d = r ? find_depth(*r, 3 * kSqrt2) : nullptr;
    if (d && has_map(*d)) entries.push_back({c, r, d, joined_note(note, realisations_note(*c, *r))});
  };
  add(find_config(in.results, "C8"), "");
  if (const ConfigSummary* c11 = find_config(in.results, "C11")) add(c11, "");
  else if (const ConfigSummary* stand_in = c11_stand_in(in.results)) add(stand_in, "in C11's place");
  add(find_config(in.results, "C12"), "");
  if (entries.empty())
    throw NothingToDraw("figure 'fig6': none of C8, C11 (or its stand-in), C12 has a map at h = 3√2, delta_d = 1e-3");
  return both_styles(in, "fig6", [&in, entries](MapStyle style) { return configs_page(in, entries, style, "", true); });
}

Jobs plan_maps(const FigureInput& in) {
  Jobs jobs;
  const MapStyle style = in.options.map_style;
  // Per configuration and (method, delta_d): every depth, then the side view.
  for (const ConfigSummary& c : in.results.configs)
    for (const ResponseSummary& r : c.responses) {
      std::vector<const DepthSummary*> depths;
      for (const DepthSummary& d : r.depths)
        if (has_map(d)) depths.push_back(&d);
      if (depths.empty()) continue;
      const std::string stem = "maps_" + response_token(c, r);
      jobs.push_back({"maps", stem, [&in, &c, &r, depths, style] {
                        return depth_page(in, c, r, depths, style, response_title(c, r));
                      }, {}});
    }
  // Per (method, delta_d, depth) held by two or more configurations: the configurations.
  for (const ResponseKey& k : response_keys(in.results)) {
    std::vector<AtDepth> entries;
    for (const ConfigSummary& c : in.results.configs)
      for (const ResponseSummary& r : c.responses)
        if (r.method == k.method && r.delta_d == k.delta_d)
          if (const DepthSummary* d = find_depth(r, k.depth); d && has_map(*d)) entries.push_back({&c, &r, d, ""});
    if (entries.size() < 2) continue;
    const std::string stem = "maps_" + k.method + "_dd" + number_token(k.delta_d) + "_h" + number_token(k.depth);
    const std::string title = k.method + ", δd = " + delta_label(k.delta_d) + ", " + depth_label(k.depth);
    jobs.push_back({"maps", stem, [&in, entries, style, title] { return configs_page(in, entries, style, title); }, {}});
  }
  if (jobs.empty()) throw NothingToDraw("figure 'maps': the results hold no response maps");
  return jobs;
}

Jobs plan_side(const FigureInput& in) {
  Jobs jobs;
  const MapStyle style = in.options.map_style;
  for (const ConfigSummary& c : in.results.configs)
    for (const ResponseSummary& r : c.responses) {
      if (r.side.mean.nu == 0 || r.side.mean.nv == 0) continue;
      const std::string stem = "side_" + response_token(c, r);
      jobs.push_back({"side", stem, [&in, &c, &r, style] {
                        return map_page(map_figure(in, {{side_panel(in, c, r, style, "side view")}}, response_title(c, r)),
                                        response_text(c, r) + " " + style_text(style));
                      }, {}});
    }
  if (jobs.empty()) throw NothingToDraw("figure 'side': the results hold no side view");
  return jobs;
}

}  // namespace gp::figures::detail
