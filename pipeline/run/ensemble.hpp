#pragma once
// The ensemble stage: joins the realisations of each configuration into means with standard
// errors and analyses the mean profiles (docs/analysis.md): peak shapes above the background,
// W(h) and Delta r(h) with their significance, convection-wave fits on an equal footing,
// Boussinesq and centre of dilatation with free amplitudes, the sensitivity to the
// coarse-graining width and the baseline, and bootstrap intervals. Responses outside the
// linear regime are left out unless the workflow includes them. Realisations enter in
// (config, index) order, so the result does not depend on the order in which the graph
// finished them; the bootstrap is seeded, so it is reproducible too.
#include <vector>

#include "run/realisation.hpp"
#include "workflow/workflow.hpp"

namespace gp {

// Peak features of one realisation's central cut at `depth` (its headline cut, or one of its
// coarse-graining widths; analysis/peaks.hpp), above the depth's background when the baseline
// is global.
CutFeatures cut_features(const DepthMaps& depth, const Profile1D& cut, double force, Baseline baseline);

// The linear-regime gate (docs/analysis.md, "Linear regime"): a response is outside the linear
// regime when a contact breaks or forms (re-relaxation, or the linear solution's own
// prediction) or, when both methods ran, the nonlinear central cuts differ from the linear
// ones by more than linear_regime_multiple delta_d.
inline constexpr double linear_regime_multiple = 20.0;
bool outside_linear_regime(const ResponseRun& run);

// The threshold variants of the shape sensitivity: each of PeakOptions' three thresholds moved
// down and up with the others at their defaults (docs/analysis.md, "Peak shapes").
struct ShapeVariant {
  std::string name;  // e.g. "axis_fraction=0.15"
  analysis::PeakOptions options;
};
const std::vector<ShapeVariant>& shape_threshold_variants();

EnsembleResults summarise(const Workflow& workflow, std::vector<RealisationPtr> realisations,
                          const std::filesystem::path& run_dir);

}  // namespace gp
