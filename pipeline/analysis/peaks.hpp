#pragma once
// Peak analysis of a sampled central cut sigma(x) (x in d, signed distance from the source axis;
// the rescaled form sigma h^2 / F or sigma itself): the paper's peak shapes, the peak separation
// Delta r_peak = x_+ - x_- and the width W (Fig. 4), measured above a baseline (the uniform
// finite-box background, docs/analysis.md "Background").
//
// Definitions (docs/analysis.md, "Peak shapes", has the reasoning and the sensitivity):
// - Heights are measured above the baseline b: y = sigma - b. H is the largest y.
// - A maximum is an interior sample (or run of equal samples) higher than both neighbours; end
//   samples never are (a peak cut off by the profile's end is not resolved).
// - Significant maxima have y >= comparable_fraction H. Taken in order of height, one is
//   resolved when the profile dips between it and every higher resolved maximum to at least
//   dip_fraction of its own height below it (the lower of the two): noise wiggles on a peak are
//   not peaks.
// - Shape, from the resolved maxima R (positions refined by the parabola through a maximum and
//   its neighbours):
//     "single"     every maximum of R within axis_fraction h of the axis (one lobe on the
//                  axis; a split of it finer than that is not a second peak), measured from
//                  its highest maximum;
//     "double"     R is two maxima x_- < 0 < x_+, not both near the axis (comparable heights
//                  and a dip between them, by construction of R);
//     "one-sided"  every maximum of R on one side of the axis, and not single (one off-axis
//                  maximum, or two or more on the same side);
//     "irregular"  anything else (maxima on both sides with a third one, or one on the axis).
// - FWHM (single and double only): each half-height crossing (y = y_peak / 2) is the linear
//   interpolation between the last sample at or above half height and the first below it,
//   walking out from the peak. For a double peak whose dip stays above half height, the inner
//   crossing does not exist: the inner edge is put at the dip and the width is twice the outer
//   half-width (inner_edge_at_dip). A peak whose outer side never falls to half height within
//   the profile has no FWHM (NaN, with a note).
// - W = mean FWHM of x_- and x_+ (double), the FWHM (single), NaN otherwise.
// Throws AnalysisError for fewer than 5 samples, non-finite samples, h <= 0, no sample above the
// baseline, or no interior maximum: such a profile is a flagged result, never a number.
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/profile.hpp"

namespace gp::analysis {

struct PeakOptions {
  double axis_fraction = 0.25;       // "near the axis": |x| <= axis_fraction h, in (0, 1)
  double comparable_fraction = 0.5;  // significant / comparable: y >= this H, in (0, 1]
  double dip_fraction = 0.10;        // resolving dip, fraction of the lower height, in (0, 1)
};

enum class PeakShape { single, double_peak, one_sided, irregular };

// "single", "double", "one-sided", "irregular".
std::string_view to_string(PeakShape shape);

struct Peak {
  double x = 0.0;       // refined position, d
  double height = 0.0;  // refined height above the baseline, unit of the profile
  double left = NAN;    // left half-height crossing, d (the dip position if it is the inner edge)
  double right = NAN;   // right half-height crossing, d (likewise)
  double fwhm = NAN;    // right - left, or twice the outer half-width when inner_edge_at_dip
  bool inner_edge_at_dip = false;
};

struct Dip {
  double x = 0.0;       // refined position of the minimum between x_- and x_+, d
  double height = 0.0;  // refined value there above the baseline
};

struct PeakAnalysis {
  PeakShape shape = PeakShape::irregular;
  std::vector<Peak> maxima;  // the resolved maxima, ascending x (single: its highest; double: x_-, x_+)
  std::optional<Dip> dip;    // double only
  double baseline = 0.0;     // b, subtracted, unit of the profile
  double axis_distance = 0;  // axis_fraction h, d
  double width = NAN;        // W, d (single or double)
  std::string note;          // why W is missing, if it is

  // Delta r_peak = x_+ - x_- in d; throws AnalysisError unless the shape is double.
  double separation() const;
};

// h: the depth of the cut (d, > 0), which sets the near-axis distance.
PeakAnalysis analyse_peaks(const Profile& profile, double h, double baseline, const PeakOptions& options = {});

}  // namespace gp::analysis
