#pragma once
// The fit stage: the peak features of each realisation's central cuts (analysis/peaks.hpp,
// docs/analysis.md "Peak shapes"), above the depth's background when the baseline is global.
// The ensemble stage (stages/ensemble_stage.hpp) measures the mean cuts the same way.
#include <vector>

#include "analysis/profile.hpp"
#include "results/analysis_settings.hpp"
#include "results/ensemble_results.hpp"
#include "stages/response_stage.hpp"

namespace gp {

// Peak features of a rescaled cut (sigma h^2 / F) at depth h, heights above `baseline`
// (rescaled units). An analysis that fails is recorded in the features' note, not thrown.
CutFeatures profile_features(const analysis::Profile& cut, double h, double baseline);

// Peak features of one realisation's central cut at `depth` (its headline cut, or one of its
// coarse-graining widths), above the depth's background when the baseline is global.
CutFeatures cut_features(const DepthMaps& depth, const Profile1D& cut, double force, Baseline baseline);

// The stage: per run, per depth, the features of the headline cut.
std::vector<std::vector<CutFeatures>> fit_response(const ResponseResult& response, Baseline baseline);

}  // namespace gp
