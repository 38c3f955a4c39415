#include "analysis/continuum_deviation.hpp"

#include <string>

#include "analysis/error.hpp"

namespace gp::analysis {

namespace {

void check(const ContinuumSample& s, std::size_t index) {
  const std::string who = "continuum deviation: realisation " + std::to_string(index);
  const std::size_t n = s.offset.size();
  if (n % 3 != 0 || s.displacement.size() != n || s.transverse.size() != n || s.longitudinal.size() != n)
    throw AnalysisError(who + ": offsets, displacements and continuum fields differ in size or are not 3 per particle");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(s.offset[i]) || !std::isfinite(s.displacement[i]) || !std::isfinite(s.transverse[i]) ||
        !std::isfinite(s.longitudinal[i]))
      throw AnalysisError(who + ": a non-finite value (particle " + std::to_string(i / 3) + ")");
}

void check_pick(const std::vector<ContinuumSample>& all, const std::vector<std::size_t>& pick) {
  if (pick.empty()) throw AnalysisError("continuum deviation: no realisation picked");
  for (std::size_t a : pick) {
    if (a >= all.size()) throw AnalysisError("continuum deviation: realisation index out of range");
    check(all[a], a);
  }
}

double distance(const ContinuumSample& s, std::size_t i) {
  return std::sqrt(s.offset[i] * s.offset[i] + s.offset[i + 1] * s.offset[i + 1] + s.offset[i + 2] * s.offset[i + 2]);
}

// sum |u - u_c|^2 and sum |u_c|^2 of one particle (i: its first coordinate).
void accumulate(const ContinuumSample& s, std::size_t i, const Compliances& c, double& deviation, double& continuum) {
  for (std::size_t k = i; k < i + 3; ++k) {
    const double uc = c.transverse * s.transverse[k] + c.longitudinal * s.longitudinal[k];
    deviation += (s.displacement[k] - uc) * (s.displacement[k] - uc);
    continuum += uc * uc;
  }
}

}  // namespace

Compliances fit_compliances(const std::vector<ContinuumSample>& all, const std::vector<std::size_t>& pick, double r_min,
                            double r_max) {
  check_pick(all, pick);
  if (!(r_min >= 0 && r_max > r_min)) throw AnalysisError("continuum fit: the window needs 0 <= r_min < r_max");
  // Normal equations of min sum |u - a U_a - b U_b|^2.
  double aa = 0, ab = 0, bb = 0, ua = 0, ub = 0;
  std::size_t used = 0;
  for (std::size_t p : pick) {
    const ContinuumSample& s = all[p];
    for (std::size_t i = 0; i < s.offset.size(); i += 3) {
      const double r = distance(s, i);
      if (!(r >= r_min && r < r_max)) continue;
      ++used;
      for (std::size_t k = i; k < i + 3; ++k) {
        aa += s.transverse[k] * s.transverse[k];
        ab += s.transverse[k] * s.longitudinal[k];
        bb += s.longitudinal[k] * s.longitudinal[k];
        ua += s.displacement[k] * s.transverse[k];
        ub += s.displacement[k] * s.longitudinal[k];
      }
    }
  }
  if (used == 0) throw AnalysisError("continuum fit: no particle in the window");
  const double det = aa * bb - ab * ab;
  if (!(det > 1e-12 * aa * bb)) throw AnalysisError("continuum fit: the two basis fields are not independent in the window");
  return {(ua * bb - ub * ab) / det, (ub * aa - ua * ab) / det};
}

ElasticModuli elastic_moduli(const Compliances& c) {
  if (!(c.transverse > 0 && c.longitudinal > 0))
    throw AnalysisError("continuum moduli: the compliances are not both positive (a = " + std::to_string(c.transverse) +
                        ", b = " + std::to_string(c.longitudinal) + ")");
  const double g = 1 / c.transverse, m = 1 / c.longitudinal;  // m = lambda + 2G
  return {g, m - 4 * g / 3, (m - 2 * g) / (2 * (m - g))};
}

ContinuumDeviation continuum_deviation(const std::vector<ContinuumSample>& all, const std::vector<std::size_t>& pick,
                                       const ShellGrid& g, const Compliances& c) {
  check_pick(all, pick);
  if (!(g.r_min >= 0 && g.width > 0 && g.r_max >= g.r_min + g.width && std::isfinite(g.r_max)))
    throw AnalysisError("continuum deviation: shells need 0 <= r_min, width > 0 and r_max >= r_min + width");
  if (!std::isfinite(c.transverse) || !std::isfinite(c.longitudinal))
    throw AnalysisError("continuum deviation: non-finite compliances");
  // Whole shells only, as the displacement fluctuation's.
  const auto shells = static_cast<std::size_t>(std::floor((g.r_max - g.r_min) / g.width * (1 + 1e-12)));
  std::vector<double> deviation(shells, 0.0), continuum(shells, 0.0);
  std::vector<std::size_t> count(shells, 0);
  for (std::size_t p : pick) {
    const ContinuumSample& s = all[p];
    for (std::size_t i = 0; i < s.offset.size(); i += 3) {
      const double r = distance(s, i);
      if (!(r >= g.r_min && r < g.r_max)) continue;
      const auto k = static_cast<std::size_t>((r - g.r_min) / g.width);
      if (k >= shells) continue;
      accumulate(s, i, c, deviation[k], continuum[k]);
      ++count[k];
    }
  }
  ContinuumDeviation out;
  for (std::size_t k = 0; k < shells; ++k) {
    if (count[k] < min_shell_samples) continue;
    out.r.push_back(g.r_min + (static_cast<double>(k) + 0.5) * g.width);
    out.ratio.push_back(continuum[k] > 0 ? std::sqrt(deviation[k] / continuum[k]) : INFINITY);
    out.samples.push_back(count[k]);
  }
  if (out.r.empty())
    throw AnalysisError("continuum deviation: no shell holds " + std::to_string(min_shell_samples) + " particles");
  return out;
}

double sample_deviation(const ContinuumSample& s, double r_lo, double r_hi, const Compliances& c) {
  check(s, 0);
  double deviation = 0, continuum = 0;
  std::size_t used = 0;
  for (std::size_t i = 0; i < s.offset.size(); i += 3) {
    const double r = distance(s, i);
    if (!(r >= r_lo && r < r_hi)) continue;
    accumulate(s, i, c, deviation, continuum);
    ++used;
  }
  if (used == 0) return NAN;
  return continuum > 0 ? std::sqrt(deviation / continuum) : INFINITY;
}

double deviation_length(const ContinuumDeviation& e, double threshold) { return last_crossing(e.r, e.ratio, threshold); }

}  // namespace gp::analysis
