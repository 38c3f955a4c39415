#include "stages/fit_stage.hpp"

#include <cmath>
#include <string>

#include "analysis/peaks.hpp"

namespace gp {
namespace {

// The sampled points of a cut (a point no particle reached is NaN).
analysis::Profile to_analysis(const Profile1D& p) {
  analysis::Profile out;
  for (std::size_t i = 0; i < p.x.size(); ++i)
    if (std::isfinite(p.value[i])) {
      out.x.push_back(p.x[i]);
      out.value.push_back(p.value[i]);
    }
  return out;
}

}  // namespace

CutFeatures profile_features(const analysis::Profile& cut, double h, double baseline) {
  CutFeatures f;
  f.baseline = baseline;
  try {
    const analysis::PeakAnalysis pa = analysis::analyse_peaks(cut, h, baseline);
    f.shape = std::string(analysis::to_string(pa.shape));
    f.axis_distance = pa.axis_distance;
    for (const auto& pk : pa.maxima) {
      f.peak_x.push_back(pk.x);
      f.peak_height.push_back(pk.height);
      f.peak_fwhm.push_back(pk.fwhm);
    }
    f.width = pa.width;
    if (pa.dip) {
      f.dip_x = pa.dip->x;
      f.dip_height = pa.dip->height;
      f.delta_r_peak = pa.separation();
    }
    f.note = pa.note;
  } catch (const analysis::AnalysisError& e) {
    f.note = e.what();
  }
  return f;
}

CutFeatures cut_features(const DepthMaps& d, const Profile1D& cut, double force, Baseline baseline) {
  const double b = baseline == Baseline::global ? d.background * d.depth * d.depth / force : 0.0;
  return profile_features(to_analysis(cut), d.depth, b);
}

std::vector<std::vector<CutFeatures>> fit_response(const ResponseResult& response, Baseline baseline) {
  std::vector<std::vector<CutFeatures>> out;
  for (const ResponseRun& run : response.runs) {
    std::vector<CutFeatures> per_depth;
    for (const DepthMaps& d : run.depths) per_depth.push_back(cut_features(d, d.cut, run.force, baseline));
    out.push_back(std::move(per_depth));
  }
  return out;
}

}  // namespace gp
