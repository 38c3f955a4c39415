#include "analysis/jamming_scaling.hpp"

#include <cmath>
#include <string>

#include "analysis/ensemble.hpp"
#include "analysis/error.hpp"

namespace gp::analysis {
namespace {

struct Fit {
  double phi_j = NAN;
  PowerLawFit delta_z, pressure;
  bool defined = false;
};

// The finite values of v at the indices `pick`.
std::vector<double> picked(const std::vector<double>& v, const std::vector<std::size_t>& pick) {
  std::vector<double> out;
  for (std::size_t i : pick)
    if (std::isfinite(v[i])) out.push_back(v[i]);
  return out;
}

// phi_J and the two power laws from the realisations `pick`; with `strict`, an undefined fit
// throws (the point estimate), else it is returned undefined (a bootstrap resample).
Fit fit_once(const std::vector<PhiSamples>& data, std::size_t points, const std::vector<std::size_t>& pick,
             bool strict) {
  auto undefined = [&](const std::string& why) {
    if (strict) throw AnalysisError("jamming scaling: " + why);
    return Fit{};
  };
  std::vector<Estimate> dz, p;
  for (const PhiSamples& s : data) {
    const std::vector<double> z = picked(s.delta_z, pick), q = picked(s.pressure, pick);
    if (q.size() < 2) return undefined("phi = " + std::to_string(s.phi) + " has fewer than 2 jammed realisations");
    dz.push_back(ensemble_mean(z));
    p.push_back(ensemble_mean(q));
  }
  Profile line;
  for (std::size_t i = 0; i < points; ++i) {
    line.x.push_back(data[i].phi);
    line.value.push_back(p[i].mean);
  }
  const LineFit f = fit_line(line);
  if (!(f.slope > 0))
    return undefined("the pressure does not rise with phi over the lowest " + std::to_string(points) + " volume fractions");
  Fit out;
  out.phi_j = -f.intercept / f.slope;
  Profile zp, pp;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double x = data[i].phi - out.phi_j;
    if (!(x > 0 && dz[i].mean > 0 && p[i].mean > 0))
      return undefined("phi = " + std::to_string(data[i].phi) + " is not above phi_J = " + std::to_string(out.phi_j) +
                       " with Delta z > 0 and p > 0");
    zp.x.push_back(x);
    zp.value.push_back(dz[i].mean);
    zp.error.push_back(dz[i].error);
    pp.x.push_back(x);
    pp.value.push_back(p[i].mean);
    pp.error.push_back(p[i].error);
  }
  out.delta_z = fit_power_law(zp);
  out.pressure = fit_power_law(pp);
  out.defined = true;
  return out;
}

}  // namespace

JammingScaling fit_jamming_scaling(const std::vector<PhiSamples>& data, std::size_t points, std::size_t resamples,
                                   std::uint64_t seed) {
  if (data.size() < 3) throw AnalysisError("jamming scaling: needs at least 3 volume fractions");
  if (points < 3 || points > data.size())
    throw AnalysisError("jamming point: points = " + std::to_string(points) + " must lie in [3, " +
                        std::to_string(data.size()) + "]");
  const std::size_t n = data.front().pressure.size();
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i].pressure.size() != n || data[i].delta_z.size() != n)
      throw AnalysisError("jamming scaling: every phi needs the same realisations for Delta z and pressure");
    if (i > 0 && !(data[i].phi > data[i - 1].phi)) throw AnalysisError("jamming scaling: phi must be strictly ascending");
  }
  std::vector<std::size_t> all(n);
  for (std::size_t r = 0; r < n; ++r) all[r] = r;
  const Fit best = fit_once(data, points, all, true);
  JammingScaling out;
  out.phi_j = best.phi_j;
  out.phi_j_points = points;
  out.delta_z = best.delta_z;
  out.pressure = best.pressure;
  out.delta_z_half = test_exponent(best.delta_z, 0.5);
  out.pressure_one = test_exponent(best.pressure, 1.0);
  if (resamples == 0) return out;
  const std::vector<Interval> iv = bootstrap_intervals(n, resamples, seed, 3, [&](const std::vector<std::size_t>& pick) {
    try {
      const Fit f = fit_once(data, points, pick, false);
      if (f.defined) return std::vector<double>{f.phi_j, f.delta_z.exponent, f.pressure.exponent};
    } catch (const AnalysisError&) {
      // A resample that draws one realisation only at some phi has no standard error there
      // to weight the power laws with: undefined, like the others above.
    }
    return std::vector<double>(3, NAN);
  });
  out.phi_j_interval = iv[0];
  out.delta_z_exponent = iv[1];
  out.pressure_exponent = iv[2];
  return out;
}

}  // namespace gp::analysis
