#pragma once
// jamming_study's response length against each realisation's own continuum response
// (docs/jamming.md, "The response length against the source's own continuum field"): per
// realisation the force dipole D of its inflation's first-order load g, the periodic continuum
// field of D (pipeline/analysis/dipole_continuum.hpp), and per phi the compliances fitted over
// the pooled realisations, E(r), l* and E at a fixed distance under the definition's variants
// (pipeline/analysis/continuum_deviation.hpp), with bootstrap intervals over realisations.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/bootstrap.hpp"
#include "analysis/continuum_deviation.hpp"
#include "analysis/dipole_continuum.hpp"
#include "stages/packing_stages.hpp"
#include "stages/response_stage.hpp"

namespace gp::bench {

// The spreads w of the continuum field (d): the first is the headline's.
inline const std::vector<double> spread_widths = {0.3, 0.5};

// One phi's realisations.
struct ContinuumSet {
  double box = 0;           // L, d
  double source_reach = 0;  // largest source particle's distance from the source's centre, d
  double delta_d = 0;       // the responses' amplitude, d
  std::vector<std::vector<analysis::ContinuumSample>> by_width;  // [spread_widths index][sample]
  std::vector<std::size_t> realisation;                          // realisation number of each sample
  std::vector<analysis::Dipole> dipole;                          // D of each sample, k d^2
};

// Adds a realisation: the first response run's displacement u (3N, d) and amplitude, the force
// dipole of its first-order load (the response kernels' source_force of the inflated particles,
// times delta_d) and the mean-free continuum fields at every non-rattler, kept for the
// particles outside the source within L/2 of it. Throws std::invalid_argument for a source
// that is not an inflation (a point force's leading term is not a dipole) or a response of
// another packing.
void add_continuum_realisation(ContinuumSet& set, std::size_t realisation, const RelaxedPacking& rp,
                               const ResponseResult& rr, const std::vector<double>& u);

// The measure of one phi: the headline E(r) and, per variant, l* and E at the reference
// distance with their intervals; the headline's moduli with theirs.
struct ContinuumLengths {
  analysis::ContinuumDeviation headline;
  analysis::Compliances compliances;
  analysis::ElasticModuli moduli;
  std::vector<analysis::Interval> moduli_interval;  // G, B, nu, G / B
  std::vector<double> l_star, e_ref;                // per variant
  std::vector<std::string> note;                    // per variant: "", "> r_max" or "< first shell"
  std::vector<analysis::Interval> l_star_interval, e_ref_interval;
  std::vector<double> e_ref_each;                   // the headline's E at the reference distance per realisation
  std::string failure;                              // why nothing is measured, if so
};

// Every variant's l* over the samples `pick` of a set (the bootstrap over paths calls it).
double continuum_length(const ContinuumSet& set, std::size_t variant, const std::vector<std::size_t>& pick);
std::size_t continuum_variants();

ContinuumLengths continuum_lengths(const ContinuumSet& set, std::size_t resamples, std::uint64_t seed);

// The tables of docs/jamming.md for every phi, the power law per variant, and (plot not empty)
// the figure: l* against Delta z when the headline's power law is defined, else E at the
// reference distance, beside the fluctuation ratio Q at the same distance (q_ref, q_ref_interval).
void print_continuum_study(std::ostream& out, const std::vector<double>& phi, const std::vector<double>& delta_z,
                           const std::vector<std::vector<double>>& delta_z_each, const std::vector<ContinuumSet>& sets,
                           std::size_t paths, std::size_t resamples, std::uint64_t seed, const std::vector<double>& q_ref,
                           const std::vector<analysis::Interval>& q_ref_interval, const std::filesystem::path& plot);

}  // namespace gp::bench
