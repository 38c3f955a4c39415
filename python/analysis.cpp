// Analysis on arrays: the peak features of a central cut (as `respond` and `run` report them),
// line and power-law fits W(h) = A h^p, and the Boussinesq and convection-wave laws.
#include "analysis/boussinesq.hpp"
#include "analysis/convection_wave.hpp"
#include "analysis/fits.hpp"
#include "bindings.hpp"
#include "run/ensemble.hpp"

namespace gp::python {
namespace {

analysis::Profile profile_of(const py::handle& x, const py::handle& value, const py::handle& error) {
  analysis::Profile p;
  p.x = as_vector(x, 0, "x");
  p.value = as_vector(value, 0, "value");
  if (!error.is_none()) p.error = as_vector(error, 0, "error");
  return p;
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def(
      "cut_features",
      [](const py::handle& x, const py::handle& value) {
        Profile1D cut;
        cut.x = as_vector(x, 0, "x");
        cut.value = as_vector(value, 0, "value");
        if (cut.value.size() != cut.x.size()) throw std::invalid_argument("cut_features: x and value differ in length");
        cut.weight.assign(cut.x.size(), 1.0);
        const CutFeatures f = cut_features(cut);
        py::dict d;
        d["shape"] = f.shape;
        d["note"] = f.note;
        d["peak_x"] = copy_of(f.peak_x);
        d["peak_height"] = copy_of(f.peak_height);
        d["peak_fwhm"] = copy_of(f.peak_fwhm);
        d["W"] = f.width;
        d["delta_r_peak"] = f.delta_r_peak;
        return d;
      },
      py::arg("x"), py::arg("value"),
      "Peak features of a central cut (x in d, value e.g. sigma h^2 / F): shape 'single', 'double' or\n"
      "'undetermined' (with note), peak_x, peak_height, peak_fwhm, W and delta_r_peak (NaN unless double)");
  m.def(
      "fit_power_law",
      [](const py::handle& h, const py::handle& value, const py::handle& error) {
        const analysis::PowerLawFit f = analysis::fit_power_law(profile_of(h, value, error));
        py::dict d;
        d["prefactor"] = f.prefactor;
        d["exponent"] = f.exponent;
        d["prefactor_error"] = f.prefactor_error;
        d["exponent_error"] = f.exponent_error;
        d["residual_norm"] = f.residual_norm;
        d["dof"] = f.dof;
        return d;
      },
      py::arg("h"), py::arg("value"), py::arg("error") = py::none(), "value = A h^p by least squares in logarithms");
  m.def(
      "fit_line",
      [](const py::handle& h, const py::handle& value, const py::handle& error) {
        const analysis::LineFit f = analysis::fit_line(profile_of(h, value, error));
        py::dict d;
        d["intercept"] = f.intercept;
        d["slope"] = f.slope;
        d["intercept_error"] = f.intercept_error;
        d["slope_error"] = f.slope_error;
        d["residual_norm"] = f.residual_norm;
        d["dof"] = f.dof;
        return d;
      },
      py::arg("h"), py::arg("value"), py::arg("error") = py::none(), "value = a + b h by least squares");
  m.def("boussinesq_stress", py::vectorize(&analysis::boussinesq_stress), py::arg("r"), py::arg("h"), py::arg("F"),
        "Boussinesq normal stress 3 F h^3 / (2 pi (h^2 + r^2)^(5/2)) of an isotropic half space, k/d");
  m.def("convection_wave_stress", py::vectorize(&analysis::convection_wave_stress), py::arg("r"), py::arg("h"),
        py::arg("amplitude"), py::arg("c_prime"), py::arg("omega"),
        "The 3D convection-wave profile (PROTOCOL.md 'Profiles and fits') with free amplitude");
}

}  // namespace gp::python
