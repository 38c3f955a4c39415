#include "analysis/displacement_fluctuation.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "analysis/error.hpp"

namespace gp::analysis {

namespace {

void check(const DisplacementSample& s, std::size_t index) {
  const std::string who = "displacement fluctuation: realisation " + std::to_string(index);
  if (s.offset.size() != s.displacement.size() || s.offset.size() % 3 != 0)
    throw AnalysisError(who + ": offsets and displacements differ in size or are not 3 per particle");
  for (std::size_t i = 0; i < s.offset.size(); ++i)
    if (!std::isfinite(s.offset[i]) || !std::isfinite(s.displacement[i]))
      throw AnalysisError(who + ": a non-finite offset or displacement (particle " + std::to_string(i / 3) + ")");
}

// Calls f(shell, r_hat, v) for every particle of the picked realisations inside the grid,
// v = r^2 u the rescaled displacement.
template <class F>
void for_each_in_shells(const std::vector<DisplacementSample>& all, const std::vector<std::size_t>& pick,
                        const ShellGrid& g, std::size_t shells, F&& f) {
  for (std::size_t a : pick) {
    const DisplacementSample& s = all[a];
    for (std::size_t i = 0; i + 2 < s.offset.size(); i += 3) {
      const double x = s.offset[i], y = s.offset[i + 1], z = s.offset[i + 2];
      const double r = std::sqrt(x * x + y * y + z * z);
      if (!(r >= g.r_min && r < g.r_max)) continue;
      const std::size_t k = static_cast<std::size_t>((r - g.r_min) / g.width);
      if (k >= shells) continue;
      const double n[3] = {x / r, y / r, z / r};
      const double v[3] = {r * r * s.displacement[i], r * r * s.displacement[i + 1], r * r * s.displacement[i + 2]};
      f(k, n, v);
    }
  }
}

}  // namespace

RadialFluctuation radial_fluctuation(const std::vector<DisplacementSample>& all, const std::vector<std::size_t>& pick,
                                     const ShellGrid& g) {
  if (pick.empty()) throw AnalysisError("displacement fluctuation: no realisation picked");
  if (!(g.r_min >= 0 && g.width > 0 && g.r_max >= g.r_min + g.width && std::isfinite(g.r_max)))
    throw AnalysisError("displacement fluctuation: shells need 0 <= r_min, width > 0 and r_max >= r_min + width");
  for (std::size_t a : pick) {
    if (a >= all.size()) throw AnalysisError("displacement fluctuation: realisation index out of range");
    check(all[a], a);
  }
  // Whole shells only: a last shell cut by r_max would hold a sliver of its volume, labelled by
  // a centre beyond r_max.
  const auto shells = static_cast<std::size_t>(std::floor((g.r_max - g.r_min) / g.width * (1 + 1e-12)));
  std::vector<double> radial(shells, 0.0), squares(shells, 0.0);
  std::vector<std::size_t> count(shells, 0);
  // Two passes: the shell means first, then the departures from them (no cancellation of
  // large sums of squares).
  for_each_in_shells(all, pick, g, shells, [&](std::size_t k, const double* n, const double* v) {
    radial[k] += v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
    ++count[k];
  });
  for (std::size_t k = 0; k < shells; ++k)
    if (count[k]) radial[k] /= static_cast<double>(count[k]);
  for_each_in_shells(all, pick, g, shells, [&](std::size_t k, const double* n, const double* v) {
    for (int c = 0; c < 3; ++c) {
      const double d = v[c] - radial[k] * n[c];
      squares[k] += d * d;
    }
  });
  RadialFluctuation out;
  for (std::size_t k = 0; k < shells; ++k) {
    if (count[k] < min_shell_samples) continue;
    const double n = static_cast<double>(count[k]);
    const double f2 = squares[k] / n;
    const double signal2 = radial[k] * radial[k] - f2 / n;
    out.r.push_back(g.r_min + (static_cast<double>(k) + 0.5) * g.width);
    out.mean.push_back(radial[k]);
    out.fluctuation.push_back(std::sqrt(f2));
    out.ratio.push_back(signal2 > 0 ? std::sqrt(f2 / signal2) : std::numeric_limits<double>::infinity());
    out.samples.push_back(count[k]);
  }
  if (out.r.empty())
    throw AnalysisError("displacement fluctuation: no shell holds " + std::to_string(min_shell_samples) + " particles");
  return out;
}

RadialFluctuation radial_fluctuation(const std::vector<DisplacementSample>& all, const ShellGrid& shells) {
  std::vector<std::size_t> every(all.size());
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
  return radial_fluctuation(all, every, shells);
}

double fluctuation_length(const RadialFluctuation& f, double threshold) { return last_crossing(f.r, f.ratio, threshold); }

double last_crossing(const std::vector<double>& r, const std::vector<double>& ratio, double threshold) {
  if (r.empty() || r.size() != ratio.size())
    throw AnalysisError("response length: no shells, or radii and ratios differ in size");
  if (!(threshold > 0)) throw AnalysisError("response length: the threshold must be > 0");
  const std::size_t n = r.size();
  if (!(ratio[n - 1] < threshold)) return NAN;  // still above it at r_max: l* beyond the range
  std::size_t k = n - 1;
  while (k > 0 && ratio[k - 1] < threshold) --k;
  if (k == 0) return NAN;  // below it everywhere: l* below the first shell
  // ratio[k - 1] >= threshold > ratio[k]; the first may be +inf (no signal): the crossing is at r[k].
  if (!std::isfinite(ratio[k - 1])) return r[k];
  const double t = (ratio[k - 1] - threshold) / (ratio[k - 1] - ratio[k]);
  return r[k - 1] + t * (r[k] - r[k - 1]);
}

}  // namespace gp::analysis
