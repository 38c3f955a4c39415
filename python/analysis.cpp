// Analysis on arrays, by the functions `respond` and `run` use (pipeline/analysis/): the peak
// shapes and widths of a central cut above a baseline, line and power-law fits of W(h) with the
// exponent's significance, convection-wave fits, and the Boussinesq and convection-wave laws.
#include "analysis/boussinesq.hpp"
#include "analysis/convection_wave.hpp"
#include "analysis/convection_wave_fit.hpp"
#include "analysis/fits.hpp"
#include "analysis/peaks.hpp"
#include "bindings.hpp"
#include "dicts.hpp"

namespace gp::python {
namespace {

analysis::Profile profile_of(const py::handle& x, const py::handle& value, const py::handle& error) {
  analysis::Profile p;
  p.x = as_vector(x, 0, "x");
  p.value = as_vector(value, 0, "value");
  if (!error.is_none()) p.error = as_vector(error, 0, "error");
  return p;
}

// The option words of the convection-wave fit, as the keywords spell them.
analysis::CwFitOptions cw_options(const std::string& amplitude, const std::string& weighting, double kernel_width) {
  analysis::CwFitOptions o;
  if (amplitude == "fixed")
    o.amplitude = analysis::CwAmplitude::fixed_by_force;
  else if (amplitude == "free")
    o.amplitude = analysis::CwAmplitude::free;
  else
    throw std::invalid_argument("fit_convection_wave: amplitude '" + amplitude + "' is not one of fixed, free");
  if (weighting == "uniform")
    o.weighting = analysis::CwWeighting::uniform;
  else if (weighting == "peak")
    o.weighting = analysis::CwWeighting::peak;
  else if (weighting == "positive")
    o.weighting = analysis::CwWeighting::positive;
  else
    throw std::invalid_argument("fit_convection_wave: weighting '" + weighting +
                                "' is not one of uniform, peak, positive");
  o.kernel_width = kernel_width;
  return o;
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def(
      "cut_features",
      [](const py::handle& x, const py::handle& value, double h, double baseline, double axis_fraction,
         double comparable_fraction, double dip_fraction) {
        const analysis::Profile p = profile_of(x, value, py::none());
        return peaks_dict(analysis::analyse_peaks(p, h, baseline, {axis_fraction, comparable_fraction, dip_fraction}));
      },
      py::arg("x"), py::arg("value"), py::arg("h"), py::kw_only(), py::arg("baseline") = 0.0,
      py::arg("axis_fraction") = analysis::PeakOptions{}.axis_fraction,
      py::arg("comparable_fraction") = analysis::PeakOptions{}.comparable_fraction,
      py::arg("dip_fraction") = analysis::PeakOptions{}.dip_fraction,
      "Peak analysis of a central cut at depth h (x in d, ascending; value e.g. sigma h^2 / F) above\n"
      "`baseline` (docs/analysis.md 'Peak shapes'): shape 'single', 'double', 'one-sided' or\n"
      "'irregular', maxima (x, height, left, right, fwhm), W, delta_r_peak (NaN unless double), dip.\n"
      "A profile that cannot be analysed raises ComputationError with the reason.");
  m.def(
      "fit_power_law",
      [](const py::handle& h, const py::handle& value, const py::handle& error) {
        return power_dict(analysis::fit_power_law(profile_of(h, value, error)));
      },
      py::arg("h"), py::arg("value"), py::arg("error") = py::none(),
      "value = A h^p by least squares in logarithms, with the significance of p against 1 and 1/2\n"
      "(t distribution, the fit's degrees of freedom): against_1, against_half");
  m.def(
      "fit_line",
      [](const py::handle& h, const py::handle& value, const py::handle& error) {
        return line_dict(analysis::fit_line(profile_of(h, value, error)));
      },
      py::arg("h"), py::arg("value"), py::arg("error") = py::none(), "value = a + b h by least squares");
  m.def(
      "fit_convection_wave",
      [](const py::handle& x, const py::handle& value, double h, double force, const py::handle& error,
         const std::string& amplitude, const std::string& weighting, double kernel_width) {
        return cw_dict(analysis::fit_convection_wave(profile_of(x, value, error), h, force,
                                                     cw_options(amplitude, weighting, kernel_width)));
      },
      py::arg("x"), py::arg("value"), py::arg("h"), py::arg("F"), py::kw_only(), py::arg("error") = py::none(),
      py::arg("amplitude") = "fixed", py::arg("weighting") = "uniform", py::arg("kernel_width") = 0.0,
      "Convection-wave fit of one profile sigma(x) (k/d, not rescaled) at depth h with source force F:\n"
      "c', omega (and A with amplitude='free'), their errors, converged, well_determined, status.\n"
      "kernel_width: the Gaussian width the profile was coarse-grained with, d.");
  m.def("boussinesq_stress", py::vectorize(&analysis::boussinesq_stress), py::arg("r"), py::arg("h"), py::arg("F"),
        "Boussinesq normal stress 3 F h^3 / (2 pi (h^2 + r^2)^(5/2)) of an isotropic half space, k/d");
  m.def("convection_wave_stress", py::vectorize(&analysis::convection_wave_stress), py::arg("r"), py::arg("h"),
        py::arg("amplitude"), py::arg("c_prime"), py::arg("omega"), py::arg("kernel_width") = 0.0,
        "The 3D convection-wave profile (docs/analysis.md) with amplitude A, smoothed by a Gaussian of\n"
        "width kernel_width (d; 0: the form itself), k/d");
}

}  // namespace gp::python
