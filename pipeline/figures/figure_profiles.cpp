// Figs. 3 and 7 and the profiles and boussinesq families: rescaled central cuts sigma h^2 / F
// against x, and their comparison with the isotropic-elastic models.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "figures/figure_common.hpp"
#include "figures/figure_models.hpp"

namespace gp::figures::detail {
namespace {

constexpr double kSqrt2 = std::numbers::sqrt2;
const render::AxisLabel kX{"x", "d"};
const render::AxisLabel kRescaled{"σ h² / F", "", true};
constexpr render::Rgb kGrey{150, 150, 150};
// A cut holds a sample every ~0.05 d: one marker per d (the lattice's spacing in a (001)
// layer is 0.7 d) keeps the profile's shape readable; a marker per sample would be a solid
// band, ~450 overlapping markers per curve, that hides the other delta_d.
constexpr double kMarkerStep = 1.0;  // d

// Depth k of a cut plot: its colour (black is kept for single-depth plots) and marker.
render::SeriesStyle depth_style(std::size_t k) {
  static const render::Marker markers[5] = {render::Marker::circle, render::Marker::square, render::Marker::diamond,
                                            render::Marker::triangle_up, render::Marker::triangle_down};
  return {series_colour(k + 1), markers[k % 5], false, render::LineStyle::none};
}

// Fig. 3's encoding of delta_d: open markers, filled markers, a grey line (then dashed, dotted),
// the line drawn over the markers (render/line_plot.hpp) and wide enough to show across them.
render::SeriesStyle delta_style(std::size_t j, render::SeriesStyle depth) {
  switch (j) {
    case 0: depth.open = true; return depth;
    case 1: return depth;
    default:
      return {kGrey, render::Marker::none, false, j == 2 ? render::LineStyle::solid
                                                  : j == 3 ? render::LineStyle::dashed
                                                           : render::LineStyle::dotted, 1.3};
  }
}

// The open markers sit on x = k d, the filled ones half a step beside them: in the linear
// regime the delta_d collapse onto one curve, and markers at the same x would hide each other.
double delta_phase(std::size_t j) { return j == 1 ? 0.5 * kMarkerStep : 0.0; }

// The cuts of one configuration and method for every (delta_d, depth) given, with the legend
// factorised: one entry per depth (colour, marker) and one per delta_d (fill or line).
render::LinePlot cuts_plot(const std::vector<const ResponseSummary*>& responses,
                           const std::vector<double>& depths, std::string title) {
  render::LinePlot plot;
  plot.title = std::move(title);
  plot.x = kX;
  plot.y = kRescaled;
  for (std::size_t j = 0; j < responses.size(); ++j)
    for (std::size_t k = 0; k < depths.size(); ++k) {
      const DepthSummary* d = find_depth(*responses[j], depths[k]);
      if (!d || !has_cut(*d)) continue;
      render::Series s = profile_series(d->cut, "", delta_style(j, depth_style(k)));
      if (s.style.marker == render::Marker::none) s.y_error.clear();  // a line: its band would hide the markers
      s.marker_step = kMarkerStep;
      s.marker_phase = delta_phase(j);
      plot.series.push_back(std::move(s));
    }
  for (std::size_t k = 0; k < depths.size(); ++k) plot.legend.push_back({depth_label(depths[k]), depth_style(k)});
  if (responses.size() > 1) {
    const render::SeriesStyle black{render::kBlack, render::Marker::circle, false, render::LineStyle::none};
    for (std::size_t j = 0; j < responses.size(); ++j)
      plot.legend.push_back({"δd = " + delta_label(responses[j]->delta_d), delta_style(j, black)});
  }
  return plot;
}

std::vector<double> dense(double lo, double hi, int n = 241) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = lo + (hi - lo) * i / (n - 1);
  return x;
}

// One cut with the model curves over it (Fig. 7).
render::LinePlot model_plot(const ConfigSummary& c, const ResponseSummary& r, const DepthSummary& d,
                            std::string title) {
  render::LinePlot plot;
  plot.title = std::move(title);
  plot.x = kX;
  plot.y = kRescaled;
  render::Series data = profile_series(d.cut, c.name + ", mean of " + std::to_string(r.realisations),
                                       {render::kBlack, render::Marker::circle, false, render::LineStyle::none});
  data.marker_step = kMarkerStep;
  const std::vector<double> x = dense(data.x.front(), data.x.back());
  plot.series.push_back(std::move(data));
  // Boussinesq at F dashed, fitted dotted in the same colour; the centre of dilatation solid.
  // Boussinesq at F is the paper's comparison, a reference that the axes show in full unless
  // it alone would stretch them more than 3 times (then its legend entry says how far it
  // goes); the fitted curves follow the data and are clipped to the axes.
  for (const ModelCurve& m : isotropic_models(x, d, r.force)) {
    render::Series s;
    s.label = m.label;
    s.x = x;
    s.y = m.rescaled;
    s.data = m.model == Model::boussinesq_at_force;
    s.reference = s.data;
    const bool dilatation = m.model == Model::dilatation_fitted;
    const bool fitted = m.model != Model::boussinesq_at_force;
    s.style = {series_colour(dilatation ? 2 : 1), render::Marker::none, false,
               dilatation ? render::LineStyle::solid : fitted ? render::LineStyle::dotted : render::LineStyle::dashed,
               fitted ? 1.3 : 1.1};
    plot.series.push_back(std::move(s));
  }
  return plot;
}

// Which amplitude each model curve uses, for the page's metadata.
std::string models_text(const DepthSummary& d) {
  return "models=boussinesq(amplitude F),boussinesq(fitted A/F=" + number_token(d.boussinesq.amplitude) +
         "),dilatation_centre(fitted M/F=" + number_token(d.dilatation.amplitude) +
         " d) fits_above_baseline=" + number_token(d.features.baseline);
}

std::string delta_list(const std::vector<const ResponseSummary*>& rs) {
  std::string s = "delta_d=";
  for (const ResponseSummary* r : rs) append_item(s, number_token(r->delta_d), ",");
  return s;
}

}  // namespace

Jobs plan_fig3(const FigureInput& in) {
  const ConfigSummary* c = find_config(in.results, "C2");
  if (!c) throw NothingToDraw("figure 'fig3': the results hold no configuration C2");
  std::vector<const ResponseSummary*> responses;
  for (double dd : {1e-4, 1e-3, 1e-2})
    if (const ResponseSummary* r = find_response(*c, dd)) responses.push_back(r);
  std::vector<double> depths;
  for (double m : {2.0, 3.0, 5.0}) {
    bool any = false;
    for (const ResponseSummary* r : responses)
      if (const DepthSummary* d = find_depth(*r, m * kSqrt2)) any |= has_cut(*d);
    if (any) depths.push_back(m * kSqrt2);
  }
  if (depths.empty()) throw NothingToDraw("figure 'fig3': C2 has no central cut at h = 2√2, 3√2 or 5√2");
  return {{"fig3", "fig3", [responses, depths] {
             return plot_page({cuts_plot(responses, depths, "")}, {62},
                              "config=C2 method=" + responses.front()->method + " " + delta_list(responses));
           }, {}}};
}

Jobs plan_fig7(const FigureInput& in) {
  const ConfigSummary* c = find_config(in.results, "C12");
  const ResponseSummary* r = c ? find_response(*c, 1e-3) : nullptr;
  const DepthSummary* d = r ? find_depth(*r, 3 * kSqrt2) : nullptr;
  if (!d || !has_cut(*d) || !(r->force > 0))
    throw NothingToDraw("figure 'fig7': the results hold no C12 cut at h = 3√2, delta_d = 1e-3");
  return {{"fig7", "fig7", [c, r, d] {
             return plot_page({model_plot(*c, *r, *d, "")}, {62},
                              "config=C12 method=" + r->method + " delta_d=" + number_token(r->delta_d) +
                                  " h=" + number_token(d->depth) + " F=" + number_token(r->force) + " " +
                                  models_text(*d));
           }, {}}};
}

Jobs plan_profiles(const FigureInput& in) {
  Jobs jobs;
  for (const ConfigSummary& c : in.results.configs) {
    std::vector<std::string> methods;
    for (const ResponseSummary& r : c.responses)
      if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
    for (const std::string& method : methods) {
      std::vector<const ResponseSummary*> responses;
      std::vector<double> depths;
      for (const ResponseSummary& r : c.responses) {
        if (r.method != method) continue;
        responses.push_back(&r);
        for (const DepthSummary& d : r.depths)
          if (has_cut(d) && std::none_of(depths.begin(), depths.end(), [&](double h) { return std::abs(h - d.depth) < 1e-9; }))
            depths.push_back(d.depth);
      }
      if (depths.empty()) continue;
      std::sort(depths.begin(), depths.end());
      // At most five depths (marker shapes) and three delta_d (encodings) per panel.
      const std::string stem = "profiles_" + c.name + "_" + method;
      jobs.push_back({"profiles", stem, [&c, method, responses, depths] {
                        std::vector<render::LinePlot> plots;
                        for (std::size_t a = 0; a < depths.size(); a += 5) {
                          const std::vector<double> part(depths.begin() + a,
                                                         depths.begin() + std::min(depths.size(), a + 5));
                          for (std::size_t b = 0; b < responses.size(); b += 3) {
                            const std::vector<const ResponseSummary*> some(
                                responses.begin() + b, responses.begin() + std::min(responses.size(), b + 3));
                            plots.push_back(cuts_plot(some, part, c.name + ", " + method + " response"));
                          }
                        }
                        const std::vector<double> heights(plots.size(), 66.0);
                        return plot_page(std::move(plots), heights,
                                         "config=" + c.name + " method=" + method + " " + delta_list(responses));
                      }, {}});
    }
  }
  if (jobs.empty()) throw NothingToDraw("figure 'profiles': the results hold no central cut");
  return jobs;
}

Jobs plan_boussinesq(const FigureInput& in) {
  Jobs jobs;
  for (const ConfigSummary& c : in.results.configs)
    for (const ResponseSummary& r : c.responses) {
      if (!(r.force > 0)) continue;
      std::vector<const DepthSummary*> depths;
      for (const DepthSummary& d : r.depths)
        if (has_cut(d) && d.depth > 0) depths.push_back(&d);
      if (depths.empty()) continue;
      const std::string stem = "boussinesq_" + response_token(c, r);
      jobs.push_back({"boussinesq", stem, [&c, &r, depths] {
                        std::vector<render::LinePlot> plots;
                        for (const DepthSummary* d : depths)
                          plots.push_back(model_plot(c, r, *d, response_title(c, r) + ", " + depth_label(d->depth)));
                        const std::vector<double> heights(plots.size(), 52.0);
                        return plot_page(std::move(plots), heights,
                                         "config=" + c.name + " method=" + r.method + " delta_d=" +
                                             number_token(r.delta_d) + " F=" + number_token(r.force));
                      }, {}});
    }
  if (jobs.empty()) throw NothingToDraw("figure 'boussinesq': the results hold no central cut");
  return jobs;
}

}  // namespace gp::figures::detail
