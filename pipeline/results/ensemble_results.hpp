#pragma once
// What a workflow run produces, in memory: per configuration the contact statistics over
// realisations and, per (method, delta_d), the ensemble-mean maps and profiles with their
// standard errors and the fits. `greenpack run` fills it, io/results_file writes and reads it
// (DIR/results.h5), and the figures are drawn from it.
//
// Units: lengths in d, stress in k/d, forces in k d. Rescaled profiles are sigma h^2 / F.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/coordination_table.hpp"
#include "analysis/convection_wave_fit.hpp"
#include "analysis/ensemble.hpp"
#include "analysis/fits.hpp"
#include "analysis/profile.hpp"
#include "kernels/stress/stress_maps.hpp"

namespace gp {

// Ensemble mean of a map (pixel-wise over realisations, NaN where every realisation is empty)
// and the standard error per pixel (NaN with one realisation).
struct MeanMap {
  StressMap mean;
  std::vector<double> error;
};

// Peak features of a (mean) central cut, analysis/peaks.hpp.
struct CutFeatures {
  std::string shape;                 // "single", "double", or "undetermined" (with `note`)
  std::vector<double> peak_x, peak_height, peak_fwhm;
  double width = NAN;                // W
  double delta_r_peak = NAN;         // x_+ - x_-, NaN unless double
  std::string note;
};

struct DepthSummary {
  double depth = 0;                  // h
  MeanMap map;                       // six-face mean map, sigma (not rescaled)
  analysis::Profile cut;             // central cut, rescaled, mean +- standard error
  analysis::Profile radial;          // azimuthal mean, rescaled, mean +- standard error
  CutFeatures features;              // of the mean cut
  std::size_t double_peaked = 0;     // realisations whose own cut is double-peaked (fit stage)
  std::optional<analysis::CwFit> cw; // per-depth convection-wave fit of the mean cut
  double boussinesq_l2 = NAN;        // relative L2 distance of the mean cut from Boussinesq
  double boussinesq_peak_ratio = NAN;
};

struct ResponseSummary {             // one (config, method, delta_d)
  std::string method;                // "linear" | "nonlinear"
  double delta_d = 0, force = 0;     // F = k delta_d / 2
  std::size_t realisations = 0;      // that entered the means
  std::vector<DepthSummary> depths;
  MeanMap side;                      // side view, sigma
  std::optional<analysis::CwFit> cw_global;          // c', omega shared over depths
  std::optional<analysis::PowerLawFit> width_power;  // W(h) = A h^p (double-peaked depths)
  std::optional<analysis::PowerLawFit> separation_power;  // Delta r(h)
  std::optional<analysis::LineFit> width_line, separation_line;
  std::size_t contacts_broken = 0, contacts_made = 0; // summed over realisations
  double solver_seconds = 0;         // mean per realisation
  double solver_iterations = 0;      // mean per realisation
};

struct ConfigSummary {
  std::string name;                  // e.g. "C2"
  std::size_t removed = 0;           // M
  std::size_t realisations_ok = 0, realisations_failed = 0;
  analysis::Estimate z, z_nr, f_av, rattlers, relax_seconds;
  std::vector<std::string> packing_files;   // per realisation, relative to the run directory
  std::vector<std::string> response_files;  // likewise (empty when no response was asked)
  std::vector<ResponseSummary> responses;
};

struct EnsembleResults {
  std::string workflow_name;
  std::string workflow_text;         // the TOML as run
  int cells = 0;
  double phi = 0, k = 0;
  std::vector<ConfigSummary> configs;
  std::vector<analysis::CoordinationRow> table;      // Table 1 form
  std::map<std::string, double> stage_seconds;       // wall time summed per stage
  std::vector<std::string> failures;                 // "relax (C2, realisation 3, seed 17): ..."
};

}  // namespace gp
