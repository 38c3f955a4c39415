#pragma once
// What a workflow run produces, in memory: per configuration the contact statistics over
// realisations and, per (method, delta_d), the ensemble-mean maps and profiles with their
// standard errors and the fits. `greenpack run` fills it, io/results_file writes and reads it
// (DIR/results.h5), and the figures are drawn from it.
//
// Units: lengths in d, stress in k/d, forces in k d. Rescaled profiles are sigma h^2 / F.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/amplitude_fit.hpp"
#include "analysis/bootstrap.hpp"
#include "analysis/coordination_table.hpp"
#include "analysis/convection_wave_fit.hpp"
#include "analysis/ensemble.hpp"
#include "analysis/fits.hpp"
#include "analysis/peaks.hpp"
#include "analysis/profile.hpp"
#include "kernels/stress/plane_sum_rule.hpp"
#include "kernels/stress/stress_maps.hpp"
#include "results/analysis_settings.hpp"

namespace gp {

// Ensemble mean of a map (pixel-wise over realisations, NaN where every realisation is empty)
// and the standard error per pixel (NaN with one realisation).
struct MeanMap {
  StressMap mean;
  std::vector<double> error;
};

// Peak features of a central cut in the paper's sense (analysis/peaks.hpp), rescaled units
// (sigma h^2 / F) for heights, d for positions and widths.
struct CutFeatures {
  std::string shape;                 // "single", "double", "one-sided", "irregular"; empty when the
                                     // cut could not be analysed (then `note` says why)
  std::vector<double> peak_x, peak_height, peak_fwhm;  // resolved maxima, ascending x; heights above
                                     // the baseline; fwhm NaN unless single or double
  double width = NAN;                // W (single or double)
  double delta_r_peak = NAN;         // x_+ - x_-, NaN unless double
  double dip_x = NAN, dip_height = NAN;  // the dip between x_- and x_+ (double), above the baseline
  double baseline = NAN;             // subtracted before measuring (0 for baseline "none")
  double axis_distance = NAN;        // "near the axis": axis_fraction h, d
  std::string note;
};

// The features of one response for one analysis choice: coarse-graining width and baseline.
struct FeatureSet {
  double width = 0;                  // w, d
  std::string baseline;              // "global" | "none"
  std::vector<CutFeatures> depths;   // of the ensemble-mean cut at each depth
  std::optional<analysis::CwFit> cw_global;               // c', omega shared over depths
  std::optional<analysis::PowerLawFit> width_power;       // W(h) = A h^p, double-peaked depths
  std::optional<analysis::PowerLawFit> separation_power;  // Delta r(h)
};

// Named bootstrap intervals (analysis/bootstrap.hpp), e.g. "W", "c_prime".
using Intervals = std::map<std::string, analysis::Interval>;

struct DepthSummary {
  double depth = 0;                  // h
  MeanMap map;                       // six-face mean map, sigma (not rescaled)
  analysis::Profile cut;             // true-position central cut at the headline width, rescaled,
                                     // mean +- standard error
  analysis::Profile radial;          // true-position azimuthal profile, rescaled, mean +- error
  analysis::Estimate background;     // uniform finite-box background, k/d
  CutFeatures features;              // of the mean cut (headline width and baseline)
  // The mean cut's shape when one threshold is moved (shape_threshold_variants), by the
  // variant's name, e.g. "dip_fraction=0.2": the sensitivity of the shape word.
  std::map<std::string, std::string> shape_sensitivity;
  std::vector<std::string> realisation_shapes;  // each realisation's own cut, in order
  std::size_t double_peaked = 0;     // how many of them are "double"
  std::optional<analysis::CwFit> cw; // per-depth convection-wave fit of the mean cut
  bool cw_well_determined = false;   // converged, bounded errors, double, linear regime
  double cw_peak_x = NAN;            // c' h of the global fit, d
  double measured_peak_x = NAN;      // (x_+ - x_-) / 2 (double) or |x| of the highest maximum, d
  bool cw_peaks_missed = false;      // |c' h - measured| > cw_peak_tolerance h
  analysis::AmplitudeFit boussinesq; // free amplitude, in units of F
  analysis::AmplitudeFit dilatation; // centre of dilatation, strength M in units of F d
  Intervals intervals;               // bootstrap: W, delta_r_peak, x_minus, x_plus, background
};

struct ResponseSummary {             // one (config, method, delta_d)
  std::string method;                // "linear" | "nonlinear"
  double delta_d = 0, force = 0;     // F = k delta_d / 2
  std::size_t realisations = 0;      // that entered the means and verdicts
  std::size_t realisations_nonlinear = 0;  // outside the linear regime (left out unless included)
  bool nonlinear_regime = false;     // every realisation nonlinear: means over all, verdicts void
  std::vector<PlaneSumRule> sum_rule;  // per realisation used, in order
  double linear_difference = NAN;    // worst over the realisations used (both methods ran)
  std::vector<DepthSummary> depths;
  MeanMap side;                      // side view, sigma
  std::optional<analysis::CwFit> cw_global;          // equal footing, double-peaked depths (>= 3)
  bool cw_global_well_determined = false;            // and in the linear regime
  std::optional<analysis::CwFit> cw_global_previous; // the earlier weighting, for comparison
  std::optional<analysis::PowerLawFit> width_power;  // W(h) = A h^p (double-peaked depths)
  std::optional<analysis::PowerLawFit> separation_power;  // Delta r(h)
  std::optional<analysis::LineFit> width_line, separation_line;
  std::vector<FeatureSet> sensitivity;  // every coarse_graining width x baseline
  Intervals intervals;               // bootstrap: c_prime, omega, W_exponent, delta_r_exponent
  std::size_t contacts_broken = 0, contacts_made = 0; // summed over all realisations
  double solver_seconds = 0;         // mean per realisation
  double solver_iterations = 0;      // mean per realisation
};

struct ConfigSummary {
  std::string name;                  // e.g. "C2"
  std::size_t removed = 0;           // M
  std::size_t realisations_ok = 0, realisations_failed = 0;
  analysis::Estimate z, z_nr, f_av, rattlers, relax_seconds;
  analysis::Estimate pressure;       // k/d; in summary.json (with delta_z = z_nr - 6), not results.h5
  std::vector<std::string> packing_files;   // per realisation, relative to the run directory (io/results_file.hpp)
  std::vector<std::string> response_files;  // likewise (empty when no response was asked)
  std::vector<std::uint64_t> seeds;         // likewise: each realisation's packing seed (empty in
                                            // files written before the index)
  std::vector<ResponseSummary> responses;
};

// The analysis choices a results file was made with.
struct AnalysisRecord {
  AnalysisSettings settings;
  double profile_width = 0;              // headline coarse-graining width, d
  std::vector<double> coarse_graining;   // the sensitivity widths, d
  analysis::PeakOptions peaks;           // shape thresholds
};

// A global CW fit's peaks c' h miss the measured ones when they differ by more than this
// fraction of h at some depth (docs/analysis.md, "Fits").
inline constexpr double cw_peak_tolerance = 0.15;

struct EnsembleResults {
  std::string workflow_name;
  std::string workflow_text;         // the TOML as run
  int cells = 0;
  double phi = 0, k = 0;
  AnalysisRecord analysis;
  std::vector<ConfigSummary> configs;
  std::vector<analysis::CoordinationRow> table;      // Table 1 form
  std::map<std::string, double> stage_seconds;       // wall time summed per stage
  std::vector<std::string> failures;                 // "relax (C2, realisation 3, seed 17): ..."
  // The stage cache the run used (absolute): where a moved results folder finds the packing and
  // response files its relative paths no longer reach (io/results_file.hpp). Empty: unknown.
  std::string cache_dir;
};

}  // namespace gp
