#include "stages/ensemble_stage.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/boussinesq.hpp"
#include "analysis/dilatation_centre.hpp"
#include "stages/fit_stage.hpp"

namespace gp {
namespace {

// Pixel- or point-wise mean and standard error over realisations, NaN-aware: a point enters
// where every realisation has a value (the grids are the same: one box per configuration).
struct PointwiseMean {
  std::vector<double> mean, error;
};

PointwiseMean pointwise_mean(const std::vector<const std::vector<double>*>& samples) {
  PointwiseMean out;
  const std::size_t size = samples.front()->size();
  out.mean.assign(size, NAN);
  out.error.assign(size, NAN);
  std::vector<double> column(samples.size());
  for (std::size_t i = 0; i < size; ++i) {
    bool all = true;
    for (std::size_t r = 0; r < samples.size(); ++r) {
      if (samples[r]->size() != size) throw std::logic_error("ensemble: realisations have different grids");
      column[r] = (*samples[r])[i];
      all = all && std::isfinite(column[r]);
    }
    if (!all) continue;
    const analysis::Estimate e = analysis::ensemble_mean(column);  // error NaN for one realisation
    out.mean[i] = e.mean;
    out.error[i] = e.error;
  }
  return out;
}

MeanMap mean_map(const std::vector<const StressMap*>& maps) {
  MeanMap out;
  out.mean = *maps.front();
  std::vector<const std::vector<double>*> values, weights;
  for (const StressMap* m : maps) {
    values.push_back(&m->value);
    weights.push_back(&m->weight);
  }
  const PointwiseMean v = pointwise_mean(values);
  out.mean.value = v.mean;
  out.mean.weight = pointwise_mean(weights).mean;
  out.error = v.error;
  return out;
}

// Mean profile on the points every realisation samples; error only with >= 2 realisations.
analysis::Profile mean_profile(const std::vector<const Profile1D*>& profiles) {
  std::vector<const std::vector<double>*> values;
  for (const Profile1D* p : profiles) values.push_back(&p->value);
  const PointwiseMean m = pointwise_mean(values);
  analysis::Profile out;
  for (std::size_t i = 0; i < m.mean.size(); ++i) {
    if (!std::isfinite(m.mean[i])) continue;
    out.x.push_back(profiles.front()->x[i]);
    out.value.push_back(m.mean[i]);
    if (profiles.size() > 1) out.error.push_back(m.error[i]);
  }
  return out;
}

template <class F>
auto optional_fit(F&& fit) -> std::optional<decltype(fit())> {
  try {
    auto r = fit();
    return r;
  } catch (const analysis::AnalysisError&) {
    return std::nullopt;
  }
}

// One depth of an ensemble-mean response, as the feature analysis sees it.
struct DepthData {
  double h = 0;
  analysis::Profile cut;    // rescaled mean, with the standard error when >= 2 realisations
  double background = 0;    // mean background, rescaled units (b h^2 / F)
};

// Error bars weight a fit only with >= 3 realisations (fewer give no usable spread) and only if
// every one is positive (identical realisations, e.g. perfect crystals, have none).
bool usable_errors(const analysis::Profile& p, std::size_t realisations) {
  return realisations >= 3 && !p.error.empty() &&
         std::all_of(p.error.begin(), p.error.end(), [](double e) { return e > 0; });
}

// The samples a fit takes, rescaled: four per coarse-graining width (the smoothed profile has
// no structure finer than w, and samples closer than about 2 w are correlated, so the fits'
// nominal standard errors are too small by up to sqrt(8); the bootstrap intervals are the
// honest ones), above `baseline`, with or without the errors.
analysis::Profile thinned(const DepthData& d, double width, double baseline, bool errors) {
  const auto stride = static_cast<std::size_t>(std::max(1.0, std::round(width / (4 * profile_step))));
  analysis::Profile out;
  for (std::size_t i = 0; i < d.cut.x.size(); i += stride) {
    out.x.push_back(d.cut.x[i]);
    out.value.push_back(d.cut.value[i] - baseline);
    if (errors) out.error.push_back(d.cut.error[i]);
  }
  return out;
}

// The same back in sigma (k/d), as the convection-wave fits take it.
analysis::Profile fit_data(const DepthData& d, double width, double baseline, double force, bool errors) {
  analysis::Profile out = thinned(d, width, baseline, errors);
  const double to_sigma = force / (d.h * d.h);
  for (double& v : out.value) v *= to_sigma;
  for (double& e : out.error) e *= to_sigma;
  return out;
}

// Equal footing (docs/analysis.md "Fits"): c' and omega shared, one free amplitude per depth,
// residuals per depth normalised (by the ensemble's standard error when it is usable, else by
// the depth's peak height), the peaks above the baseline only, the model smoothed as the data.
analysis::CwFitOptions cw_options(double width) {
  analysis::CwFitOptions o;
  o.amplitude = analysis::CwAmplitude::per_depth;
  o.scale = analysis::CwScale::per_depth;
  o.weighting = analysis::CwWeighting::positive;
  o.kernel_width = width;
  return o;
}

// Fewer depths leave the two shared parameters and one amplitude per depth without a test.
constexpr std::size_t min_cw_global_depths = 3;

// The depths whose cut is double-peaked.
std::vector<bool> double_peaked(const FeatureSet& fs) {
  std::vector<bool> out;
  for (const CutFeatures& f : fs.depths) out.push_back(f.shape == "double");
  return out;
}

// The global fit over the depths marked in `use`: the CW form describes a double peak, so a
// depth whose cut is single-peaked (near a finite source) would only bend c' and omega.
std::optional<analysis::CwFit> global_cw_fit(const std::vector<DepthData>& depths, const std::vector<bool>& use,
                                             double width, bool subtract, double force, std::size_t realisations) {
  bool errors = true;
  std::vector<analysis::DepthProfile> data;
  for (std::size_t k = 0; k < depths.size(); ++k)
    if (use[k]) errors = errors && usable_errors(depths[k].cut, realisations);
  for (std::size_t k = 0; k < depths.size(); ++k)
    if (use[k]) {
      const DepthData& d = depths[k];
      data.push_back({d.h, fit_data(d, width, subtract ? d.background : 0, force, errors)});
    }
  if (data.size() < min_cw_global_depths) return std::nullopt;
  return optional_fit([&] { return analysis::fit_convection_wave_global(data, force, cw_options(width)); });
}

// All features of one analysis choice. The global CW fit takes the depths `cw_depths` marks
// (the bootstrap passes the full ensemble's choice, so every resample fits the same depths);
// empty: the depths whose cut is double-peaked under this choice.
FeatureSet analyse(const std::vector<DepthData>& depths, double width, Baseline baseline, double force,
                   std::size_t realisations, std::vector<bool> cw_depths = {}) {
  FeatureSet fs;
  fs.width = width;
  fs.baseline = to_string(baseline);
  const bool subtract = baseline == Baseline::global;
  analysis::Profile widths, separations;
  for (const DepthData& d : depths) {
    CutFeatures f = profile_features(d.cut, d.h, subtract ? d.background : 0.0);
    if (f.shape == "double" && std::isfinite(f.width)) {
      widths.x.push_back(d.h);
      widths.value.push_back(f.width);
      separations.x.push_back(d.h);
      separations.value.push_back(f.delta_r_peak);
    }
    fs.depths.push_back(std::move(f));
  }
  if (cw_depths.empty()) cw_depths = double_peaked(fs);
  fs.cw_global = global_cw_fit(depths, cw_depths, width, subtract, force, realisations);
  fs.width_power = optional_fit([&] { return analysis::fit_power_law(widths); });
  fs.separation_power = optional_fit([&] { return analysis::fit_power_law(separations); });
  return fs;
}

// The runs of one (method, delta_d) that enter the means, one per realisation.
using RunInputs = std::vector<const ResponseRun*>;

// Mean headline (width index -1) or sensitivity cut (index w) and background per depth over
// the realisations `pick` (indices into in, repetitions allowed).
std::vector<DepthData> depth_data(const RunInputs& in, const std::vector<std::size_t>& pick, int width_index) {
  const ResponseRun& first = *in.front();
  std::vector<DepthData> out;
  for (std::size_t k = 0; k < first.depths.size(); ++k) {
    std::vector<const Profile1D*> cuts;
    std::vector<double> backgrounds;
    for (std::size_t r : pick) {
      const DepthMaps& dm = in[r]->depths[k];
      cuts.push_back(width_index < 0 ? &dm.cut : &dm.widths[static_cast<std::size_t>(width_index)].cut);
      backgrounds.push_back(dm.background);
    }
    const double h = first.depths[k].depth;
    out.push_back({h, mean_profile(cuts), analysis::ensemble_mean(backgrounds).mean * h * h / first.force});
  }
  return out;
}

double measured_peak_position(const CutFeatures& f) {
  if (f.peak_x.empty()) return NAN;
  if (f.shape == "double") return 0.5 * f.delta_r_peak;
  const auto top = std::max_element(f.peak_height.begin(), f.peak_height.end()) - f.peak_height.begin();
  return std::abs(f.peak_x[static_cast<std::size_t>(top)]);
}

// The bootstrap features, in this order: per depth W, delta_r_peak, x_minus, x_plus,
// background (k/d); then c_prime, omega, W_exponent, delta_r_exponent.
const std::vector<std::string> depth_interval_names = {"W", "delta_r_peak", "x_minus", "x_plus", "background"};
const std::vector<std::string> response_interval_names = {"c_prime", "omega", "W_exponent", "delta_r_exponent"};

std::vector<double> bootstrap_features(const FeatureSet& fs, const std::vector<DepthData>& depths, double force) {
  std::vector<double> v;
  for (std::size_t k = 0; k < fs.depths.size(); ++k) {
    const CutFeatures& f = fs.depths[k];
    const bool dbl = f.shape == "double";
    v.push_back(f.width);
    v.push_back(f.delta_r_peak);
    v.push_back(dbl ? f.peak_x[0] : NAN);
    v.push_back(dbl ? f.peak_x[1] : NAN);
    v.push_back(depths[k].background * force / (depths[k].h * depths[k].h));
  }
  const bool cw = fs.cw_global && fs.cw_global->converged;
  v.push_back(cw ? fs.cw_global->c_prime : NAN);
  v.push_back(cw ? fs.cw_global->omega : NAN);
  v.push_back(fs.width_power ? fs.width_power->exponent : NAN);
  v.push_back(fs.separation_power ? fs.separation_power->exponent : NAN);
  return v;
}

void bootstrap(ResponseSummary& s, const RunInputs& in, const AnalysisSettings& a, double width,
               const std::vector<bool>& cw_depths) {
  if (a.bootstrap == 0) return;
  const std::size_t n = in.size();
  const std::size_t k = s.depths.size() * depth_interval_names.size() + response_interval_names.size();
  const auto intervals = analysis::bootstrap_intervals(n, a.bootstrap, a.seed, k, [&](const std::vector<std::size_t>& pick) {
    const std::vector<DepthData> depths = depth_data(in, pick, -1);
    return bootstrap_features(analyse(depths, width, a.baseline, s.force, n, cw_depths), depths, s.force);
  });
  std::size_t j = 0;
  for (DepthSummary& d : s.depths)
    for (const std::string& name : depth_interval_names) d.intervals[name] = intervals[j++];
  for (const std::string& name : response_interval_names) s.intervals[name] = intervals[j++];
}

ResponseSummary summarise_run(const std::vector<const Realisation*>& ok, std::size_t run, const Workflow& w) {
  const AnalysisSettings& a = w.analysis;
  const double width = w.response.profile_width;
  ResponseSummary s;
  const ResponseRun& first = ok.front()->response.runs[run];
  s.method = to_string(first.method);
  s.delta_d = first.delta_d;
  s.force = first.force;
  std::vector<const Realisation*> used;
  for (const Realisation* r : ok) {
    const ResponseRun& rr = r->response.runs[run];
    const bool nonlinear = outside_linear_regime(rr);
    s.realisations_nonlinear += nonlinear;
    s.contacts_broken += rr.contacts_broken;
    s.contacts_made += rr.contacts_made;
    s.solver_seconds += rr.seconds / static_cast<double>(ok.size());
    s.solver_iterations += static_cast<double>(rr.iterations) / static_cast<double>(ok.size());
    if (a.include_nonlinear || !nonlinear) used.push_back(r);
  }
  // No realisation in the linear regime: the means are still drawn (for the figures), over all
  // of them, but flagged, and no verdict is made from them.
  s.nonlinear_regime = used.empty();
  if (used.empty()) used = ok;
  s.realisations = used.size();
  RunInputs in;
  std::vector<std::size_t> all(used.size());
  for (std::size_t i = 0; i < used.size(); ++i) {
    in.push_back(&used[i]->response.runs[run]);
    all[i] = i;
    s.sum_rule.push_back(in.back()->sum_rule);
    const double diff = in.back()->linear_difference;
    if (std::isfinite(diff)) s.linear_difference = std::isfinite(s.linear_difference) ? std::max(s.linear_difference, diff) : diff;
  }

  const std::vector<DepthData> headline = depth_data(in, all, -1);
  const FeatureSet fs = analyse(headline, width, a.baseline, s.force, used.size());
  const bool subtract = a.baseline == Baseline::global;
  for (std::size_t k = 0; k < headline.size(); ++k) {
    const DepthData& hd = headline[k];
    DepthSummary d;
    d.depth = hd.h;
    std::vector<const StressMap*> maps;
    std::vector<const Profile1D*> radials;
    std::vector<double> backgrounds;
    for (std::size_t i = 0; i < used.size(); ++i) {
      const DepthMaps& dm = in[i]->depths[k];
      maps.push_back(&dm.mean);
      radials.push_back(&dm.radial);
      backgrounds.push_back(dm.background);
      const CutFeatures& own = used[i]->features[run][k];
      d.realisation_shapes.push_back(own.shape);
      d.double_peaked += own.shape == "double";
    }
    d.map = mean_map(maps);
    d.cut = hd.cut;
    d.radial = mean_profile(radials);
    d.background = analysis::ensemble_mean(backgrounds);
    d.features = fs.depths[k];
    const double base = subtract ? hd.background : 0.0;
    for (const ShapeVariant& v : shape_threshold_variants()) {
      std::string shape;
      try {
        shape = std::string(analysis::to_string(analysis::analyse_peaks(hd.cut, hd.h, base, v.options).shape));
      } catch (const analysis::AnalysisError&) {
      }
      d.shape_sensitivity[v.name] = shape;
    }
    const bool errors = usable_errors(hd.cut, used.size());
    const analysis::Profile data = fit_data(hd, width, base, s.force, errors);
    d.cw = optional_fit([&] { return analysis::fit_convection_wave(data, hd.h, s.force, cw_options(width)); });
    const bool dbl = d.features.shape == "double";
    d.cw_well_determined = d.cw && analysis::well_determined(*d.cw) && dbl && !s.nonlinear_regime;
    // Free-amplitude elastic references on the rescaled cut above the baseline: unit-force
    // models in rescaled units, so the amplitudes come out as A / F and M / F.
    const analysis::Profile above = thinned(hd, width, base, false);
    std::vector<double> bous, dil;
    for (double x : above.x) {
      bous.push_back(analysis::boussinesq_stress(x, hd.h, 1.0) * hd.h * hd.h);
      dil.push_back(analysis::dilatation_centre_stress(x, hd.h, 1.0) * hd.h * hd.h);
    }
    if (const auto b = optional_fit([&] { return analysis::fit_amplitude(above, bous); })) d.boussinesq = *b;
    if (const auto c = optional_fit([&] { return analysis::fit_amplitude(above, dil); })) d.dilatation = *c;
    s.depths.push_back(std::move(d));
  }
  s.cw_global = fs.cw_global;
  s.width_power = fs.width_power;
  s.separation_power = fs.separation_power;
  analysis::Profile widths, separations;
  for (const DepthSummary& d : s.depths) {
    if (d.features.shape == "double" && std::isfinite(d.features.width)) {
      widths.x.push_back(d.depth);
      widths.value.push_back(d.features.width);
      separations.x.push_back(d.depth);
      separations.value.push_back(d.features.delta_r_peak);
    }
  }
  s.width_line = optional_fit([&] { return analysis::fit_line(widths); });
  s.separation_line = optional_fit([&] { return analysis::fit_line(separations); });
  s.cw_global_well_determined = s.cw_global && analysis::well_determined(*s.cw_global) && !s.nonlinear_regime;
  if (s.cw_global && s.cw_global->converged)
    for (DepthSummary& d : s.depths) {
      d.cw_peak_x = s.cw_global->c_prime * d.depth;
      d.measured_peak_x = measured_peak_position(d.features);
      d.cw_peaks_missed = !(std::abs(d.cw_peak_x - d.measured_peak_x) <= cw_peak_tolerance * d.depth);
    }
  // The previous global fit: raw sigma (depths weighted as h^-4), peak weights, no error bars,
  // no baseline, the unsmoothed form.
  std::vector<analysis::DepthProfile> previous;
  for (const DepthData& d : headline) previous.push_back({d.h, fit_data(d, width, 0.0, s.force, false)});
  analysis::CwFitOptions old;
  old.amplitude = analysis::CwAmplitude::free;
  old.weighting = analysis::CwWeighting::peak;
  s.cw_global_previous = optional_fit([&] { return analysis::fit_convection_wave_global(previous, s.force, old); });

  for (std::size_t wi = 0; wi < w.response.coarse_graining.size(); ++wi) {
    const std::vector<DepthData> data = depth_data(in, all, static_cast<int>(wi));
    for (Baseline b : {Baseline::global, Baseline::none})
      s.sensitivity.push_back(analyse(data, w.response.coarse_graining[wi], b, s.force, used.size()));
  }
  bootstrap(s, in, a, width, double_peaked(fs));

  std::vector<const StressMap*> sides;
  for (const ResponseRun* rr : in) sides.push_back(&rr->side);
  s.side = mean_map(sides);
  return s;
}

analysis::Estimate estimate(const std::vector<double>& v) {
  if (v.empty()) return {NAN, NAN, 0};
  return analysis::ensemble_mean(v);
}

}  // namespace

const std::vector<ShapeVariant>& shape_threshold_variants() {
  static const std::vector<ShapeVariant> variants = [] {
    const analysis::PeakOptions d;
    std::vector<ShapeVariant> v;
    auto add = [&](const std::string& name, double value, double analysis::PeakOptions::*field) {
      analysis::PeakOptions o = d;
      o.*field = value;
      std::ostringstream s;
      s << name << "=" << value;
      v.push_back({s.str(), o});
    };
    add("axis_fraction", 0.15, &analysis::PeakOptions::axis_fraction);
    add("axis_fraction", 0.35, &analysis::PeakOptions::axis_fraction);
    add("comparable_fraction", 0.4, &analysis::PeakOptions::comparable_fraction);
    add("comparable_fraction", 0.6, &analysis::PeakOptions::comparable_fraction);
    add("dip_fraction", 0.05, &analysis::PeakOptions::dip_fraction);
    add("dip_fraction", 0.2, &analysis::PeakOptions::dip_fraction);
    return v;
  }();
  return variants;
}

bool outside_linear_regime(const ResponseRun& run) {
  return run.contacts_broken + run.contacts_made > 0 || run.linear_difference > linear_regime_multiple * run.delta_d;
}

EnsembleResults summarise(const Workflow& w, std::vector<RealisationPtr> all,
                          const std::filesystem::path& run_dir) {
  // Fixed order, whatever order the graph finished them in: sums are then bit-identical.
  std::sort(all.begin(), all.end(), [](const RealisationPtr& a, const RealisationPtr& b) {
    return std::pair(a->config, a->index) < std::pair(b->config, b->index);
  });
  EnsembleResults out;
  out.workflow_name = w.name;
  out.workflow_text = w.text;
  out.cells = w.packing.cells;
  out.phi = w.packing.phi;
  out.k = w.packing.k;
  out.analysis = {w.analysis, w.response.profile_width, w.response.coarse_graining, analysis::PeakOptions{}};
  std::vector<analysis::ConfigContacts> contacts;
  for (std::size_t c = 0; c < w.configs.size(); ++c) {
    ConfigSummary cs;
    cs.name = w.configs[c].name;
    cs.removed = w.configs[c].removed;
    std::vector<const Realisation*> ok;
    std::vector<double> z, z_nr, f_av, rattlers, relax_seconds, pressure;
    analysis::ConfigContacts cc{cs.name, {}};
    for (const RealisationPtr& r : all) {
      if (r->config != c) continue;
      for (const auto& [stage, sec] : r->seconds) out.stage_seconds[stage] += sec;
      if (!r->failure.empty()) {
        ++cs.realisations_failed;
        out.failures.push_back(r->failure);
        continue;
      }
      ++cs.realisations_ok;
      ok.push_back(r.get());
      const ContactStats& st = r->relaxed.stats;
      z.push_back(st.z);
      z_nr.push_back(st.z_nr);
      f_av.push_back(st.f_av);
      pressure.push_back(st.pressure);
      rattlers.push_back(static_cast<double>(st.rattlers));
      relax_seconds.push_back(r->relaxed.relax.seconds);
      cc.realisations.push_back({st.z, st.z_nr, st.f_av});
      cs.packing_files.push_back(std::filesystem::relative(r->packing_path, run_dir).string());
      cs.seeds.push_back(r->spec.seed);
      if (w.respond) cs.response_files.push_back(std::filesystem::relative(r->response_path, run_dir).string());
    }
    cs.z = estimate(z);
    cs.z_nr = estimate(z_nr);
    cs.f_av = estimate(f_av);
    cs.pressure = estimate(pressure);
    cs.rattlers = estimate(rattlers);
    cs.relax_seconds = estimate(relax_seconds);
    if (!cc.realisations.empty()) contacts.push_back(cc);
    if (w.respond && !ok.empty())
      for (std::size_t run = 0; run < ok.front()->response.runs.size(); ++run) cs.responses.push_back(summarise_run(ok, run, w));
    out.configs.push_back(std::move(cs));
  }
  if (!contacts.empty()) out.table = analysis::coordination_table(contacts);
  return out;
}

}  // namespace gp
