#pragma once
// A synthetic gp::EnsembleResults for the results-file and figure tests: maps, side views and
// central cuts built from the convection-wave form with known parameters (double peaks at
// x = +-c'h of standard deviation omega h), the fits computed by the analysis library from
// those data, and a few deliberate edge cases (NaN pixels, an absent fit, a profile without
// error bars, an empty side view).
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/convection_wave.hpp"
#include "analysis/convection_wave_fit.hpp"
#include "analysis/coordination_table.hpp"
#include "analysis/fits.hpp"
#include "results/ensemble_results.hpp"

namespace gp::test {

struct SyntheticShape {
  double c_prime;  // peaks at +-c'h
  double omega;    // standard deviation omega h
};

// Rescaled CW profile sigma h^2 / F on x = -11 .. 11 (step 0.5).
inline analysis::Profile synthetic_cut(double h, SyntheticShape s, bool with_error) {
  analysis::Profile p;
  for (int i = -22; i <= 22; ++i) {
    const double x = 0.5 * i;
    p.x.push_back(x);
    p.value.push_back(analysis::convection_wave_stress(x, h, 1.0, s.c_prime, s.omega) * h * h);
    if (with_error) p.error.push_back(0.002 + 0.01 * p.value.back());
  }
  return p;
}

// A face map of the CW form along both in-plane axes, sigma in k/d for source force F; the
// corners (|u|, |v| > 10.5) are empty (NaN), as where no particle fell.
inline MeanMap synthetic_map(double h, double force, SyntheticShape s, double pixel = 0.5) {
  MeanMap m;
  const std::ptrdiff_t K = 22;
  m.mean.nu = m.mean.nv = 2 * K + 1;
  m.mean.pixel = pixel;
  m.mean.first_u = m.mean.first_v = -K;
  for (std::ptrdiff_t j = -K; j <= K; ++j)
    for (std::ptrdiff_t i = -K; i <= K; ++i) {
      const double u = i * pixel, v = j * pixel;
      const double r = std::hypot(u, v);
      const bool empty = std::abs(u) > 10.5 && std::abs(v) > 10.5;
      const double axis = std::exp(-v * v / 0.5) + std::exp(-u * u / 0.5);
      const double value = empty ? NAN : analysis::convection_wave_stress(r, h, force, s.c_prime, s.omega) * axis;
      m.mean.value.push_back(value);
      m.mean.weight.push_back(empty ? 0.0 : 0.52);
      m.error.push_back(empty ? NAN : 0.05 * std::abs(value));
    }
  return m;
}

// Side view: depth rows 0 .. 11 (first_v = 0), response along two rays at +-c' from the axis.
inline MeanMap synthetic_side(double force, SyntheticShape s, double pixel = 0.5) {
  MeanMap m;
  const std::ptrdiff_t K = 22;
  m.mean.nu = 2 * K + 1;
  m.mean.nv = K + 1;
  m.mean.pixel = pixel;
  m.mean.first_u = -K;
  m.mean.first_v = 0;
  for (std::ptrdiff_t j = 0; j <= K; ++j)
    for (std::ptrdiff_t i = -K; i <= K; ++i) {
      const double u = i * pixel, h = std::max(j * pixel, 0.5);
      const double value = analysis::convection_wave_stress(u, h, force, s.c_prime, s.omega);
      m.mean.value.push_back(value);
      m.mean.weight.push_back(0.52);
      m.error.push_back(0.05 * value);
    }
  return m;
}

inline CutFeatures synthetic_features(double h, SyntheticShape s) {
  CutFeatures f;
  const double fwhm = 2.0 * std::sqrt(2.0 * std::log(2.0)) * s.omega * h;
  if (s.c_prime * h > 1.5 * s.omega * h) {
    f.shape = "double";
    f.peak_x = {-s.c_prime * h, s.c_prime * h};
    f.peak_height = {1.0, 1.0};
    f.peak_fwhm = {fwhm, fwhm};
    f.width = fwhm;
    f.delta_r_peak = 2.0 * s.c_prime * h;
  } else {
    f.shape = "single";
    f.peak_x = {0.0};
    f.peak_height = {1.0};
    f.peak_fwhm = {fwhm};
    f.width = fwhm;
  }
  return f;
}

inline const std::vector<double>& synthetic_depths() {
  static const std::vector<double> depths{2 * std::numbers::sqrt2, 3 * std::numbers::sqrt2,
                                          5 * std::numbers::sqrt2};
  return depths;
}

inline ResponseSummary synthetic_response(const std::string& method, double delta_d, SyntheticShape s,
                                          bool fits) {
  ResponseSummary r;
  r.method = method;
  r.delta_d = delta_d;
  r.force = delta_d / 2;
  r.realisations = 2;
  r.contacts_broken = 0;
  r.contacts_made = 3;
  r.solver_seconds = 1.25;
  r.solver_iterations = 412.5;
  std::vector<analysis::DepthProfile> fit_data;
  analysis::Profile widths, separations;
  for (double h : synthetic_depths()) {
    DepthSummary d;
    d.depth = h;
    d.map = synthetic_map(h, r.force, s);
    d.cut = synthetic_cut(h, s, true);
    d.radial = synthetic_cut(h, s, false);  // no error bars: an edge case for the file
    d.features = synthetic_features(h, s);
    analysis::Profile unscaled = d.cut;
    for (std::size_t i = 0; i < unscaled.x.size(); ++i) {
      unscaled.value[i] *= r.force / (h * h);
      unscaled.error[i] *= r.force / (h * h);
    }
    if (fits) d.cw = analysis::fit_convection_wave(unscaled, h, r.force);
    fit_data.push_back({h, unscaled});
    d.background = {1e-8 * h, 2e-10, 2};
    d.realisation_shapes = {d.features.shape, "one-sided"};
    d.shape_sensitivity = {{"dip_fraction=0.2", d.features.shape}, {"axis_fraction=0.35", ""}};
    d.double_peaked = d.features.shape == "double" ? 1 : 0;
    d.cw_well_determined = fits && d.features.shape == "double";
    d.cw_peak_x = s.c_prime * h;
    d.measured_peak_x = s.c_prime * h;
    d.boussinesq = {0.12 + 0.01 * h, 0.01, 0.3};
    d.dilatation = {-0.8, 0.05, 0.41};
    d.intervals = {{"W", {0.9, 1.1, 1.0}}, {"x_plus", {NAN, NAN, 0.3}}};
    if (d.features.shape == "double") {
      widths.x.push_back(h);
      widths.value.push_back(d.features.width);
      separations.x.push_back(h);
      separations.value.push_back(d.features.delta_r_peak);
    }
    r.depths.push_back(d);
  }
  r.side = synthetic_side(r.force, s);
  r.realisations_nonlinear = 1;
  r.linear_difference = 3e-4;
  r.sum_rule = {PlaneSumRule{{1e-5, 2e-5, 3e-5}, {1.1e-5, 2.1e-5, 3.1e-5}, 2e-7},
                PlaneSumRule{{4e-6, 5e-6, 6e-6}, {4e-6, 5e-6, 6e-6}, 0.0}};
  r.intervals = {{"c_prime", {0.7, 0.9, 1.0}}, {"omega", {0.2, 0.3, 0.98}}};
  for (const char* baseline : {"global", "none"}) {
    FeatureSet fs;
    fs.width = 0.75;
    fs.baseline = baseline;
    for (const DepthSummary& d : r.depths) fs.depths.push_back(d.features);
    fs.depths.back().note = "a note";
    r.sensitivity.push_back(fs);
  }
  if (fits) {
    r.cw_global = analysis::fit_convection_wave_global(fit_data, r.force);
    r.cw_global_well_determined = true;
    r.cw_global_previous = analysis::fit_convection_wave_global(
        fit_data, r.force, {.amplitude = analysis::CwAmplitude::per_depth, .scale = analysis::CwScale::per_depth});
    r.sensitivity[0].cw_global = r.cw_global_previous;
    if (widths.x.size() >= 3) {
      r.width_line = analysis::fit_line(widths);
      r.separation_line = analysis::fit_line(separations);
      r.width_power = analysis::fit_power_law(widths);
      r.separation_power = analysis::fit_power_law(separations);
    }
  }
  return r;
}

inline ConfigSummary synthetic_config(const std::string& name, std::size_t removed, SyntheticShape s,
                                      const std::vector<double>& deltas) {
  ConfigSummary c;
  c.name = name;
  c.removed = removed;
  c.realisations_ok = 2;
  c.realisations_failed = 1;
  c.z = {12.0 - removed / 1000.0, 0.01, 2};
  c.z_nr = {12.0 - removed / 1200.0, 0.02, 2};
  c.f_av = {1e-3 * (1 + removed / 1000.0), 1e-5, 2};
  c.rattlers = {static_cast<double>(removed) / 100.0, 1.5, 2};
  c.relax_seconds = {3.5, NAN, 1};
  c.packing_files = {"packings/" + name + "_0.h5", "packings/" + name + "_1.h5"};
  c.response_files = {"responses/" + name + "_0.h5", "responses/" + name + "_1.h5"};
  for (double dd : deltas) c.responses.push_back(synthetic_response("linear", dd, s, true));
  return c;
}

// Three configurations: C2 and C6 double-peaked at all three depths, C12 single-peaked.
inline EnsembleResults synthetic_results() {
  EnsembleResults r;
  r.workflow_name = "synthetic";
  r.workflow_text = "name = \"synthetic\"\n[packing]\ncells = 16\n";
  r.cells = 16;
  r.phi = 0.742;
  r.k = 1.0;
  r.analysis.settings.seed = 12;
  r.analysis.settings.bootstrap = 200;
  r.analysis.profile_width = 0.75;
  r.analysis.coarse_graining = {0.5, 0.75, 1.0};
  r.configs.push_back(synthetic_config("C2", 1000, {1.0, 0.2}, {1e-4, 1e-3}));
  r.configs.push_back(synthetic_config("C6", 3000, {0.8, 0.25}, {1e-3}));
  r.configs.push_back(synthetic_config("C12", 6000, {0.0, 0.6}, {1e-3}));
  std::vector<analysis::ConfigContacts> contacts;
  for (const ConfigSummary& c : r.configs)
    contacts.push_back({c.name, {{c.z.mean, c.z_nr.mean, c.f_av.mean}, {c.z.mean + 0.02, c.z_nr.mean, c.f_av.mean}}});
  r.table = analysis::coordination_table(contacts);
  r.stage_seconds = {{"relax", 12.5}, {"respond", 30.25}, {"analyse", 0.5}};
  r.failures = {"relax (C2, realisation 2, seed 3): FIRE did not converge"};
  return r;
}

}  // namespace gp::test
