#pragma once
// The isotropic-elastic model curves a central cut is compared with (Fig. 7 and the boussinesq
// family), rescaled like the cut: sigma h^2 / F. Each model is one entry, so a further model
// (the centre of dilatation with a free amplitude) is one more line in isotropic_models.
#include <string>
#include <vector>

namespace gp::figures::detail {

struct ModelCurve {
  std::string label;              // legend entry
  std::vector<double> rescaled;   // sigma h^2 / F at the given x
};

// At in-plane positions x (d) on the plane at depth h (d) below a source of force F (k d):
// Boussinesq's point load on an isotropic half space, amplitude F (analysis/boussinesq.hpp).
std::vector<ModelCurve> isotropic_models(const std::vector<double>& x, double h, double force);

}  // namespace gp::figures::detail
