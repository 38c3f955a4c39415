#pragma once
// The accuracy presets of a workflow (`accuracy = "fast" | "default" | "reference"`, or
// `greenpack run --accuracy`; workflows/README.md): the response solvers' settings, measured
// by bench/accuracy_study (docs/performance.md, "Accuracy against time"). A preset only
// supplies fallbacks: a key set explicitly in the workflow (or by --set) wins over it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gp {

struct AccuracyPreset {
  double cg_tol = 0;          // perturb.cg_tol: relative residual of the linear solve
  bool precondition = true;   // perturb.precondition: block-Jacobi CG
  double f_tol = 0;           // perturb.f_tol: FIRE re-relaxation tolerance, k d
  double skin = 0;            // relax.skin: neighbour-list skin, d (relax and response)
};

// The preset of that name; nullopt for any other name.
std::optional<AccuracyPreset> accuracy_preset(std::string_view name);

// The preset names, for messages and the command line's check.
std::vector<std::string> accuracy_names();

}  // namespace gp
