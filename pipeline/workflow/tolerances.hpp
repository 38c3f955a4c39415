#pragma once
// The FIRE tolerances of a response: one rule for `greenpack run` and `greenpack respond`, and
// their bound by the source force (workflows/README.md, "Accuracy presets").
//
// Rule: the re-relaxation tolerance perturb.f_tol (`respond --f-tol`) is used as given; else
// it is the preset's when the nonlinear method runs; a linear-only response keeps the packing's
// f_tol, with which the perturb stage only checks that the packing is relaxed. The
// re-relaxation starts from the packing, so its tolerance may not be tighter than the
// packing's (the stage would refuse the packing as not relaxed).
//
// Bound: the response to an inflation delta_d is driven by the source force F = k delta_d / 2,
// a force source's by its force F (perturb.force).
// A relaxation stopped at max|F| < f_tol leaves residual forces up to f_tol, so every tolerance
// that shapes the response, the packing's f_tol and (nonlinear) perturb.f_tol, must be at most
// tolerance_to_force * F for the smallest amplitude. The tolerances are absolute forces: with
// packing.k != 1 they must be scaled with k (docs/protocol.md's 1e-13 becomes 1e-13 k).
#include <optional>
#include <string>

#include "workflow/accuracy.hpp"
#include "workflow/parameters.hpp"

namespace gp {

inline constexpr double tolerance_to_force = 1e-3;

struct ToleranceInputs {
  std::optional<double> rerelax;  // perturb.f_tol as given, if it was
  Origin rerelax_origin;          // where it was given (or where its default applies)
  Origin packing_origin;          // of the packing's f_tol: relax.f_tol, or the packing file
  std::string packing_label;      // the packing's f_tol in a sentence: "relax.f_tol", "the packing's f_tol"
};

// Sets w.response.fire.f_tol by the rule from w.packing.fire.f_tol (the packing's), w.accuracy's
// preset and w.response.methods, then checks both tolerances against the source force of
// w.packing.k and the smallest of w.response.amplitudes(). Throws WorkflowError naming the key, the
// values and the bound.
void resolve_response_tolerances(Workflow& w, const AccuracyPreset& preset, const ToleranceInputs& in);

}  // namespace gp
