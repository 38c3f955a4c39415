#include "analysis/peaks.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace gp::analysis {

namespace {

struct Vertex {
  double x;
  double value;
};

// Vertex of the parabola through samples i-1, i, i+1 (i interior); falls back to the sample when
// the three are collinear, which happens only on a plateau of three equal values.
Vertex parabolic_vertex(const Profile& p, std::size_t i) {
  const double x0 = p.x[i - 1], x1 = p.x[i], x2 = p.x[i + 1];
  const double y0 = p.value[i - 1], y1 = p.value[i], y2 = p.value[i + 1];
  const double d10 = x1 - x0, d12 = x1 - x2;
  const double denom = d10 * (y1 - y2) - d12 * (y1 - y0);
  if (denom == 0.0) return {x1, y1};
  const double xv = x1 - 0.5 * (d10 * d10 * (y1 - y2) - d12 * d12 * (y1 - y0)) / denom;
  // Lagrange form of the same parabola, evaluated at the vertex.
  const double yv = y0 * (xv - x1) * (xv - x2) / ((x0 - x1) * (x0 - x2)) +
                    y1 * (xv - x0) * (xv - x2) / ((x1 - x0) * (x1 - x2)) +
                    y2 * (xv - x0) * (xv - x1) / ((x2 - x0) * (x2 - x1));
  return {xv, yv};
}

// Interior maxima; a run of equal samples counts once, at its middle sample.
std::vector<std::size_t> local_maxima(const std::vector<double>& v) {
  std::vector<std::size_t> maxima;
  std::size_t i = 1;
  while (i + 1 < v.size()) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[i]) ++j;
    if (j + 1 < v.size() && v[i - 1] < v[i] && v[j + 1] < v[i]) maxima.push_back((i + j) / 2);
    i = j + 1;
  }
  return maxima;
}

std::size_t argmin_between(const std::vector<double>& v, std::size_t a, std::size_t b) {
  const auto first = v.begin() + static_cast<std::ptrdiff_t>(std::min(a, b));
  const auto last = v.begin() + static_cast<std::ptrdiff_t>(std::max(a, b)) + 1;
  return static_cast<std::size_t>(std::min_element(first, last) - v.begin());
}

// Walks from sample `from` in direction `step` (+1 or -1), at most to sample `stop`, to the first
// sample below `half`; returns the linearly interpolated crossing, or nullopt if none is reached.
std::optional<double> half_crossing(const Profile& p, std::size_t from, int step, std::size_t stop,
                                    double half) {
  std::size_t k = from;
  while (k != stop) {
    const std::size_t next = step > 0 ? k + 1 : k - 1;
    if (p.value[next] < half) {
      const double t = (p.value[k] - half) / (p.value[k] - p.value[next]);
      return p.x[k] + t * (p.x[next] - p.x[k]);
    }
    k = next;
  }
  return std::nullopt;
}

// Half-height edges of the peak at sample i of p (heights above the baseline). For a double
// peak, `dip` is the dip sample between the two peaks: the walk towards the partner stops
// there, and if it finds no crossing the dip's refined position becomes the inner edge.
// Returns the peak with NaN edges and fwhm when its outer side never falls to half height.
Peak measure_peak(const Profile& p, std::size_t i, std::optional<std::size_t> dip) {
  const Vertex top = parabolic_vertex(p, i);
  Peak peak{top.x, top.value};
  const double half = 0.5 * top.value;
  const bool dip_left = dip && *dip < i;
  const bool dip_right = dip && *dip > i;
  const auto left = half_crossing(p, i, -1, dip_left ? *dip : 0, half);
  const auto right = half_crossing(p, i, +1, dip_right ? *dip : p.x.size() - 1, half);
  if ((!left && !dip_left) || (!right && !dip_right)) return peak;
  if (left && right) {
    peak.left = *left;
    peak.right = *right;
    peak.fwhm = *right - *left;
    return peak;
  }
  const double dip_x = parabolic_vertex(p, *dip).x;
  peak.inner_edge_at_dip = true;
  if (left) {
    peak.left = *left;
    peak.right = dip_x;
    peak.fwhm = 2.0 * (top.x - *left);
  } else {
    peak.left = dip_x;
    peak.right = *right;
    peak.fwhm = 2.0 * (*right - top.x);
  }
  return peak;
}

// The resolved maxima (sample indices, ascending): significant maxima taken by decreasing
// height, each kept when the profile dips to dip_fraction of its height below it between it
// and every higher kept one.
std::vector<std::size_t> resolved_maxima(const std::vector<double>& y, const PeakOptions& o, double top) {
  std::vector<std::size_t> significant;
  for (std::size_t i : local_maxima(y))
    if (y[i] >= o.comparable_fraction * top) significant.push_back(i);
  // Highest first; equal heights by position, so the order is fixed.
  std::stable_sort(significant.begin(), significant.end(), [&](std::size_t a, std::size_t b) { return y[a] > y[b]; });
  std::vector<std::size_t> kept;
  for (std::size_t m : significant) {
    const bool resolved = std::all_of(kept.begin(), kept.end(), [&](std::size_t k) {
      return y[argmin_between(y, m, k)] <= (1.0 - o.dip_fraction) * y[m];
    });
    if (resolved) kept.push_back(m);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace

std::string_view to_string(PeakShape shape) {
  switch (shape) {
    case PeakShape::single: return "single";
    case PeakShape::double_peak: return "double";
    case PeakShape::one_sided: return "one-sided";
    case PeakShape::irregular: return "irregular";
  }
  return "irregular";
}

double PeakAnalysis::separation() const {
  if (shape != PeakShape::double_peak)
    throw AnalysisError("peak analysis: only a double-peaked profile has a peak separation");
  return maxima[1].x - maxima[0].x;
}

PeakAnalysis analyse_peaks(const Profile& profile, double h, double baseline, const PeakOptions& options) {
  validate_profile(profile, 5, "peak analysis");
  if (!(h > 0.0 && std::isfinite(h))) throw AnalysisError("peak analysis: depth h must be positive");
  if (!std::isfinite(baseline)) throw AnalysisError("peak analysis: the baseline is not finite");
  if (!(options.axis_fraction > 0.0 && options.axis_fraction < 1.0))
    throw AnalysisError("peak analysis: axis_fraction must lie in (0, 1)");
  if (!(options.comparable_fraction > 0.0 && options.comparable_fraction <= 1.0))
    throw AnalysisError("peak analysis: comparable_fraction must lie in (0, 1]");
  if (!(options.dip_fraction > 0.0 && options.dip_fraction < 1.0))
    throw AnalysisError("peak analysis: dip_fraction must lie in (0, 1)");

  Profile above = profile;  // heights above the baseline
  above.error.clear();
  for (double& v : above.value) v -= baseline;
  const std::vector<double>& y = above.value;
  const double top = *std::max_element(y.begin(), y.end());
  if (!(top > 0.0)) throw AnalysisError("peak analysis: no sample lies above the baseline");
  const std::vector<std::size_t> kept = resolved_maxima(y, options, top);
  if (kept.empty())
    throw AnalysisError("peak analysis: no interior maximum (is the peak cut off by the profile's end?)");

  PeakAnalysis result;
  result.baseline = baseline;
  result.axis_distance = options.axis_fraction * h;
  std::vector<double> x;
  for (std::size_t i : kept) x.push_back(parabolic_vertex(above, i).x);
  const bool left = std::any_of(x.begin(), x.end(), [](double v) { return v < 0.0; });
  const bool right = std::any_of(x.begin(), x.end(), [](double v) { return v > 0.0; });

  const bool near_axis = std::all_of(x.begin(), x.end(), [&](double v) { return std::abs(v) <= result.axis_distance; });
  if (kept.size() == 2 && x[0] < 0.0 && x[1] > 0.0 && !near_axis) {
    const std::size_t dip = argmin_between(y, kept[0], kept[1]);
    const Vertex v = parabolic_vertex(above, dip);
    result.shape = PeakShape::double_peak;
    result.dip = Dip{v.x, v.value};
    result.maxima = {measure_peak(above, kept[0], dip), measure_peak(above, kept[1], dip)};
    result.width = 0.5 * (result.maxima[0].fwhm + result.maxima[1].fwhm);
  } else {
    for (std::size_t i : kept) {
      const Vertex v = parabolic_vertex(above, i);
      result.maxima.push_back(Peak{v.x, v.value});
    }
    if (near_axis) {
      // One lobe on the axis; maxima it splits into within the near-axis distance are finer
      // than the shapes describe: the lobe is measured from its highest maximum.
      const std::size_t top_index =
          *std::max_element(kept.begin(), kept.end(), [&](std::size_t a, std::size_t b) { return y[a] < y[b]; });
      result.shape = PeakShape::single;
      result.maxima = {measure_peak(above, top_index, std::nullopt)};
      result.width = result.maxima[0].fwhm;
    } else {
      result.shape = left && right ? PeakShape::irregular : PeakShape::one_sided;
    }
  }
  if ((result.shape == PeakShape::single || result.shape == PeakShape::double_peak) && !std::isfinite(result.width))
    result.note = "a peak does not fall to half height before the end of the profile";
  return result;
}

}  // namespace gp::analysis
