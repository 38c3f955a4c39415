#include "io/results_file.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <set>

#include "greenpack/version.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/serialisers.hpp"

namespace gp::io {
namespace {

using i64 = std::int64_t;

[[noreturn]] void fail(const H5::Group& g, const std::string& what) { throw FileError(where(g) + ": " + what); }

// Numbered groups PREFIX0 .. PREFIX<n-1> of g with their count attribute `count`: the depths,
// responses and sensitivity sets, written and read by one loop each.
template <class T, class Write>
void write_numbered(H5::Group& g, const std::string& count, const std::string& prefix, const std::vector<T>& items,
                    Write write) {
  set_count(g, count, items.size());
  for (std::size_t i = 0; i < items.size(); ++i) write(g, prefix + std::to_string(i), items[i]);
}

template <class Read>
auto read_numbered(const H5::Group& g, const std::string& count, const std::string& prefix, Read read) {
  std::vector<decltype(read(g, prefix))> out;
  const std::size_t n = get_count(g, count);
  for (std::size_t i = 0; i < n; ++i) out.push_back(read(g, prefix + std::to_string(i)));
  return out;
}

// ---- structs ---------------------------------------------------------------------------

void write_estimate(H5::Group& g, const std::string& name, const analysis::Estimate& e, const std::string& unit) {
  set_attr(g, name, e.mean, unit);
  set_attr(g, name + "_error", e.error, unit);
  set_count(g, name + "_n", e.n);
}

analysis::Estimate read_estimate(const H5::Group& g, const std::string& name) {
  analysis::Estimate e;
  e.mean = get_double(g, name);
  e.error = get_double(g, name + "_error");
  e.n = get_count(g, name + "_n");
  return e;
}

void write_features(H5::Group& parent, const CutFeatures& f, const std::string& name = "features") {
  H5::Group g = parent.createGroup(name);
  set_attr(g, "shape", f.shape);
  set_attr(g, "note", f.note);
  set_attr(g, "width", f.width, "d");
  set_attr(g, "delta_r_peak", f.delta_r_peak, "d");
  set_attr(g, "dip_x", f.dip_x, "d");
  set_attr(g, "dip_height", f.dip_height, "1");
  set_attr(g, "baseline", f.baseline, dimensionless);  // rescaled
  set_attr(g, "axis_distance", f.axis_distance, "d");
  write_vector(g, "peak_x", f.peak_x, "d");
  write_vector(g, "peak_height", f.peak_height, "1");
  write_vector(g, "peak_fwhm", f.peak_fwhm, "d");
}

CutFeatures read_features(const H5::Group& parent, const std::string& name = "features") {
  const H5::Group g = child(parent, name);
  CutFeatures f;
  f.shape = get_string(g, "shape");
  f.note = get_string(g, "note");
  f.width = get_double(g, "width");
  f.delta_r_peak = get_double(g, "delta_r_peak");
  f.dip_x = get_double(g, "dip_x");
  f.dip_height = get_double(g, "dip_height");
  f.baseline = get_double(g, "baseline");
  f.axis_distance = get_double(g, "axis_distance");
  f.peak_x = read_vector(g, "peak_x");
  f.peak_height = read_vector(g, "peak_height");
  f.peak_fwhm = read_vector(g, "peak_fwhm");
  if (f.peak_height.size() != f.peak_x.size() || f.peak_fwhm.size() != f.peak_x.size())
    fail(g, "peak_x, peak_height and peak_fwhm differ in length");
  return f;
}

// Optional fits: a group that is present exactly when the optional holds a value.
void write_cw(H5::Group& parent, const std::string& name, const std::optional<analysis::CwFit>& fit) {
  if (!fit) return;
  H5::Group g = parent.createGroup(name);
  set_attr(g, "c_prime", fit->c_prime, "1");
  set_attr(g, "omega", fit->omega, "1");
  set_attr(g, "amplitude", fit->amplitude, dimensionless);
  set_attr(g, "c_prime_error", fit->c_prime_error, "1");
  set_attr(g, "omega_error", fit->omega_error, "1");
  set_attr(g, "amplitude_error", fit->amplitude_error, dimensionless);
  set_attr(g, "residual_norm", fit->residual_norm, "1");
  set_count(g, "samples", fit->samples);
  set_count(g, "iterations", fit->iterations);
  set_count(g, "evaluations", fit->evaluations);
  set_attr(g, "converged", static_cast<i64>(fit->converged ? 1 : 0), "1");
  set_attr(g, "status", fit->status);
  write_vector(g, "depth_amplitudes", fit->depth_amplitudes, "1");
  write_vector(g, "depth_amplitude_errors", fit->depth_amplitude_errors, "1");
}

std::optional<analysis::CwFit> read_cw(const H5::Group& parent, const std::string& name) {
  if (!parent.nameExists(name)) return std::nullopt;
  const H5::Group g = child(parent, name);
  analysis::CwFit f;
  f.c_prime = get_double(g, "c_prime");
  f.omega = get_double(g, "omega");
  f.amplitude = get_double(g, "amplitude");
  f.c_prime_error = get_double(g, "c_prime_error");
  f.omega_error = get_double(g, "omega_error");
  f.amplitude_error = get_double(g, "amplitude_error");
  f.residual_norm = get_double(g, "residual_norm");
  f.samples = get_count(g, "samples");
  f.iterations = get_count(g, "iterations");
  f.evaluations = get_count(g, "evaluations");
  f.converged = get_int(g, "converged") != 0;
  f.status = get_string(g, "status");
  f.depth_amplitudes = read_vector(g, "depth_amplitudes");
  f.depth_amplitude_errors = read_vector(g, "depth_amplitude_errors");
  if (f.depth_amplitude_errors.size() != f.depth_amplitudes.size())
    fail(g, "depth_amplitudes and depth_amplitude_errors differ in length");
  return f;
}

void write_power(H5::Group& parent, const std::string& name, const std::optional<analysis::PowerLawFit>& fit) {
  if (!fit) return;
  H5::Group g = parent.createGroup(name);
  set_attr(g, "prefactor", fit->prefactor, "d^(1-p)");
  set_attr(g, "exponent", fit->exponent, "1");
  set_attr(g, "prefactor_error", fit->prefactor_error, "d^(1-p)");
  set_attr(g, "exponent_error", fit->exponent_error, "1");
  set_attr(g, "residual_norm", fit->residual_norm, "1");
  set_count(g, "dof", fit->dof);
}

std::optional<analysis::PowerLawFit> read_power(const H5::Group& parent, const std::string& name) {
  if (!parent.nameExists(name)) return std::nullopt;
  const H5::Group g = child(parent, name);
  analysis::PowerLawFit f;
  f.prefactor = get_double(g, "prefactor");
  f.exponent = get_double(g, "exponent");
  f.prefactor_error = get_double(g, "prefactor_error");
  f.exponent_error = get_double(g, "exponent_error");
  f.residual_norm = get_double(g, "residual_norm");
  f.dof = get_count(g, "dof");
  return f;
}

void write_line(H5::Group& parent, const std::string& name, const std::optional<analysis::LineFit>& fit) {
  if (!fit) return;
  H5::Group g = parent.createGroup(name);
  set_attr(g, "intercept", fit->intercept, "d");
  set_attr(g, "slope", fit->slope, "1");
  set_attr(g, "intercept_error", fit->intercept_error, "d");
  set_attr(g, "slope_error", fit->slope_error, "1");
  set_attr(g, "residual_norm", fit->residual_norm, "1");
  set_count(g, "dof", fit->dof);
}

std::optional<analysis::LineFit> read_line(const H5::Group& parent, const std::string& name) {
  if (!parent.nameExists(name)) return std::nullopt;
  const H5::Group g = child(parent, name);
  analysis::LineFit f;
  f.intercept = get_double(g, "intercept");
  f.slope = get_double(g, "slope");
  f.intercept_error = get_double(g, "intercept_error");
  f.slope_error = get_double(g, "slope_error");
  f.residual_norm = get_double(g, "residual_norm");
  f.dof = get_count(g, "dof");
  return f;
}


// `unit`: the amplitude's, "F" (Boussinesq) or "F d" (centre of dilatation).
void write_amplitude(H5::Group& parent, const std::string& name, const analysis::AmplitudeFit& f,
                     const std::string& unit) {
  H5::Group g = parent.createGroup(name);
  set_attr(g, "amplitude", f.amplitude, unit);
  set_attr(g, "amplitude_error", f.amplitude_error, unit);
  set_attr(g, "r_squared", f.r_squared, "1");
}

analysis::AmplitudeFit read_amplitude(const H5::Group& parent, const std::string& name) {
  const H5::Group g = child(parent, name);
  return {get_double(g, "amplitude"), get_double(g, "amplitude_error"), get_double(g, "r_squared")};
}

// The unit of a bootstrap interval by its name (stages/ensemble_stage.cpp: positions and
// widths in d, the background in k/d, exponents and CW parameters dimensionless).
std::string interval_unit(const std::string& name) {
  if (name == "W" || name == "delta_r_peak" || name == "x_minus" || name == "x_plus") return "d";
  return name == "background" ? "k/d" : dimensionless;
}

// Bootstrap intervals as a group "intervals" of datasets: names and units (strings), low, high
// (each in the unit of its entry of units), defined.
void write_intervals(H5::Group& parent, const Intervals& in) {
  H5::Group g = parent.createGroup("intervals");
  std::vector<std::string> names, units;
  std::vector<double> lo, hi, defined;
  for (const auto& [name, i] : in) {
    names.push_back(name);
    units.push_back(interval_unit(name));
    lo.push_back(i.lo);
    hi.push_back(i.hi);
    defined.push_back(i.defined);
  }
  write_strings(g, "names", names);
  write_strings(g, "units", units);
  write_vector(g, "low", lo, "see units");
  write_vector(g, "high", hi, "see units");
  write_vector(g, "defined", defined, "1");
}

Intervals read_intervals(const H5::Group& parent) {
  const H5::Group g = child(parent, "intervals");
  const std::vector<std::string> names = read_strings(g, "names");
  const std::vector<double> lo = read_vector(g, "low"), hi = read_vector(g, "high"), defined = read_vector(g, "defined");
  if (lo.size() != names.size() || hi.size() != names.size() || defined.size() != names.size())
    fail(g, "names, low, high and defined differ in length");
  Intervals out;
  for (std::size_t i = 0; i < names.size(); ++i) out[names[i]] = {lo[i], hi[i], defined[i]};
  return out;
}

// One sum rule per realisation: delta_T and delta_W_over_L (n x 3), max_relative_residual (n).
void write_sum_rules(H5::Group& parent, const std::vector<PlaneSumRule>& rules) {
  H5::Group g = parent.createGroup("sum_rule");
  std::vector<double> t, w, res;
  for (const PlaneSumRule& s : rules) {
    t.insert(t.end(), s.delta_T.begin(), s.delta_T.end());
    w.insert(w.end(), s.delta_W_over_L.begin(), s.delta_W_over_L.end());
    res.push_back(s.max_relative_residual);
  }
  set_count(g, "realisations", rules.size());
  if (rules.empty()) return;
  write_matrix(g, "delta_T", t, rules.size(), 3, "k d");
  write_matrix(g, "delta_W_over_L", w, rules.size(), 3, "k d");
  write_vector(g, "max_relative_residual", res, "1");
}

std::vector<PlaneSumRule> read_sum_rules(const H5::Group& parent) {
  const H5::Group g = child(parent, "sum_rule");
  const std::size_t n = get_count(g, "realisations");
  std::vector<PlaneSumRule> out(n);
  if (n == 0) return out;
  std::size_t rows = 0;
  const std::vector<double> t = read_matrix(g, "delta_T", 3, &rows);
  if (rows != n) fail(g, "delta_T does not hold one row per realisation");
  const std::vector<double> w = read_matrix(g, "delta_W_over_L", 3, &rows);
  if (rows != n) fail(g, "delta_W_over_L does not hold one row per realisation");
  const std::vector<double> res = read_vector(g, "max_relative_residual");
  if (res.size() != n) fail(g, "max_relative_residual does not hold one value per realisation");
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t e = 0; e < 3; ++e) {
      out[i].delta_T[e] = t[3 * i + e];
      out[i].delta_W_over_L[e] = w[3 * i + e];
    }
    out[i].max_relative_residual = res[i];
  }
  return out;
}

void write_feature_set(H5::Group& parent, const std::string& name, const FeatureSet& fs) {
  H5::Group g = parent.createGroup(name);
  set_attr(g, "width", fs.width, "d");
  set_attr(g, "baseline", fs.baseline);
  write_numbered(g, "depths", "depth_", fs.depths,
                 [](H5::Group& p, const std::string& n, const CutFeatures& f) { write_features(p, f, n); });
  write_cw(g, "cw_global", fs.cw_global);
  write_power(g, "width_power", fs.width_power);
  write_power(g, "separation_power", fs.separation_power);
}

FeatureSet read_feature_set(const H5::Group& parent, const std::string& name) {
  const H5::Group g = child(parent, name);
  FeatureSet fs;
  fs.width = get_double(g, "width");
  fs.baseline = get_string(g, "baseline");
  fs.depths = read_numbered(g, "depths", "depth_", [](const H5::Group& p, const std::string& n) { return read_features(p, n); });
  fs.cw_global = read_cw(g, "cw_global");
  fs.width_power = read_power(g, "width_power");
  fs.separation_power = read_power(g, "separation_power");
  return fs;
}

void write_analysis_record(H5::Group& parent, const AnalysisRecord& a) {
  H5::Group g = parent.createGroup("analysis");
  set_attr(g, "baseline", to_string(a.settings.baseline));
  set_flag(g, "include_nonlinear", a.settings.include_nonlinear);
  set_count(g, "bootstrap", a.settings.bootstrap);
  set_attr(g, "seed", static_cast<i64>(a.settings.seed), "1");
  set_attr(g, "profile_width", a.profile_width, "d");
  write_vector(g, "coarse_graining", a.coarse_graining, "d");
  set_attr(g, "axis_fraction", a.peaks.axis_fraction, "1");
  set_attr(g, "comparable_fraction", a.peaks.comparable_fraction, "1");
  set_attr(g, "dip_fraction", a.peaks.dip_fraction, "1");
}

AnalysisRecord read_analysis_record(const H5::Group& parent) {
  const H5::Group g = child(parent, "analysis");
  AnalysisRecord a;
  const std::string baseline = get_string(g, "baseline");
  const auto b = parse_baseline(baseline);
  if (!b) fail(g, "baseline '" + baseline + "' is neither 'global' nor 'none'");
  a.settings.baseline = *b;
  a.settings.include_nonlinear = get_flag(g, "include_nonlinear");
  a.settings.bootstrap = get_count(g, "bootstrap");
  a.settings.seed = static_cast<std::uint64_t>(get_int(g, "seed"));
  a.profile_width = get_double(g, "profile_width");
  a.coarse_graining = read_vector(g, "coarse_graining");
  a.peaks.axis_fraction = get_double(g, "axis_fraction");
  a.peaks.comparable_fraction = get_double(g, "comparable_fraction");
  a.peaks.dip_fraction = get_double(g, "dip_fraction");
  return a;
}

void write_depth(H5::Group& parent, const std::string& name, const DepthSummary& d) {
  H5::Group g = parent.createGroup(name);
  set_attr(g, "depth", d.depth, "d");
  write_estimate(g, "background", d.background, "k/d");
  set_count(g, "double_peaked", d.double_peaked);
  write_strings(g, "realisation_shapes", d.realisation_shapes);
  std::vector<std::string> variant_names, variant_shapes;
  for (const auto& [name, shape] : d.shape_sensitivity) {
    variant_names.push_back(name);
    variant_shapes.push_back(shape);
  }
  write_strings(g, "shape_variants", variant_names);
  write_strings(g, "shape_variant_shapes", variant_shapes);
  set_flag(g, "cw_well_determined", d.cw_well_determined);
  set_attr(g, "cw_peak_x", d.cw_peak_x, "d");
  set_attr(g, "measured_peak_x", d.measured_peak_x, "d");
  set_flag(g, "cw_peaks_missed", d.cw_peaks_missed);
  write_amplitude(g, "boussinesq", d.boussinesq, "F");
  write_amplitude(g, "dilatation", d.dilatation, "F d");
  write_intervals(g, d.intervals);
  write_map(g, "map", d.map.mean, &d.map.error);
  write_profile(g, "cut", d.cut);
  write_profile(g, "radial", d.radial);
  write_features(g, d.features);
  write_cw(g, "cw", d.cw);
}

DepthSummary read_depth(const H5::Group& parent, const std::string& name) {
  const H5::Group g = child(parent, name);
  DepthSummary d;
  d.depth = get_double(g, "depth");
  d.background = read_estimate(g, "background");
  d.double_peaked = get_count(g, "double_peaked");
  d.realisation_shapes = read_strings(g, "realisation_shapes");
  const std::vector<std::string> variant_names = read_strings(g, "shape_variants");
  const std::vector<std::string> variant_shapes = read_strings(g, "shape_variant_shapes");
  if (variant_names.size() != variant_shapes.size()) fail(g, "shape_variants and shape_variant_shapes differ in length");
  for (std::size_t i = 0; i < variant_names.size(); ++i) d.shape_sensitivity[variant_names[i]] = variant_shapes[i];
  d.cw_well_determined = get_flag(g, "cw_well_determined");
  d.cw_peak_x = get_double(g, "cw_peak_x");
  d.measured_peak_x = get_double(g, "measured_peak_x");
  d.cw_peaks_missed = get_flag(g, "cw_peaks_missed");
  d.boussinesq = read_amplitude(g, "boussinesq");
  d.dilatation = read_amplitude(g, "dilatation");
  d.intervals = read_intervals(g);
  d.map.mean = read_map(g, "map", &d.map.error);
  d.cut = read_mean_profile(g, "cut");
  d.radial = read_mean_profile(g, "radial");
  d.features = read_features(g);
  d.cw = read_cw(g, "cw");
  return d;
}

void write_response(H5::Group& parent, const std::string& name, const ResponseSummary& r) {
  H5::Group g = parent.createGroup(name);
  set_attr(g, "method", r.method);
  set_attr(g, "delta_d", r.delta_d, "d");
  set_attr(g, "F", r.force, "k d");
  set_count(g, "realisations", r.realisations);
  set_count(g, "realisations_nonlinear", r.realisations_nonlinear);
  set_flag(g, "nonlinear_regime", r.nonlinear_regime);
  set_attr(g, "linear_difference", r.linear_difference, "1");
  write_sum_rules(g, r.sum_rule);
  set_flag(g, "cw_global_well_determined", r.cw_global_well_determined);
  write_cw(g, "cw_global_previous", r.cw_global_previous);
  write_intervals(g, r.intervals);
  write_numbered(g, "sensitivity", "sensitivity_", r.sensitivity, write_feature_set);
  set_count(g, "contacts_broken", r.contacts_broken);
  set_count(g, "contacts_made", r.contacts_made);
  set_attr(g, "solver_seconds", r.solver_seconds, "s");
  set_attr(g, "solver_iterations", r.solver_iterations, "1");
  write_numbered(g, "depths", "depth_", r.depths, write_depth);
  write_map(g, "side", r.side.mean, &r.side.error);
  write_cw(g, "cw_global", r.cw_global);
  write_power(g, "width_power", r.width_power);
  write_power(g, "separation_power", r.separation_power);
  write_line(g, "width_line", r.width_line);
  write_line(g, "separation_line", r.separation_line);
}

ResponseSummary read_response(const H5::Group& parent, const std::string& name) {
  const H5::Group g = child(parent, name);
  ResponseSummary r;
  r.method = get_string(g, "method");
  r.delta_d = get_double(g, "delta_d");
  r.force = get_double(g, "F");
  r.realisations = get_count(g, "realisations");
  r.realisations_nonlinear = get_count(g, "realisations_nonlinear");
  r.nonlinear_regime = get_flag(g, "nonlinear_regime");
  r.linear_difference = get_double(g, "linear_difference");
  r.sum_rule = read_sum_rules(g);
  r.cw_global_well_determined = get_flag(g, "cw_global_well_determined");
  r.cw_global_previous = read_cw(g, "cw_global_previous");
  r.intervals = read_intervals(g);
  r.sensitivity = read_numbered(g, "sensitivity", "sensitivity_", read_feature_set);
  r.contacts_broken = get_count(g, "contacts_broken");
  r.contacts_made = get_count(g, "contacts_made");
  r.solver_seconds = get_double(g, "solver_seconds");
  r.solver_iterations = get_double(g, "solver_iterations");
  r.depths = read_numbered(g, "depths", "depth_", read_depth);
  r.side.mean = read_map(g, "side", &r.side.error);
  r.cw_global = read_cw(g, "cw_global");
  r.width_power = read_power(g, "width_power");
  r.separation_power = read_power(g, "separation_power");
  r.width_line = read_line(g, "width_line");
  r.separation_line = read_line(g, "separation_line");
  return r;
}

void write_config(H5::Group& parent, std::size_t index, const ConfigSummary& c) {
  H5::Group g = parent.createGroup(c.name);
  set_count(g, "index", index);
  set_count(g, "removed", c.removed);
  set_count(g, "realisations_ok", c.realisations_ok);
  set_count(g, "realisations_failed", c.realisations_failed);
  write_estimate(g, "z", c.z, dimensionless);
  write_estimate(g, "z_nr", c.z_nr, dimensionless);
  write_estimate(g, "f_av", c.f_av, "k d");
  write_estimate(g, "rattlers", c.rattlers, dimensionless);
  write_estimate(g, "relax_seconds", c.relax_seconds, "s");
  write_strings(g, "packing_files", c.packing_files);
  write_strings(g, "response_files", c.response_files);
  if (!c.seeds.empty()) write_ints(g, "seeds", std::vector<i64>(c.seeds.begin(), c.seeds.end()));  // uint64 bits
  write_numbered(g, "responses", "response_", c.responses, write_response);
}

ConfigSummary read_config(const H5::Group& parent, const std::string& name) {
  const H5::Group g = child(parent, name);
  ConfigSummary c;
  c.name = name;
  c.removed = get_count(g, "removed");
  c.realisations_ok = get_count(g, "realisations_ok");
  c.realisations_failed = get_count(g, "realisations_failed");
  c.z = read_estimate(g, "z");
  c.z_nr = read_estimate(g, "z_nr");
  c.f_av = read_estimate(g, "f_av");
  c.rattlers = read_estimate(g, "rattlers");
  c.relax_seconds = read_estimate(g, "relax_seconds");
  c.packing_files = read_strings(g, "packing_files");
  c.response_files = read_strings(g, "response_files");
  if (g.nameExists("seeds")) {  // absent in files written before the index (and with no seeds)
    const std::vector<i64> seeds = read_ints(g, "seeds");
    if (seeds.size() != c.packing_files.size()) fail(g, "seeds and packing_files differ in length");
    c.seeds.assign(seeds.begin(), seeds.end());
  }
  c.responses = read_numbered(g, "responses", "response_", read_response);
  return c;
}

// Table 1 by columns, one row per configuration.
void write_table(H5::Group& parent, const std::vector<analysis::CoordinationRow>& rows) {
  H5::Group g = parent.createGroup("table");
  set_count(g, "rows", rows.size());
  std::vector<std::string> config;
  std::vector<i64> n;
  for (const auto& r : rows) {
    config.push_back(r.config);
    n.push_back(static_cast<i64>(r.n));
  }
  write_strings(g, "config", config);
  write_ints(g, "n", n);
  auto column = [&](const std::string& name, const std::string& unit, auto get) {
    std::vector<double> mean, error;
    std::vector<i64> count;
    for (const auto& r : rows) {
      const analysis::Estimate& e = get(r);
      mean.push_back(e.mean);
      error.push_back(e.error);
      count.push_back(static_cast<i64>(e.n));
    }
    write_vector(g, name, mean, unit);
    write_vector(g, name + "_error", error, unit);
    write_ints(g, name + "_n", count);
  };
  column("z", dimensionless, [](const analysis::CoordinationRow& r) -> const analysis::Estimate& { return r.z; });
  column("z_nr", dimensionless, [](const analysis::CoordinationRow& r) -> const analysis::Estimate& { return r.z_nr; });
  column("f_av", "k d", [](const analysis::CoordinationRow& r) -> const analysis::Estimate& { return r.f_av; });
  std::vector<double> paper;
  for (const auto& r : rows) paper.push_back(r.paper_z);
  write_vector(g, "paper_z", paper, "1");
}

std::vector<analysis::CoordinationRow> read_table(const H5::Group& parent) {
  const H5::Group g = child(parent, "table");
  const std::size_t rows = get_count(g, "rows");
  auto sized = [&](const std::string& name, std::size_t size) {
    if (size != rows)
      fail(g, "dataset '" + name + "' has " + std::to_string(size) + " entries, expected rows = " + std::to_string(rows));
  };
  const std::vector<std::string> config = read_strings(g, "config");
  sized("config", config.size());
  const std::vector<i64> n = read_ints(g, "n");
  sized("n", n.size());
  std::vector<analysis::CoordinationRow> out(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    out[i].config = config[i];
    if (n[i] < 0) fail(g, "dataset 'n' holds a negative count");
    out[i].n = static_cast<std::size_t>(n[i]);
  }
  auto column = [&](const std::string& name, auto set) {
    const std::vector<double> mean = read_vector(g, name);
    const std::vector<double> error = read_vector(g, name + "_error");
    const std::vector<i64> count = read_ints(g, name + "_n");
    sized(name, mean.size());
    sized(name + "_error", error.size());
    sized(name + "_n", count.size());
    for (std::size_t i = 0; i < rows; ++i) {
      if (count[i] < 0) fail(g, "dataset '" + name + "_n' holds a negative count");
      set(out[i], analysis::Estimate{mean[i], error[i], static_cast<std::size_t>(count[i])});
    }
  };
  column("z", [](analysis::CoordinationRow& r, const analysis::Estimate& e) { r.z = e; });
  column("z_nr", [](analysis::CoordinationRow& r, const analysis::Estimate& e) { r.z_nr = e; });
  column("f_av", [](analysis::CoordinationRow& r, const analysis::Estimate& e) { r.f_av = e; });
  const std::vector<double> paper = read_vector(g, "paper_z");
  sized("paper_z", paper.size());
  for (std::size_t i = 0; i < rows; ++i) out[i].paper_z = paper[i];
  return out;
}

// A moved results folder: each realisation file its relative path misses but the cache holds
// under its name (the cache keys name the files) is given by its path in the cache.
void relocate_into_cache(const std::filesystem::path& run_dir, EnsembleResults& r) {
  if (r.cache_dir.empty()) return;
  const std::filesystem::path cache(r.cache_dir);
  auto relocate = [&](std::string& file) {
    std::error_code ec;
    if (std::filesystem::exists(run_dir / file, ec)) return;
    const std::filesystem::path in_cache = cache / std::filesystem::path(file).filename();
    if (std::filesystem::exists(in_cache, ec)) file = in_cache.string();
  };
  for (ConfigSummary& c : r.configs) {
    for (std::string& f : c.packing_files) relocate(f);
    for (std::string& f : c.response_files) relocate(f);
  }
}

void write_index(H5::Group& parent, const EnsembleResults& r) {
  const std::vector<ResultsIndexRow> rows = results_index(r);
  H5::Group g = parent.createGroup("index");
  set_count(g, "rows", rows.size());
  std::vector<std::string> config, method, group;
  std::vector<double> delta_d, depth;
  std::vector<i64> response, depth_index;
  for (const ResultsIndexRow& row : rows) {
    config.push_back(row.config);
    method.push_back(row.method);
    group.push_back(row.group);
    delta_d.push_back(row.delta_d);
    depth.push_back(row.depth);
    response.push_back(static_cast<i64>(row.response));
    depth_index.push_back(static_cast<i64>(row.depth_index));
  }
  write_strings(g, "config", config);
  write_strings(g, "method", method);
  write_vector(g, "delta_d", delta_d, "d");
  write_vector(g, "depth", depth, "d");
  write_ints(g, "response", response);
  write_ints(g, "depth_index", depth_index);
  write_strings(g, "group", group);
}

void write_realisations(H5::Group& parent, const EnsembleResults& r) {
  const std::vector<RealisationRow> rows = realisation_index(r);
  H5::Group g = parent.createGroup("realisations");
  set_count(g, "rows", rows.size());
  std::vector<std::string> config, packing, response;
  std::vector<i64> seed;
  for (const RealisationRow& row : rows) {
    config.push_back(row.config);
    packing.push_back(row.packing_file);
    response.push_back(row.response_file);
    if (row.seed) seed.push_back(static_cast<i64>(*row.seed));
  }
  write_strings(g, "config", config);
  if (seed.size() == rows.size()) write_ints(g, "seed", seed);
  write_strings(g, "packing_file", packing);
  write_strings(g, "response_file", response);
}

// A stored index must say what the groups say (it is derived from them): a file whose index
// was edited or damaged apart from its groups is refused rather than mislabelled.
void check_index(const H5::Group& parent, const EnsembleResults& r) {
  if (parent.nameExists("index")) {
    const H5::Group g = child(parent, "index");
    const std::vector<ResultsIndexRow> want = results_index(r);
    const std::vector<std::string> config = read_strings(g, "config"), method = read_strings(g, "method"),
                                   group = read_strings(g, "group");
    const std::vector<double> delta_d = read_vector(g, "delta_d"), depth = read_vector(g, "depth");
    const std::vector<i64> response = read_ints(g, "response"), depth_index = read_ints(g, "depth_index");
    bool same = get_count(g, "rows") == want.size();
    for (std::size_t k : {config.size(), method.size(), group.size(), delta_d.size(), depth.size(), response.size(),
                          depth_index.size()})
      same = same && k == want.size();
    for (std::size_t i = 0; same && i < want.size(); ++i)
      same = config[i] == want[i].config && method[i] == want[i].method && group[i] == want[i].group &&
             std::bit_cast<std::uint64_t>(delta_d[i]) == std::bit_cast<std::uint64_t>(want[i].delta_d) &&
             std::bit_cast<std::uint64_t>(depth[i]) == std::bit_cast<std::uint64_t>(want[i].depth) &&
             response[i] == static_cast<i64>(want[i].response) &&
             depth_index[i] == static_cast<i64>(want[i].depth_index);
    if (!same) fail(g, "the index disagrees with the configs' groups");
  }
  if (parent.nameExists("realisations")) {
    const H5::Group g = child(parent, "realisations");
    const std::vector<RealisationRow> want = realisation_index(r);
    const std::vector<std::string> config = read_strings(g, "config"), packing = read_strings(g, "packing_file"),
                                   response = read_strings(g, "response_file");
    const std::vector<i64> seed = g.nameExists("seed") ? read_ints(g, "seed") : std::vector<i64>{};
    bool same = get_count(g, "rows") == want.size() && config.size() == want.size() &&
                packing.size() == want.size() && response.size() == want.size();
    for (std::size_t i = 0; same && i < want.size(); ++i)
      same = config[i] == want[i].config && packing[i] == want[i].packing_file &&
             response[i] == want[i].response_file &&
             (seed.empty() ? !want[i].seed : want[i].seed && static_cast<i64>(*want[i].seed) == seed.at(i));
    if (!same) fail(g, "the realisations table disagrees with the configs' groups");
  }
}

void check_config_names(const std::filesystem::path& path, const std::vector<ConfigSummary>& configs) {
  std::set<std::string> seen;
  for (const ConfigSummary& c : configs) {
    if (c.name.empty() || c.name == "." || c.name.find('/') != std::string::npos)
      throw FileError(path.string() + ": configuration name '" + c.name +
                      "' cannot be an HDF5 group name (empty, '.' or containing '/')");
    if (!seen.insert(c.name).second)
      throw FileError(path.string() + ": two configurations are named '" + c.name + "'");
  }
}

}  // namespace

std::vector<ResultsIndexRow> results_index(const EnsembleResults& r) {
  std::vector<ResultsIndexRow> rows;
  for (const ConfigSummary& c : r.configs)
    for (std::size_t i = 0; i < c.responses.size(); ++i)
      for (std::size_t k = 0; k < c.responses[i].depths.size(); ++k)
        rows.push_back({c.name, c.responses[i].method, c.responses[i].delta_d, c.responses[i].depths[k].depth, i, k,
                        "configs/" + c.name + "/response_" + std::to_string(i) + "/depth_" + std::to_string(k)});
  return rows;
}

std::vector<RealisationRow> realisation_index(const EnsembleResults& r) {
  std::vector<RealisationRow> rows;
  for (const ConfigSummary& c : r.configs)
    for (std::size_t k = 0; k < c.packing_files.size(); ++k) {
      RealisationRow row{c.name, std::nullopt, c.packing_files[k], ""};
      if (k < c.seeds.size()) row.seed = c.seeds[k];
      if (k < c.response_files.size()) row.response_file = c.response_files[k];
      rows.push_back(std::move(row));
    }
  return rows;
}

void write_results_file(const std::filesystem::path& path, const EnsembleResults& r) {
  require_replaceable(path);
  write_file_atomically(path, results_file_image(path, r));
}

std::string results_file_image(const std::filesystem::path& path, const EnsembleResults& r) {
  check_config_names(path, r.configs);
  return hdf5_image(path, [&](H5::H5File& file) {
    H5::Group g = file.createGroup("/results");
    set_attr(g, "format", std::string(results_format));
    set_attr(g, "version", std::string(version_string));
    set_attr(g, "workflow_name", r.workflow_name);
    write_text(g, "workflow_text", r.workflow_text);
    set_attr(g, "cells", static_cast<i64>(r.cells), "1");
    set_attr(g, "phi", r.phi, "1");
    set_attr(g, "k", r.k, "force / d");
    write_analysis_record(g, r.analysis);
    H5::Group configs = g.createGroup("configs");
    set_count(configs, "count", r.configs.size());
    for (std::size_t i = 0; i < r.configs.size(); ++i) write_config(configs, i, r.configs[i]);
    write_table(g, r.table);
    write_index(g, r);
    write_realisations(g, r);
    H5::Group stages = g.createGroup("stage_seconds");
    for (const auto& [stage, seconds] : r.stage_seconds) set_attr(stages, stage, seconds, "s");
    write_strings(g, "failures", r.failures);
    set_attr(g, "cache_dir", r.cache_dir);
  });
}

EnsembleResults read_results_file(const std::filesystem::path& path) {
  H5::H5File file = open_for_reading(path);
  try {
    if (!file.nameExists("results") || file.childObjType("results") != H5O_TYPE_GROUP)
      throw FileError(path.string() + ": no /results group (not a greenpack results file)");
    const H5::Group g = file.openGroup("results");
    if (!has_attr(g, "format")) fail(g, "missing attribute 'format' (not a greenpack results file)");
    const std::string format = get_string(g, "format");
    if (format != results_format && format != results_format_without_units)
      fail(g, "format is '" + format + "', expected '" + std::string(results_format) + "'");
    EnsembleResults r;
    r.workflow_name = get_string(g, "workflow_name");
    r.workflow_text = read_text(g, "workflow_text");
    r.cells = static_cast<int>(get_int(g, "cells"));
    r.phi = get_double(g, "phi");
    r.k = get_double(g, "k");
    r.analysis = read_analysis_record(g);

    const H5::Group configs = child(g, "configs");
    const std::size_t count = get_count(configs, "count");
    std::vector<std::pair<std::size_t, std::string>> order;
    for (hsize_t i = 0; i < configs.getNumObjs(); ++i) {
      const std::string name = configs.getObjnameByIdx(i);
      if (configs.childObjType(name) != H5O_TYPE_GROUP) continue;
      order.emplace_back(get_count(child(configs, name), "index"), name);
    }
    std::sort(order.begin(), order.end());
    if (order.size() != count) fail(configs, "holds " + std::to_string(order.size()) + " configuration groups, expected count = " + std::to_string(count));
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (order[i].first != i) fail(configs, "configuration indices are not 0.." + std::to_string(count - 1));
      r.configs.push_back(read_config(configs, order[i].second));
    }

    r.table = read_table(g);
    const H5::Group stages = child(g, "stage_seconds");
    for (int i = 0; i < stages.getNumAttrs(); ++i) {
      const std::string name = stages.openAttribute(static_cast<unsigned>(i)).getName();
      if (name.ends_with("_unit")) continue;  // a unit, not a stage
      r.stage_seconds[name] = get_double(stages, name);
    }
    r.failures = read_strings(g, "failures");
    if (has_attr(g, "cache_dir")) r.cache_dir = get_string(g, "cache_dir");
    check_index(g, r);  // on the paths as stored, before a moved folder's are relocated
    relocate_into_cache(path.parent_path(), r);
    return r;
  } catch (const H5::Exception& e) {
    throw FileError(path.string() + ": cannot read: " + hdf5_error_text(e));
  }
}

}  // namespace gp::io
