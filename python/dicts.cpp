#include "dicts.hpp"

namespace gp::python {
namespace {

py::array_t<double> grid(const std::vector<double>& v, std::size_t nv, std::size_t nu) {
  py::array_t<double> a({v.empty() ? 0 : nv, v.empty() ? 0 : nu});
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace

py::dict record(std::initializer_list<std::pair<const char*, py::object>> fields) {
  py::dict d;
  for (const auto& [name, value] : fields) d[name] = value;
  return d;
}

py::dict map_dict(const StressMap& m, const std::vector<double>* error) {
  std::vector<double> u(m.nu), v(m.nv);
  for (std::size_t i = 0; i < m.nu; ++i) u[i] = m.u_centre(i);
  for (std::size_t j = 0; j < m.nv; ++j) v[j] = m.v_centre(j);
  py::dict d = record({{"nu", py::cast(m.nu)},
                       {"nv", py::cast(m.nv)},
                       {"pixel", py::cast(m.pixel)},
                       {"first_u", py::cast(m.first_u)},
                       {"first_v", py::cast(m.first_v)},
                       {"u_min", py::cast(m.u_min())},
                       {"v_min", py::cast(m.v_min())},
                       {"value", grid(m.value, m.nv, m.nu)},
                       {"weight", grid(m.weight, m.nv, m.nu)},
                       {"u", copy_of(u)},
                       {"v", copy_of(v)}});
  if (error) d["error"] = grid(*error, m.nv, m.nu);
  return d;
}

py::dict profile_dict(const Profile1D& p) {
  return record({{"x", copy_of(p.x)}, {"value", copy_of(p.value)}, {"weight", copy_of(p.weight)}});
}

py::dict profile_dict(const analysis::Profile& p) {
  return record({{"x", copy_of(p.x)}, {"value", copy_of(p.value)}, {"error", copy_of(p.error)}});
}

py::dict features_dict(const CutFeatures& f) {
  return record({{"shape", py::cast(f.shape)},
                 {"note", py::cast(f.note)},
                 {"width", py::cast(f.width)},
                 {"delta_r_peak", py::cast(f.delta_r_peak)},
                 {"dip_x", py::cast(f.dip_x)},
                 {"dip_height", py::cast(f.dip_height)},
                 {"baseline", py::cast(f.baseline)},
                 {"axis_distance", py::cast(f.axis_distance)},
                 {"peak_x", copy_of(f.peak_x)},
                 {"peak_height", copy_of(f.peak_height)},
                 {"peak_fwhm", copy_of(f.peak_fwhm)}});
}

py::dict peaks_dict(const analysis::PeakAnalysis& a) {
  py::list maxima;
  for (const analysis::Peak& p : a.maxima)
    maxima.append(record({{"x", py::cast(p.x)},
                          {"height", py::cast(p.height)},
                          {"left", py::cast(p.left)},
                          {"right", py::cast(p.right)},
                          {"fwhm", py::cast(p.fwhm)},
                          {"inner_edge_at_dip", py::cast(p.inner_edge_at_dip)}}));
  return record({{"shape", py::cast(std::string(analysis::to_string(a.shape)))},
                 {"maxima", maxima},
                 {"W", py::cast(a.width)},
                 {"delta_r_peak", py::cast(a.dip ? a.separation() : NAN)},
                 {"dip", a.dip ? py::object(py::make_tuple(a.dip->x, a.dip->height)) : py::object(py::none())},
                 {"baseline", py::cast(a.baseline)},
                 {"axis_distance", py::cast(a.axis_distance)},
                 {"note", py::cast(a.note)}});
}

py::dict line_dict(const analysis::LineFit& f) {
  return record({{"intercept", py::cast(f.intercept)},
                 {"slope", py::cast(f.slope)},
                 {"intercept_error", py::cast(f.intercept_error)},
                 {"slope_error", py::cast(f.slope_error)},
                 {"residual_norm", py::cast(f.residual_norm)},
                 {"dof", py::cast(f.dof)}});
}

py::dict power_dict(const analysis::PowerLawFit& f) {
  auto test = [&](double target) {
    const analysis::ExponentTest t = analysis::test_exponent(f, target);
    return record({{"target", py::cast(t.target)},
                   {"t", py::cast(t.t)},
                   {"p_value", py::cast(t.p_value)},
                   {"dof", py::cast(t.dof)},
                   {"verdict", py::cast(t.verdict)}});
  };
  return record({{"prefactor", py::cast(f.prefactor)},
                 {"exponent", py::cast(f.exponent)},
                 {"prefactor_error", py::cast(f.prefactor_error)},
                 {"exponent_error", py::cast(f.exponent_error)},
                 {"residual_norm", py::cast(f.residual_norm)},
                 {"dof", py::cast(f.dof)},
                 {"against_1", test(1.0)},
                 {"against_half", test(0.5)}});
}

py::dict cw_dict(const analysis::CwFit& f) {
  return record({{"c_prime", py::cast(f.c_prime)},
                 {"omega", py::cast(f.omega)},
                 {"amplitude", py::cast(f.amplitude)},
                 {"c_prime_error", py::cast(f.c_prime_error)},
                 {"omega_error", py::cast(f.omega_error)},
                 {"amplitude_error", py::cast(f.amplitude_error)},
                 {"residual_norm", py::cast(f.residual_norm)},
                 {"samples", py::cast(f.samples)},
                 {"iterations", py::cast(f.iterations)},
                 {"evaluations", py::cast(f.evaluations)},
                 {"converged", py::cast(f.converged)},
                 {"well_determined", py::cast(analysis::well_determined(f))},
                 {"status", py::cast(f.status)},
                 {"depth_amplitudes", copy_of(f.depth_amplitudes)},
                 {"depth_amplitude_errors", copy_of(f.depth_amplitude_errors)}});
}

py::dict amplitude_dict(const analysis::AmplitudeFit& f) {
  return record({{"amplitude", py::cast(f.amplitude)},
                 {"amplitude_error", py::cast(f.amplitude_error)},
                 {"r_squared", py::cast(f.r_squared)}});
}

py::dict intervals_dict(const Intervals& in) {
  std::vector<std::string> names;
  std::vector<double> low, high, defined;
  for (const auto& [name, i] : in) {
    names.push_back(name);
    low.push_back(i.lo);
    high.push_back(i.hi);
    defined.push_back(i.defined);
  }
  return record({{"names", py::cast(names)},
                 {"low", copy_of(low)},
                 {"high", copy_of(high)},
                 {"defined", copy_of(defined)}});
}

py::dict sum_rules_dict(const std::vector<PlaneSumRule>& rules) {
  std::vector<double> t, w, residual;
  for (const PlaneSumRule& s : rules) {
    t.insert(t.end(), s.delta_T.begin(), s.delta_T.end());
    w.insert(w.end(), s.delta_W_over_L.begin(), s.delta_W_over_L.end());
    residual.push_back(s.max_relative_residual);
  }
  return record({{"realisations", py::cast(rules.size())},
                 {"delta_T", grid(t, rules.size(), 3)},
                 {"delta_W_over_L", grid(w, rules.size(), 3)},
                 {"max_relative_residual", copy_of(residual)}});
}

void add_estimate(py::dict& d, const std::string& name, const analysis::Estimate& e) {
  d[py::str(name)] = e.mean;
  d[py::str(name + "_error")] = e.error;
  d[py::str(name + "_n")] = e.n;
}

}  // namespace gp::python
