#include "figures/figure_feature_errors.hpp"

#include <cmath>
#include <stdexcept>

#include "analysis/ensemble.hpp"
#include "io/response_file.hpp"
#include "stages/fit_stage.hpp"

namespace gp::figures::detail {

const FeatureErrors& FeatureErrorCache::get(const ConfigSummary& c, const ResponseSummary& r) {
  if (const auto it = errors_.find(&r); it != errors_.end()) return it->second;
  // Per response of c, per depth: the realisations' W and Delta r_peak where double-peaked.
  std::vector<std::vector<std::vector<double>>> w(c.responses.size()), s(c.responses.size());
  for (std::size_t j = 0; j < c.responses.size(); ++j) {
    w[j].resize(c.responses[j].depths.size());
    s[j].resize(c.responses[j].depths.size());
  }
  for (const std::string& file : c.response_files) {
    const ResponseResult rr = io::read_response_cuts(run_dir_ / file);
    ++files_read_;
    for (const ResponseRun& run : rr.runs)
      for (std::size_t j = 0; j < c.responses.size(); ++j) {
        const ResponseSummary& summary = c.responses[j];
        if (to_string(run.method) != summary.method || run.delta_d != summary.delta_d) continue;
        for (std::size_t k = 0; k < summary.depths.size() && k < run.depths.size(); ++k) {
          // Above the same baseline as the mean cut's features (0 exactly means baseline "none").
          const Baseline baseline = summary.depths[k].features.baseline == 0 ? Baseline::none : Baseline::global;
          const CutFeatures f = cut_features(run.depths[k], run.depths[k].cut, run.force, baseline);
          if (f.shape != "double") continue;
          w[j][k].push_back(f.width);
          s[j][k].push_back(f.delta_r_peak);
        }
      }
  }
  const auto se = [](const std::vector<double>& v) { return v.size() >= 2 ? analysis::ensemble_mean(v).error : NAN; };
  for (std::size_t j = 0; j < c.responses.size(); ++j) {
    FeatureErrors e;
    for (std::size_t k = 0; k < w[j].size(); ++k) {
      e.width.push_back(se(w[j][k]));
      e.separation.push_back(se(s[j][k]));
    }
    errors_[&c.responses[j]] = std::move(e);
  }
  const auto it = errors_.find(&r);
  if (it == errors_.end()) throw std::invalid_argument("feature errors: the response is not one of " + c.name + "'s");
  return it->second;
}

}  // namespace gp::figures::detail
