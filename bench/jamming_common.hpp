#pragma once
// What jamming_study's two response-length measures (the displacement fluctuation Q and the
// deviation E from the source's own continuum field, jamming_continuum.hpp) share: the table
// text, and the power law l* = A Delta z^e with its t test against -1 and its bootstrap over
// realisation paths.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "analysis/bootstrap.hpp"
#include "analysis/error.hpp"
#include "analysis/fits.hpp"
#include "render/line_plot.hpp"

namespace gp::bench {

using analysis::Interval;

inline std::string num(double v, const char* format = "%.4g") {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

inline std::string interval(const Interval& iv, const char* format = "%.4g") {
  return std::isfinite(iv.lo) ? "[" + num(iv.lo, format) + ", " + num(iv.hi, format) + "]" : "-";
}

// The power law l* = A Delta z^e through the points with a defined l* and interval, weighted by
// the interval's half-width over 1.96 (its standard error for a normal sampling distribution).
struct LengthFit {
  analysis::PowerLawFit fit;
  analysis::ExponentTest against_minus_one;
  std::vector<std::size_t> used;  // indices of the points fitted, ascending in Delta z
  bool defined = false;
};

inline double half_width_error(const Interval& iv) { return (iv.hi - iv.lo) / (2 * 1.959964); }

inline LengthFit fit_length(const std::vector<double>& delta_z, const std::vector<double>& l_star,
                            const std::vector<Interval>& iv) {
  LengthFit out;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < delta_z.size(); ++i)
    if (std::isfinite(delta_z[i]) && delta_z[i] > 0 && std::isfinite(l_star[i]) && std::isfinite(iv[i].lo) && iv[i].hi > iv[i].lo)
      order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return delta_z[a] < delta_z[b]; });
  if (order.size() < 3) return out;
  analysis::Profile p;
  for (std::size_t i : order) {
    p.x.push_back(delta_z[i]);
    p.value.push_back(l_star[i]);
    p.error.push_back(half_width_error(iv[i]));
  }
  try {
    out.fit = analysis::fit_power_law(p);
    out.against_minus_one = analysis::test_exponent(out.fit, -1.0);
    out.used = order;
    out.defined = true;
  } catch (const analysis::AnalysisError&) {
  }
  return out;
}

// The fitted law and a 1 / Delta z guide through its geometric centre, over the fitted range of
// dz (model curves: they do not set the axes).
inline void add_length_law(render::LinePlot& plot, const std::vector<double>& dz, const LengthFit& fit) {
  const double lo = dz[fit.used.front()], hi = dz[fit.used.back()];
  render::Series law, guide;
  law.label = "fit l* ~ #gDz#u" + num(fit.fit.exponent, "%.2f") + "#d";
  law.style = {{0, 0, 200}, render::Marker::none, false, render::LineStyle::dashed};
  guide.label = "1 / #gDz (guide)";
  guide.style = {{0, 140, 0}, render::Marker::none, false, render::LineStyle::dotted};
  law.data = guide.data = false;
  const double centre = std::sqrt(lo * hi), l_centre = fit.fit.prefactor * std::pow(centre, fit.fit.exponent);
  for (int k = 0; k <= 20; ++k) {
    const double x = lo * std::pow(hi / lo, k / 20.0);
    law.x.push_back(x);
    law.y.push_back(fit.fit.prefactor * std::pow(x, fit.fit.exponent));
    guide.x.push_back(x);
    guide.y.push_back(l_centre * centre / x);
  }
  plot.series.push_back(law);
  plot.series.push_back(guide);
}

// e's percentile interval per variant from a bootstrap over realisation paths (realisation r at
// every phi, resampled together, as for the jamming exponents). Per resample and variant v with
// a defined fit, each fitted phi i gets Delta z as the mean over its picked samples and l* =
// length(i, v, picks) (picks: indices into phi i's samples, NaN if undefined), weighted as in
// the fit by interval[i][v]. sample_realisation[i][k]: the realisation number of phi i's k-th
// sample; delta_z[i][r]: Delta z of realisation r at phi i.
inline std::vector<Interval> path_exponent_intervals(
    std::size_t paths, std::size_t resamples, std::uint64_t seed, const std::vector<std::vector<std::size_t>>& sample_realisation,
    const std::vector<std::vector<double>>& delta_z, const std::vector<LengthFit>& fits,
    const std::vector<std::vector<Interval>>& interval,
    const std::function<double(std::size_t, std::size_t, const std::vector<std::size_t>&)>& length) {
  const std::size_t variants = fits.size();
  if (resamples == 0) return std::vector<Interval>(variants);
  return analysis::bootstrap_intervals(paths, resamples, seed, variants, [&](const auto& pick) {
    std::vector<double> out(variants, NAN);
    const std::size_t phis = sample_realisation.size();
    std::vector<std::vector<std::size_t>> picks(phis);
    std::vector<double> dz(phis, NAN);
    for (std::size_t i = 0; i < phis; ++i) {
      double sum = 0;
      for (std::size_t r : pick)
        for (std::size_t k = 0; k < sample_realisation[i].size(); ++k)
          if (sample_realisation[i][k] == r) {
            picks[i].push_back(k);
            sum += delta_z[i][r];
          }
      if (!picks[i].empty()) dz[i] = sum / static_cast<double>(picks[i].size());
    }
    for (std::size_t v = 0; v < variants; ++v) {
      if (!fits[v].defined) continue;
      analysis::Profile p;
      bool ok = true;
      for (std::size_t i : fits[v].used) {
        const double l = picks[i].size() >= 2 ? length(i, v, picks[i]) : NAN;
        ok = ok && std::isfinite(l) && dz[i] > 0;
        p.x.push_back(dz[i]);
        p.value.push_back(l);
      }
      if (!ok) continue;
      std::vector<std::size_t> order(p.x.size());
      for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.x[a] < p.x[b]; });
      analysis::Profile q;
      for (std::size_t k : order) {
        q.x.push_back(p.x[k]);
        q.value.push_back(p.value[k]);
        q.error.push_back(half_width_error(interval[fits[v].used[k]][v]));
      }
      try {
        out[v] = analysis::fit_power_law(q).exponent;
      } catch (const analysis::AnalysisError&) {
      }
    }
    return out;
  });
}

}  // namespace gp::bench
