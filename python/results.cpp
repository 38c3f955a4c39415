// greenpack.read_results: a results.h5 read by the C++ reader (io::read_results_file, the one
// `greenpack render` uses: every check, older formats, a moved folder's paths) and given as
// nested dicts of NumPy arrays, numbers and str under the file's names (docs/FORMAT.md,
// "Results file"), with the index of its groups, so a notebook never opens the file layout.
#include "bindings.hpp"
#include "dicts.hpp"
#include "io/results_file.hpp"

namespace gp::python {
namespace {

py::dict feature_set_dict(const FeatureSet& fs) {
  py::list depths;
  py::dict d = record({{"width", py::cast(fs.width)}, {"baseline", py::cast(fs.baseline)},
                       {"depths", py::cast(fs.depths.size())}});
  for (std::size_t k = 0; k < fs.depths.size(); ++k) d[py::str("depth_" + std::to_string(k))] = features_dict(fs.depths[k]);
  add_optional(d, "cw_global", fs.cw_global, cw_dict);
  add_optional(d, "width_power", fs.width_power, power_dict);
  add_optional(d, "separation_power", fs.separation_power, power_dict);
  return d;
}

py::dict depth_dict(const DepthSummary& s) {
  std::vector<std::string> variants, variant_shapes;
  for (const auto& [name, shape] : s.shape_sensitivity) {
    variants.push_back(name);
    variant_shapes.push_back(shape);
  }
  py::dict d = record({{"depth", py::cast(s.depth)},
                       {"double_peaked", py::cast(s.double_peaked)},
                       {"realisation_shapes", py::cast(s.realisation_shapes)},
                       {"shape_variants", py::cast(variants)},
                       {"shape_variant_shapes", py::cast(variant_shapes)},
                       {"cw_well_determined", py::cast(s.cw_well_determined)},
                       {"cw_peak_x", py::cast(s.cw_peak_x)},
                       {"measured_peak_x", py::cast(s.measured_peak_x)},
                       {"cw_peaks_missed", py::cast(s.cw_peaks_missed)},
                       {"boussinesq", amplitude_dict(s.boussinesq)},
                       {"dilatation", amplitude_dict(s.dilatation)},
                       {"intervals", intervals_dict(s.intervals)},
                       {"map", map_dict(s.map.mean, &s.map.error)},
                       {"cut", profile_dict(s.cut)},
                       {"radial", profile_dict(s.radial)},
                       {"features", features_dict(s.features)}});
  add_estimate(d, "background", s.background);
  add_optional(d, "cw", s.cw, cw_dict);
  return d;
}

py::dict response_dict(const ResponseSummary& r) {
  py::dict d = record({{"method", py::cast(r.method)},
                       {"delta_d", py::cast(r.delta_d)},
                       {"F", py::cast(r.force)},
                       {"realisations", py::cast(r.realisations)},
                       {"realisations_nonlinear", py::cast(r.realisations_nonlinear)},
                       {"nonlinear_regime", py::cast(r.nonlinear_regime)},
                       {"linear_difference", py::cast(r.linear_difference)},
                       {"sum_rule", sum_rules_dict(r.sum_rule)},
                       {"cw_global_well_determined", py::cast(r.cw_global_well_determined)},
                       {"intervals", intervals_dict(r.intervals)},
                       {"sensitivity", py::cast(r.sensitivity.size())},
                       {"contacts_broken", py::cast(r.contacts_broken)},
                       {"contacts_made", py::cast(r.contacts_made)},
                       {"solver_seconds", py::cast(r.solver_seconds)},
                       {"solver_iterations", py::cast(r.solver_iterations)},
                       {"depths", py::cast(r.depths.size())},
                       {"side", map_dict(r.side.mean, &r.side.error)}});
  for (std::size_t i = 0; i < r.sensitivity.size(); ++i)
    d[py::str("sensitivity_" + std::to_string(i))] = feature_set_dict(r.sensitivity[i]);
  for (std::size_t k = 0; k < r.depths.size(); ++k) d[py::str("depth_" + std::to_string(k))] = depth_dict(r.depths[k]);
  add_optional(d, "cw_global_previous", r.cw_global_previous, cw_dict);
  add_optional(d, "cw_global", r.cw_global, cw_dict);
  add_optional(d, "width_power", r.width_power, power_dict);
  add_optional(d, "separation_power", r.separation_power, power_dict);
  add_optional(d, "width_line", r.width_line, line_dict);
  add_optional(d, "separation_line", r.separation_line, line_dict);
  return d;
}

py::dict config_dict(std::size_t index, const ConfigSummary& c) {
  py::dict d = record({{"index", py::cast(index)},
                       {"removed", py::cast(c.removed)},
                       {"realisations_ok", py::cast(c.realisations_ok)},
                       {"realisations_failed", py::cast(c.realisations_failed)},
                       {"packing_files", py::cast(c.packing_files)},
                       {"response_files", py::cast(c.response_files)},
                       {"seeds", py::cast(c.seeds)},
                       {"responses", py::cast(c.responses.size())}});
  add_estimate(d, "z", c.z);
  add_estimate(d, "z_nr", c.z_nr);
  add_estimate(d, "f_av", c.f_av);
  add_estimate(d, "rattlers", c.rattlers);
  add_estimate(d, "relax_seconds", c.relax_seconds);
  for (std::size_t i = 0; i < c.responses.size(); ++i)
    d[py::str("response_" + std::to_string(i))] = response_dict(c.responses[i]);
  return d;
}

py::dict table_dict(const std::vector<analysis::CoordinationRow>& rows) {
  std::vector<std::string> config;
  std::vector<std::size_t> n;
  std::vector<double> paper;
  for (const auto& row : rows) {
    config.push_back(row.config);
    n.push_back(row.n);
    paper.push_back(row.paper_z);
  }
  py::dict d = record({{"rows", py::cast(rows.size())}, {"config", py::cast(config)}, {"n", py::cast(n)},
                       {"paper_z", copy_of(paper)}});
  auto column = [&](const char* name, analysis::Estimate analysis::CoordinationRow::*member) {
    std::vector<double> mean, error;
    std::vector<std::size_t> count;
    for (const auto& row : rows) {
      mean.push_back((row.*member).mean);
      error.push_back((row.*member).error);
      count.push_back((row.*member).n);
    }
    d[name] = copy_of(mean);
    d[py::str(std::string(name) + "_error")] = copy_of(error);
    d[py::str(std::string(name) + "_n")] = py::cast(count);
  };
  column("z", &analysis::CoordinationRow::z);
  column("z_nr", &analysis::CoordinationRow::z_nr);
  column("f_av", &analysis::CoordinationRow::f_av);
  return d;
}

// The labels of the groups: one dict per depth of every response, and one per realisation.
py::list index_list(const EnsembleResults& r) {
  py::list out;
  for (const io::ResultsIndexRow& row : io::results_index(r))
    out.append(record({{"config", py::cast(row.config)},
                       {"method", py::cast(row.method)},
                       {"delta_d", py::cast(row.delta_d)},
                       {"depth", py::cast(row.depth)},
                       {"response", py::cast(row.response)},
                       {"depth_index", py::cast(row.depth_index)},
                       {"group", py::cast(row.group)}}));
  return out;
}

py::list realisations_list(const EnsembleResults& r) {
  py::list out;
  for (const io::RealisationRow& row : io::realisation_index(r))
    out.append(record({{"config", py::cast(row.config)},
                       {"seed", row.seed ? py::object(py::int_(*row.seed)) : py::object(py::none())},
                       {"packing_file", py::cast(row.packing_file)},
                       {"response_file", py::cast(row.response_file)}}));
  return out;
}

py::dict read_results(const std::string& path) {
  const EnsembleResults r = io::read_results_file(path);
  py::dict configs = record({{"count", py::cast(r.configs.size())}});
  for (std::size_t i = 0; i < r.configs.size(); ++i) configs[py::str(r.configs[i].name)] = config_dict(i, r.configs[i]);
  py::dict stage_seconds;
  for (const auto& [stage, seconds] : r.stage_seconds) stage_seconds[py::str(stage)] = seconds;
  const AnalysisRecord& a = r.analysis;
  return record({{"workflow_name", py::cast(r.workflow_name)},
                 {"workflow_text", py::cast(r.workflow_text)},
                 {"cells", py::cast(r.cells)},
                 {"phi", py::cast(r.phi)},
                 {"k", py::cast(r.k)},
                 {"analysis", record({{"baseline", py::cast(std::string(to_string(a.settings.baseline)))},
                                      {"include_nonlinear", py::cast(a.settings.include_nonlinear)},
                                      {"bootstrap", py::cast(a.settings.bootstrap)},
                                      {"seed", py::cast(a.settings.seed)},
                                      {"profile_width", py::cast(a.profile_width)},
                                      {"coarse_graining", copy_of(a.coarse_graining)},
                                      {"axis_fraction", py::cast(a.peaks.axis_fraction)},
                                      {"comparable_fraction", py::cast(a.peaks.comparable_fraction)},
                                      {"dip_fraction", py::cast(a.peaks.dip_fraction)}})},
                 {"configs", configs},
                 {"table", table_dict(r.table)},
                 {"index", index_list(r)},
                 {"realisations", realisations_list(r)},
                 {"stage_seconds", stage_seconds},
                 {"failures", py::cast(r.failures)},
                 {"cache_dir", py::cast(r.cache_dir)}});
}

}  // namespace

void bind_results(py::module_& m) {
  m.def("read_results", &read_results, py::arg("path"),
        "A results.h5, read and checked as `greenpack render` reads it, as nested dicts under the file's\n"
        "names (docs/FORMAT.md, 'Results file'): numbers, str, NumPy arrays, lists of str;\n"
        "configs['C2']['response_0']['depth_0']['cut']['value'], ... 'index' lists one dict per depth\n"
        "of every response (config, method, delta_d, depth, response, depth_index, group: the path\n"
        "below /results), 'realisations' one per realisation (config, seed, packing_file,\n"
        "response_file; paths relative to the results folder, or in cache_dir for a moved folder).");
}

}  // namespace gp::python
