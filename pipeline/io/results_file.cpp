#include "io/results_file.hpp"

#include <algorithm>
#include <cstdint>
#include <set>

#include "greenpack/version.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"

namespace gp::io {
namespace {

using i64 = std::int64_t;

[[noreturn]] void fail(const H5::Group& g, const std::string& what) { throw FileError(where(g) + ": " + what); }

// ---- small dataset helpers -------------------------------------------------------------

H5::StrType vl_string_type() {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  return type;
}

void write_vector(H5::Group& g, const std::string& name, const std::vector<double>& v) {
  write_matrix(g, name, v, v.size(), 1);
}

std::vector<double> read_vector(const H5::Group& g, const std::string& name) {
  return read_matrix(g, name, 1, nullptr);
}

void write_ints(H5::Group& g, const std::string& name, const std::vector<i64>& v) {
  const hsize_t dims[1] = {v.size()};
  const H5::DataSpace space(1, dims);
  H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_INT64, space, checked_layout(1, dims, sizeof(i64)));
  if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_INT64);
}

std::vector<i64> read_ints(const H5::Group& g, const std::string& name) {
  try {
    if (!g.nameExists(name)) fail(g, "missing dataset '" + name + "'");
    const H5::DataSet ds = g.openDataSet(name);
    if (ds.getTypeClass() != H5T_INTEGER) fail(g, "dataset '" + name + "' is not an integer dataset");
    const H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 1) fail(g, "dataset '" + name + "' is not one-dimensional");
    std::vector<i64> v(static_cast<std::size_t>(space.getSimpleExtentNpoints()));
    if (!v.empty()) ds.read(v.data(), H5::PredType::NATIVE_INT64);
    return v;
  } catch (const H5::Exception& e) {
    fail(g, "cannot read dataset '" + name + "': " + hdf5_error_text(e));
  }
}

// A 1-D dataset of variable-length UTF-8 strings (h5py reads it as a list of str).
void write_strings(H5::Group& g, const std::string& name, const std::vector<std::string>& v) {
  const hsize_t dims[1] = {v.size()};
  const H5::DataSpace space(1, dims);
  const H5::StrType type = vl_string_type();
  H5::DataSet ds = g.createDataSet(name, type, space);
  std::vector<const char*> ptrs;
  ptrs.reserve(v.size());
  for (const std::string& s : v) ptrs.push_back(s.c_str());
  if (!ptrs.empty()) ds.write(ptrs.data(), type);
}

std::vector<std::string> read_strings(const H5::Group& g, const std::string& name) {
  try {
    if (!g.nameExists(name)) fail(g, "missing dataset '" + name + "'");
    const H5::DataSet ds = g.openDataSet(name);
    if (ds.getTypeClass() != H5T_STRING) fail(g, "dataset '" + name + "' is not a string dataset");
    if (!ds.getStrType().isVariableStr()) fail(g, "dataset '" + name + "' does not hold variable-length strings");
    const H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 1) fail(g, "dataset '" + name + "' is not one-dimensional");
    const std::size_t n = static_cast<std::size_t>(space.getSimpleExtentNpoints());
    std::vector<std::string> out;
    if (n == 0) return out;
    const H5::StrType type = vl_string_type();
    std::vector<char*> ptrs(n, nullptr);
    ds.read(ptrs.data(), type);
    out.reserve(n);
    for (char* p : ptrs) out.emplace_back(p ? p : "");
    H5::DataSet::vlenReclaim(ptrs.data(), type, space);
    return out;
  } catch (const H5::Exception& e) {
    fail(g, "cannot read dataset '" + name + "': " + hdf5_error_text(e));
  }
}

// A scalar variable-length string dataset, for text that may exceed the 64 KiB attribute limit.
void write_text(H5::Group& g, const std::string& name, const std::string& text) {
  const H5::StrType type = vl_string_type();
  g.createDataSet(name, type, H5::DataSpace()).write(text, type);
}

std::string read_text(const H5::Group& g, const std::string& name) {
  try {
    if (!g.nameExists(name)) fail(g, "missing dataset '" + name + "'");
    const H5::DataSet ds = g.openDataSet(name);
    if (ds.getTypeClass() != H5T_STRING) fail(g, "dataset '" + name + "' is not a string");
    if (ds.getSpace().getSimpleExtentNpoints() != 1) fail(g, "dataset '" + name + "' is not a scalar");
    std::string text;
    ds.read(text, ds.getStrType());
    return text;
  } catch (const H5::Exception& e) {
    fail(g, "cannot read dataset '" + name + "': " + hdf5_error_text(e));
  }
}

H5::Group child(const H5::Group& g, const std::string& name) {
  try {
    if (!g.nameExists(name)) fail(g, "missing group '" + name + "'");
    if (g.childObjType(name) != H5O_TYPE_GROUP) fail(g, "'" + name + "' is not a group");
    return g.openGroup(name);
  } catch (const H5::Exception& e) {
    fail(g, "cannot open group '" + name + "': " + hdf5_error_text(e));
  }
}

std::size_t get_count(const H5::Group& g, const std::string& name) {
  const i64 v = get_int(g, name);
  if (v < 0) fail(g, "attribute '" + name + "' = " + std::to_string(v) + " is negative");
  return static_cast<std::size_t>(v);
}

void set_count(H5::Group& g, const std::string& name, std::size_t v) { set_attr(g, name, static_cast<i64>(v)); }

// ---- structs ---------------------------------------------------------------------------

void write_estimate(H5::Group& g, const std::string& name, const analysis::Estimate& e) {
  set_attr(g, name, e.mean);
  set_attr(g, name + "_error", e.error);
  set_count(g, name + "_n", e.n);
}

analysis::Estimate read_estimate(const H5::Group& g, const std::string& name) {
  analysis::Estimate e;
  e.mean = get_double(g, name);
  e.error = get_double(g, name + "_error");
  e.n = get_count(g, name + "_n");
  return e;
}

// A map group: value, weight, error (nv x nu; weight and error omitted when empty).
void write_map(H5::Group& parent, const std::string& name, const StressMap& m, const std::vector<double>* error) {
  H5::Group g = parent.createGroup(name);
  const std::size_t n = m.nu * m.nv;
  auto check = [&](const std::vector<double>& v, const char* what, bool may_be_empty) {
    if (v.size() != n && !(may_be_empty && v.empty()))
      fail(g, std::string("map ") + what + " has " + std::to_string(v.size()) + " values, expected nu * nv = " +
                  std::to_string(n));
  };
  check(m.value, "value", false);
  check(m.weight, "weight", true);
  if (error) check(*error, "error", true);
  set_count(g, "nu", m.nu);
  set_count(g, "nv", m.nv);
  set_attr(g, "pixel", m.pixel);
  set_attr(g, "first_u", static_cast<i64>(m.first_u));
  set_attr(g, "first_v", static_cast<i64>(m.first_v));
  set_attr(g, "u_min", m.u_min());
  set_attr(g, "v_min", m.v_min());
  if (n == 0) return;  // an empty map (e.g. not computed): the attributes say so
  write_matrix(g, "value", m.value, m.nv, m.nu);
  if (!m.weight.empty()) write_matrix(g, "weight", m.weight, m.nv, m.nu);
  if (error && !error->empty()) write_matrix(g, "error", *error, m.nv, m.nu);
}

std::vector<double> read_map_array(const H5::Group& g, const std::string& name, const StressMap& m, bool optional) {
  if (optional && !g.nameExists(name)) return {};
  std::size_t rows = 0;
  std::vector<double> v = read_matrix(g, name, m.nu, &rows);
  if (rows != m.nv)
    fail(g, "dataset '" + name + "' has " + std::to_string(rows) + " rows, expected nv = " + std::to_string(m.nv));
  return v;
}

StressMap read_map(const H5::Group& parent, const std::string& name, std::vector<double>* error) {
  const H5::Group g = child(parent, name);
  StressMap m;
  m.nu = get_count(g, "nu");
  m.nv = get_count(g, "nv");
  m.pixel = get_double(g, "pixel");
  m.first_u = static_cast<std::ptrdiff_t>(get_int(g, "first_u"));
  m.first_v = static_cast<std::ptrdiff_t>(get_int(g, "first_v"));
  if (m.nu * m.nv == 0) return m;  // an empty map stores no datasets
  m.value = read_map_array(g, "value", m, false);
  m.weight = read_map_array(g, "weight", m, true);
  if (error) *error = read_map_array(g, "error", m, true);
  return m;
}


// A profile group: x, value, and error (omitted when the profile has no error estimate).
void write_profile(H5::Group& parent, const std::string& name, const analysis::Profile& p) {
  H5::Group g = parent.createGroup(name);
  if (p.value.size() != p.x.size() || (!p.error.empty() && p.error.size() != p.x.size()))
    fail(g, "profile x, value and error differ in length (" + std::to_string(p.x.size()) + ", " +
                std::to_string(p.value.size()) + ", " + std::to_string(p.error.size()) + ")");
  write_vector(g, "x", p.x);
  write_vector(g, "value", p.value);
  if (!p.error.empty()) write_vector(g, "error", p.error);
}

analysis::Profile read_profile(const H5::Group& parent, const std::string& name) {
  const H5::Group g = child(parent, name);
  analysis::Profile p;
  p.x = read_vector(g, "x");
  p.value = read_vector(g, "value");
  if (g.nameExists("error")) p.error = read_vector(g, "error");
  if (p.value.size() != p.x.size() || (!p.error.empty() && p.error.size() != p.x.size()))
    fail(g, "x, value and error differ in length");
  return p;
}

void write_features(H5::Group& parent, const CutFeatures& f, const std::string& name = "features") {
  H5::Group g = parent.createGroup(name);
  set_attr(g, "shape", f.shape);
  set_attr(g, "note", f.note);
  set_attr(g, "width", f.width);
  set_attr(g, "delta_r_peak", f.delta_r_peak);
  set_attr(g, "dip_x", f.dip_x);
  set_attr(g, "dip_height", f.dip_height);
  set_attr(g, "baseline", f.baseline);
  set_attr(g, "axis_distance", f.axis_distance);
  write_vector(g, "peak_x", f.peak_x);
  write_vector(g, "peak_height", f.peak_height);
  write_vector(g, "peak_fwhm", f.peak_fwhm);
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
  set_attr(g, "c_prime", fit->c_prime);
  set_attr(g, "omega", fit->omega);
  set_attr(g, "amplitude", fit->amplitude);
  set_attr(g, "c_prime_error", fit->c_prime_error);
  set_attr(g, "omega_error", fit->omega_error);
  set_attr(g, "amplitude_error", fit->amplitude_error);
  set_attr(g, "residual_norm", fit->residual_norm);
  set_count(g, "samples", fit->samples);
  set_count(g, "iterations", fit->iterations);
  set_count(g, "evaluations", fit->evaluations);
  set_attr(g, "converged", static_cast<i64>(fit->converged ? 1 : 0));
  set_attr(g, "status", fit->status);
  write_vector(g, "depth_amplitudes", fit->depth_amplitudes);
  write_vector(g, "depth_amplitude_errors", fit->depth_amplitude_errors);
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
  set_attr(g, "prefactor", fit->prefactor);
  set_attr(g, "exponent", fit->exponent);
  set_attr(g, "prefactor_error", fit->prefactor_error);
  set_attr(g, "exponent_error", fit->exponent_error);
  set_attr(g, "residual_norm", fit->residual_norm);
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
  set_attr(g, "intercept", fit->intercept);
  set_attr(g, "slope", fit->slope);
  set_attr(g, "intercept_error", fit->intercept_error);
  set_attr(g, "slope_error", fit->slope_error);
  set_attr(g, "residual_norm", fit->residual_norm);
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

void set_flag(H5::Group& g, const std::string& name, bool v) { set_attr(g, name, static_cast<i64>(v ? 1 : 0)); }
bool get_flag(const H5::Group& g, const std::string& name) { return get_int(g, name) != 0; }

void write_amplitude(H5::Group& parent, const std::string& name, const analysis::AmplitudeFit& f) {
  H5::Group g = parent.createGroup(name);
  set_attr(g, "amplitude", f.amplitude);
  set_attr(g, "amplitude_error", f.amplitude_error);
  set_attr(g, "r_squared", f.r_squared);
}

analysis::AmplitudeFit read_amplitude(const H5::Group& parent, const std::string& name) {
  const H5::Group g = child(parent, name);
  return {get_double(g, "amplitude"), get_double(g, "amplitude_error"), get_double(g, "r_squared")};
}

// Bootstrap intervals as a group "intervals" of datasets: names (strings), low, high, defined.
void write_intervals(H5::Group& parent, const Intervals& in) {
  H5::Group g = parent.createGroup("intervals");
  std::vector<std::string> names;
  std::vector<double> lo, hi, defined;
  for (const auto& [name, i] : in) {
    names.push_back(name);
    lo.push_back(i.lo);
    hi.push_back(i.hi);
    defined.push_back(i.defined);
  }
  write_strings(g, "names", names);
  write_vector(g, "low", lo);
  write_vector(g, "high", hi);
  write_vector(g, "defined", defined);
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
  write_matrix(g, "delta_T", t, rules.size(), 3);
  write_matrix(g, "delta_W_over_L", w, rules.size(), 3);
  write_vector(g, "max_relative_residual", res);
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
  set_attr(g, "width", fs.width);
  set_attr(g, "baseline", fs.baseline);
  set_count(g, "depths", fs.depths.size());
  for (std::size_t k = 0; k < fs.depths.size(); ++k) write_features(g, fs.depths[k], "depth_" + std::to_string(k));
  write_cw(g, "cw_global", fs.cw_global);
  write_power(g, "width_power", fs.width_power);
  write_power(g, "separation_power", fs.separation_power);
}

FeatureSet read_feature_set(const H5::Group& parent, const std::string& name) {
  const H5::Group g = child(parent, name);
  FeatureSet fs;
  fs.width = get_double(g, "width");
  fs.baseline = get_string(g, "baseline");
  const std::size_t n = get_count(g, "depths");
  for (std::size_t k = 0; k < n; ++k) fs.depths.push_back(read_features(g, "depth_" + std::to_string(k)));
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
  set_attr(g, "seed", static_cast<i64>(a.settings.seed));
  set_attr(g, "profile_width", a.profile_width);
  write_vector(g, "coarse_graining", a.coarse_graining);
  set_attr(g, "axis_fraction", a.peaks.axis_fraction);
  set_attr(g, "comparable_fraction", a.peaks.comparable_fraction);
  set_attr(g, "dip_fraction", a.peaks.dip_fraction);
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
  set_attr(g, "depth", d.depth);
  write_estimate(g, "background", d.background);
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
  set_attr(g, "cw_peak_x", d.cw_peak_x);
  set_attr(g, "measured_peak_x", d.measured_peak_x);
  set_flag(g, "cw_peaks_missed", d.cw_peaks_missed);
  write_amplitude(g, "boussinesq", d.boussinesq);
  write_amplitude(g, "dilatation", d.dilatation);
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
  d.cut = read_profile(g, "cut");
  d.radial = read_profile(g, "radial");
  d.features = read_features(g);
  d.cw = read_cw(g, "cw");
  return d;
}

void write_response(H5::Group& parent, const std::string& name, const ResponseSummary& r) {
  H5::Group g = parent.createGroup(name);
  set_attr(g, "method", r.method);
  set_attr(g, "delta_d", r.delta_d);
  set_attr(g, "F", r.force);
  set_count(g, "realisations", r.realisations);
  set_count(g, "realisations_nonlinear", r.realisations_nonlinear);
  set_flag(g, "nonlinear_regime", r.nonlinear_regime);
  set_attr(g, "linear_difference", r.linear_difference);
  write_sum_rules(g, r.sum_rule);
  set_flag(g, "cw_global_well_determined", r.cw_global_well_determined);
  write_cw(g, "cw_global_previous", r.cw_global_previous);
  write_intervals(g, r.intervals);
  set_count(g, "sensitivity", r.sensitivity.size());
  for (std::size_t i = 0; i < r.sensitivity.size(); ++i)
    write_feature_set(g, "sensitivity_" + std::to_string(i), r.sensitivity[i]);
  set_count(g, "contacts_broken", r.contacts_broken);
  set_count(g, "contacts_made", r.contacts_made);
  set_attr(g, "solver_seconds", r.solver_seconds);
  set_attr(g, "solver_iterations", r.solver_iterations);
  set_count(g, "depths", r.depths.size());
  for (std::size_t k = 0; k < r.depths.size(); ++k) write_depth(g, "depth_" + std::to_string(k), r.depths[k]);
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
  const std::size_t sets = get_count(g, "sensitivity");
  for (std::size_t i = 0; i < sets; ++i) r.sensitivity.push_back(read_feature_set(g, "sensitivity_" + std::to_string(i)));
  r.contacts_broken = get_count(g, "contacts_broken");
  r.contacts_made = get_count(g, "contacts_made");
  r.solver_seconds = get_double(g, "solver_seconds");
  r.solver_iterations = get_double(g, "solver_iterations");
  const std::size_t depths = get_count(g, "depths");
  for (std::size_t k = 0; k < depths; ++k) r.depths.push_back(read_depth(g, "depth_" + std::to_string(k)));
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
  write_estimate(g, "z", c.z);
  write_estimate(g, "z_nr", c.z_nr);
  write_estimate(g, "f_av", c.f_av);
  write_estimate(g, "rattlers", c.rattlers);
  write_estimate(g, "relax_seconds", c.relax_seconds);
  write_strings(g, "packing_files", c.packing_files);
  write_strings(g, "response_files", c.response_files);
  set_count(g, "responses", c.responses.size());
  for (std::size_t i = 0; i < c.responses.size(); ++i)
    write_response(g, "response_" + std::to_string(i), c.responses[i]);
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
  const std::size_t n = get_count(g, "responses");
  for (std::size_t i = 0; i < n; ++i) c.responses.push_back(read_response(g, "response_" + std::to_string(i)));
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
  auto column = [&](const std::string& name, auto get) {
    std::vector<double> mean, error;
    std::vector<i64> count;
    for (const auto& r : rows) {
      const analysis::Estimate& e = get(r);
      mean.push_back(e.mean);
      error.push_back(e.error);
      count.push_back(static_cast<i64>(e.n));
    }
    write_vector(g, name, mean);
    write_vector(g, name + "_error", error);
    write_ints(g, name + "_n", count);
  };
  column("z", [](const analysis::CoordinationRow& r) -> const analysis::Estimate& { return r.z; });
  column("z_nr", [](const analysis::CoordinationRow& r) -> const analysis::Estimate& { return r.z_nr; });
  column("f_av", [](const analysis::CoordinationRow& r) -> const analysis::Estimate& { return r.f_av; });
  std::vector<double> paper;
  for (const auto& r : rows) paper.push_back(r.paper_z);
  write_vector(g, "paper_z", paper);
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
    set_attr(g, "cells", static_cast<i64>(r.cells));
    set_attr(g, "phi", r.phi);
    set_attr(g, "k", r.k);
    write_analysis_record(g, r.analysis);
    H5::Group configs = g.createGroup("configs");
    set_count(configs, "count", r.configs.size());
    for (std::size_t i = 0; i < r.configs.size(); ++i) write_config(configs, i, r.configs[i]);
    write_table(g, r.table);
    H5::Group stages = g.createGroup("stage_seconds");
    for (const auto& [stage, seconds] : r.stage_seconds) set_attr(stages, stage, seconds);
    write_strings(g, "failures", r.failures);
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
    if (format != results_format)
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
      r.stage_seconds[name] = get_double(stages, name);
    }
    r.failures = read_strings(g, "failures");
    return r;
  } catch (const H5::Exception& e) {
    throw FileError(path.string() + ": cannot read: " + hdf5_error_text(e));
  }
}

}  // namespace gp::io
