#pragma once
// Result structs as Python dicts: one builder per type, shared by every binding that returns
// one (respond, the analysis functions, read_results), so that a field has one name in Python,
// that of docs/FORMAT.md's files (units as there). Lists of doubles become NumPy copies,
// lists of strings lists of str.
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/amplitude_fit.hpp"
#include "analysis/convection_wave_fit.hpp"
#include "analysis/fits.hpp"
#include "analysis/peaks.hpp"
#include "bindings.hpp"
#include "kernels/stress/profiles.hpp"
#include "results/ensemble_results.hpp"

namespace gp::python {

// The one way a struct becomes a dict: its fields by name, in order.
py::dict record(std::initializer_list<std::pair<const char*, py::object>> fields);

// A map: nu, nv, pixel, first_u, first_v, u_min, v_min, value and weight ((nv, nu); k/d, d^3;
// NaN where empty), u and v (pixel centres, d) and, when given, error ((nv, nu), k/d).
py::dict map_dict(const StressMap& m, const std::vector<double>* error = nullptr);
// A realisation's profile (x, value, weight) or an ensemble mean (x, value, error).
py::dict profile_dict(const Profile1D& p);
py::dict profile_dict(const analysis::Profile& p);
// A central cut's features (results.h5's `features/`): shape, note, width, delta_r_peak, dip_x,
// dip_height, baseline, axis_distance, peak_x, peak_height, peak_fwhm.
py::dict features_dict(const CutFeatures& f);
// The peak analysis of analysis::analyse_peaks: shape, maxima, W, delta_r_peak, dip, ...
py::dict peaks_dict(const analysis::PeakAnalysis& a);
py::dict line_dict(const analysis::LineFit& f);
// With the exponent's t-tests against 1 and 1/2: against_1, against_half.
py::dict power_dict(const analysis::PowerLawFit& f);
py::dict cw_dict(const analysis::CwFit& f);
py::dict amplitude_dict(const analysis::AmplitudeFit& f);
// Bootstrap intervals as results.h5 stores them: names, low, high, defined (lists in one order).
py::dict intervals_dict(const Intervals& in);
// Per realisation: realisations, delta_T and delta_W_over_L ((n, 3), k d), max_relative_residual.
py::dict sum_rules_dict(const std::vector<PlaneSumRule>& rules);

// An estimate as results.h5 stores it: NAME, NAME_error, NAME_n in `d`.
void add_estimate(py::dict& d, const std::string& name, const analysis::Estimate& e);
// A fit that may be absent: `name` only when it exists, as in results.h5.
template <class Fit, class Builder>
void add_optional(py::dict& d, const char* name, const std::optional<Fit>& fit, Builder build) {
  if (fit) d[name] = build(*fit);
}

}  // namespace gp::python
