#include "results/results_json.hpp"

#include <algorithm>
#include <cmath>

#include "run/ensemble.hpp"

namespace gp {
namespace {

nlohmann::json triple(const std::array<double, 3>& v) { return {json_number(v[0]), json_number(v[1]), json_number(v[2])}; }

nlohmann::json interval_json(const analysis::Interval& i) {
  return {{"low", json_number(i.lo)}, {"high", json_number(i.hi)}, {"defined", i.defined}};
}

nlohmann::json intervals_json(const Intervals& in) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, i] : in) j[name] = interval_json(i);
  return j;
}

nlohmann::json cw_json(const std::optional<analysis::CwFit>& f, std::optional<bool> well_determined) {
  if (!f) return nullptr;
  nlohmann::json j = {{"c_prime", json_number(f->c_prime)}, {"c_prime_error", json_number(f->c_prime_error)},
                      {"omega", json_number(f->omega)},     {"omega_error", json_number(f->omega_error)},
                      {"amplitude", json_number(f->amplitude)}, {"amplitude_error", json_number(f->amplitude_error)},
                      {"samples", f->samples},              {"converged", f->converged},
                      {"status", f->status}};
  if (well_determined) j["well_determined"] = *well_determined;
  return j;
}

nlohmann::json test_json(const analysis::ExponentTest& t, bool void_verdict) {
  return {{"t", json_number(t.t)},
          {"p_value", json_number(t.p_value)},
          {"verdict", void_verdict ? std::string("undetermined") : t.verdict}};
}

// A power law with its significance against 1 and 1/2 (t distribution); with `void_verdict`
// (no realisation in the linear regime) both verdicts are "undetermined".
nlohmann::json power_json(const std::optional<analysis::PowerLawFit>& f, bool void_verdict) {
  if (!f) return {{"verdict_1", "undetermined"}, {"verdict_half", "undetermined"}, {"fit", nullptr}};
  const analysis::ExponentTest one = analysis::test_exponent(*f, 1.0), half = analysis::test_exponent(*f, 0.5);
  return {{"A", json_number(f->prefactor)},
          {"p", json_number(f->exponent)},
          {"p_error", json_number(f->exponent_error)},
          {"dof", f->dof},
          {"against_1", test_json(one, void_verdict)},
          {"against_half", test_json(half, void_verdict)}};
}

nlohmann::json amplitude_json(const analysis::AmplitudeFit& f) {
  return {{"amplitude_over_F", json_number(f.amplitude)},
          {"amplitude_over_F_error", json_number(f.amplitude_error)},
          {"r_squared", json_number(f.r_squared)}};
}

double exponent_of(const std::optional<analysis::PowerLawFit>& f) { return f ? f->exponent : NAN; }
double cw_value(const std::optional<analysis::CwFit>& f, bool c_prime) {
  if (!f || !f->converged) return NAN;
  return c_prime ? f->c_prime : f->omega;
}

nlohmann::json feature_set_json(const FeatureSet& fs) {
  nlohmann::json shapes = nlohmann::json::array(), W = nlohmann::json::array(), dr = nlohmann::json::array();
  for (const CutFeatures& f : fs.depths) {
    shapes.push_back(f.shape.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.shape));
    W.push_back(json_number(f.width));
    dr.push_back(json_number(f.delta_r_peak));
  }
  return {{"width", fs.width},
          {"baseline", fs.baseline},
          {"shapes", shapes},
          {"W", W},
          {"delta_r_peak", dr},
          {"W_exponent", json_number(exponent_of(fs.width_power))},
          {"delta_r_exponent", json_number(exponent_of(fs.separation_power))},
          {"c_prime", json_number(cw_value(fs.cw_global, true))},
          {"omega", json_number(cw_value(fs.cw_global, false))}};
}

// [min, max] over the finite values, null if none.
nlohmann::json range(const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v)
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (lo > hi) return nullptr;
  return {lo, hi};
}

// The spread of the headline features over every (width, baseline) of the sensitivity study.
nlohmann::json spread_json(const std::vector<FeatureSet>& sets, std::size_t depths) {
  std::vector<double> pw, pdr, c, om;
  std::vector<std::vector<double>> W(depths), dr(depths);
  for (const FeatureSet& fs : sets) {
    pw.push_back(exponent_of(fs.width_power));
    pdr.push_back(exponent_of(fs.separation_power));
    c.push_back(cw_value(fs.cw_global, true));
    om.push_back(cw_value(fs.cw_global, false));
    for (std::size_t k = 0; k < depths && k < fs.depths.size(); ++k) {
      W[k].push_back(fs.depths[k].width);
      dr[k].push_back(fs.depths[k].delta_r_peak);
    }
  }
  nlohmann::json jw = nlohmann::json::array(), jdr = nlohmann::json::array();
  for (std::size_t k = 0; k < depths; ++k) {
    jw.push_back(range(W[k]));
    jdr.push_back(range(dr[k]));
  }
  return {{"W_exponent", range(pw)}, {"delta_r_exponent", range(pdr)}, {"c_prime", range(c)},
          {"omega", range(om)},      {"W", jw},                        {"delta_r_peak", jdr}};
}

}  // namespace

nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json estimate_json(const analysis::Estimate& e) {
  return {{"mean", json_number(e.mean)}, {"error", json_number(e.error)}, {"n", e.n}};
}

nlohmann::json sum_rule_json(const PlaneSumRule& s) {
  return {{"delta_T", triple(s.delta_T)},
          {"delta_W_over_L", triple(s.delta_W_over_L)},
          {"max_relative_residual", json_number(s.max_relative_residual)}};
}

nlohmann::json features_json(const CutFeatures& f) {
  nlohmann::json peaks = nlohmann::json::array();
  for (std::size_t i = 0; i < f.peak_x.size(); ++i)
    peaks.push_back({{"x", f.peak_x[i]}, {"height", f.peak_height[i]}, {"fwhm", json_number(f.peak_fwhm[i])}});
  nlohmann::json dip = nullptr;
  if (std::isfinite(f.dip_x)) dip = {{"x", f.dip_x}, {"height", f.dip_height}};
  return {{"shape", f.shape.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.shape)},
          {"peaks", peaks},
          {"dip", dip},
          {"W", json_number(f.width)},
          {"delta_r_peak", json_number(f.delta_r_peak)},
          {"baseline", json_number(f.baseline)},
          {"axis_distance", json_number(f.axis_distance)},
          {"note", f.note}};
}

nlohmann::json analysis_record_json(const AnalysisRecord& a) {
  return {{"baseline", to_string(a.settings.baseline)},
          {"include_nonlinear", a.settings.include_nonlinear},
          {"profile_width", a.profile_width},
          {"coarse_graining", a.coarse_graining},
          {"profile_step", profile_step},
          {"peak_thresholds",
           {{"axis_fraction", a.peaks.axis_fraction},
            {"comparable_fraction", a.peaks.comparable_fraction},
            {"dip_fraction", a.peaks.dip_fraction}}},
          {"linear_regime_multiple", linear_regime_multiple},
          {"sum_rule_tolerance", sum_rule_tolerance},
          {"cw_peak_tolerance", cw_peak_tolerance},
          {"exponent_significance", analysis::exponent_significance},
          {"bootstrap",
           {{"resamples", a.settings.bootstrap},
            {"seed", a.settings.seed},
            {"confidence", analysis::bootstrap_confidence}}}};
}

nlohmann::json response_summary_json(const ResponseSummary& s) {
  nlohmann::json depths = nlohmann::json::array();
  for (const DepthSummary& d : s.depths) {
    nlohmann::json j = features_json(d.features);
    j["depth"] = d.depth;
    j["background"] = estimate_json(d.background);
    j["realisation_shapes"] = d.realisation_shapes;
    nlohmann::json variants = nlohmann::json::object();
    bool robust = !d.features.shape.empty();
    for (const auto& [name, shape] : d.shape_sensitivity) {
      variants[name] = shape.empty() ? nlohmann::json(nullptr) : nlohmann::json(shape);
      robust = robust && shape == d.features.shape;
    }
    j["shape_sensitivity"] = variants;
    j["shape_robust"] = robust;
    j["double_peaked_realisations"] = d.double_peaked;
    j["cw"] = cw_json(d.cw, d.cw_well_determined);
    j["cw_peak_x"] = json_number(d.cw_peak_x);
    j["measured_peak_x"] = json_number(d.measured_peak_x);
    j["cw_peaks_missed"] = d.cw_peaks_missed;
    j["boussinesq"] = amplitude_json(d.boussinesq);
    j["dilatation_centre"] = amplitude_json(d.dilatation);
    j["intervals"] = intervals_json(d.intervals);
    depths.push_back(j);
  }
  // The sum rule: means over the realisations used, the worst residual, and each realisation.
  nlohmann::json sum_rule = nullptr;
  if (!s.sum_rule.empty()) {
    PlaneSumRule mean;
    nlohmann::json each = nlohmann::json::array();
    for (const PlaneSumRule& r : s.sum_rule) {
      for (std::size_t e = 0; e < 3; ++e) {
        mean.delta_T[e] += r.delta_T[e] / static_cast<double>(s.sum_rule.size());
        mean.delta_W_over_L[e] += r.delta_W_over_L[e] / static_cast<double>(s.sum_rule.size());
      }
      mean.max_relative_residual = std::max(mean.max_relative_residual, r.max_relative_residual);
      each.push_back(sum_rule_json(r));
    }
    sum_rule = sum_rule_json(mean);
    sum_rule["per_realisation"] = each;
  }
  nlohmann::json sensitivity = nlohmann::json::array();
  for (const FeatureSet& fs : s.sensitivity) sensitivity.push_back(feature_set_json(fs));
  return {{"method", s.method},
          {"delta_d", s.delta_d},
          {"F", s.force},
          {"realisations", s.realisations},
          {"realisations_nonlinear", s.realisations_nonlinear},
          {"nonlinear_regime", s.nonlinear_regime},
          {"linear_difference", json_number(s.linear_difference)},
          {"contacts_broken", s.contacts_broken},
          {"contacts_made", s.contacts_made},
          {"solver_seconds", s.solver_seconds},
          {"solver_iterations", s.solver_iterations},
          {"sum_rule", sum_rule},
          {"cw_global", cw_json(s.cw_global, s.cw_global_well_determined)},
          {"cw_global_previous", cw_json(s.cw_global_previous, std::nullopt)},
          {"W_power_law", power_json(s.width_power, s.nonlinear_regime)},
          {"delta_r_power_law", power_json(s.separation_power, s.nonlinear_regime)},
          {"intervals", intervals_json(s.intervals)},
          {"sensitivity", sensitivity},
          {"spread", spread_json(s.sensitivity, s.depths.size())},
          {"depths", depths}};
}

}  // namespace gp
