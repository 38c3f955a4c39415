#include "workflow/tolerances.hpp"

#include <algorithm>

#include "kernels/core/format.hpp"

namespace gp {

void resolve_response_tolerances(Workflow& w, const AccuracyPreset& preset, const ToleranceInputs& in) {
  const auto& methods = w.response.methods;
  const bool nonlinear = std::find(methods.begin(), methods.end(), ResponseMethod::nonlinear) != methods.end();
  const double packing_tol = w.packing.fire.f_tol;
  const std::string preset_note = " (the default of accuracy = \"" + w.accuracy + "\")";
  double& f_tol = w.response.fire.f_tol;
  f_tol = in.rerelax ? *in.rerelax : nonlinear ? preset.f_tol : packing_tol;

  if ((nonlinear || in.rerelax) && f_tol < packing_tol) {
    if (in.rerelax)
      in.rerelax_origin.fail("= " + format_number(f_tol) + " must not be below " + in.packing_label + " = " +
                             format_number(packing_tol) + " (the re-relaxation starts from the packing)");
    in.packing_origin.fail("= " + format_number(packing_tol) + " is looser than the re-relaxation f_tol " +
                           format_number(f_tol) + preset_note + "; tighten it or set perturb.f_tol >= " +
                           format_number(packing_tol));
  }

  // An inflation's F is k delta_d / 2; a force source's is its force.
  const std::vector<double>& amplitudes = w.response.amplitudes();
  const double a = *std::min_element(amplitudes.begin(), amplitudes.end());
  const bool inflation = w.response.source == SourceKind::inflation;
  const double force = inflation ? w.packing.k * a / 2 : a;
  const double bound = tolerance_to_force * force;
  const std::string source = inflation ? "F = k delta_d / 2 = " + format_number(force) + " for k = " +
                                             format_number(w.packing.k) + " and the smallest delta_d = " + format_number(a)
                                       : "F = the smallest perturb.force = " + format_number(force);
  const std::string why = " = " + format_number(bound) + " (" + source +
                          "): the residual forces would swamp the response; tolerances are absolute forces, "
                          "scale them with k";
  if (packing_tol > bound)
    in.packing_origin.fail("= " + format_number(packing_tol) + " must be at most " + format_number(tolerance_to_force) +
                           " F" + why);
  if (nonlinear && f_tol > bound)
    in.rerelax_origin.fail("= " + format_number(f_tol) + (in.rerelax ? "" : preset_note) + " must be at most " +
                           format_number(tolerance_to_force) + " F" + why);
}

}  // namespace gp
