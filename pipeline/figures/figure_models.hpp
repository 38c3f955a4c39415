#pragma once
// The isotropic-elastic model curves a central cut is compared with (Fig. 7 and the boussinesq
// family), rescaled like the cut: sigma h^2 / F. Each model is one entry, in this order:
//   1. Boussinesq's point load with amplitude F, the paper's comparison;
//   2. Boussinesq with the amplitude A fitted to the cut (the summary's `boussinesq`, A / F);
//   3. the centre of dilatation with the strength M fitted to the cut (the summary's
//      `dilatation`, M / F in d).
// The fits were made on the cut above the depth's baseline (the uniform finite-box background
// of PROTOCOL "Plane sum rule", 0 for baseline "none"), so the fitted curves are drawn on that
// baseline: baseline + A m(x) (the page metadata gives the baseline; the legend, kept within
// the 8 cm width, only the amplitudes). A fit the summary does not hold (NaN amplitude) is left out.
#include <string>
#include <vector>

#include "results/ensemble_results.hpp"

namespace gp::figures::detail {

enum class Model { boussinesq_at_force, boussinesq_fitted, dilatation_fitted };

struct ModelCurve {
  Model model;
  std::string label;              // legend entry, naming the amplitude the curve uses
  std::vector<double> rescaled;   // sigma h^2 / F at the given x
};

// At in-plane positions x (d) on the plane at depth d.depth (d) below a source of force F (k d);
// the fitted amplitudes and the baseline (rescaled units) are those of d.
std::vector<ModelCurve> isotropic_models(const std::vector<double>& x, const DepthSummary& d, double force);

}  // namespace gp::figures::detail
