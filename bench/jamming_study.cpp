// jamming_study: random jammed packings on the way to jamming (docs/jamming.md). Runs a
// random-protocol workflow (workflows/jamming.toml) once per volume fraction, into one stage
// cache, and prints Markdown tables: per phi the jammed realisations, z_nr, Delta z = z_nr - 6
// and the pressure; phi_J from the pressure and the power laws of Delta z and p against
// phi - phi_J with bootstrap intervals (pipeline/analysis/jamming_scaling.hpp); and the
// response's length scale l*: the depth at which the realisation-to-realisation scatter of the
// rescaled azimuthal profile (r <= h, at the workflow's profile_width) falls below its mean
// (pipeline/analysis/realisation_scatter.hpp), with a bootstrap interval over realisations,
// beside the same measure of the paper run's C-series (--paper DIR: its results.h5 and
// per-realisation response files, read only).
//
// And w*: at the depth nearest --depth (default 3 d), the coarse-graining width (over the
// workflow's stress.coarse_graining) at which the same ratio falls to 1.
//
// The response length l* from the displacement field (pipeline/analysis/displacement_fluctuation.hpp):
// the distance from the source beyond which a packing's displacement response stays within its
// disorder average (the fluctuation ratio Q(r) below 1 out to L/4), per phi with a bootstrap
// interval over realisations, under the definition's variants (threshold, coarse-graining,
// shell width, r_max); the power law l* ~ Delta z^e per variant (exponent, standard error, dof,
// t test against -1, a bootstrap over realisation paths); the C-series' l* (--paper); and a PNG
// of l* against Delta z with the C-series on it (--plot FILE).
//
// The response length against each realisation's own continuum field (jamming_continuum.hpp):
// the source's force dipole, the moduli fitted to the pooled responses, E(r), l* and E at a fixed
// distance under the definition's variants, the power law per variant, and a PNG
// (--continuum-plot FILE).
//
//   jamming_study WORKFLOW --phi 0.66,0.67,... --out DIR --cache DIR [--points 3] [--depth 3]
//                 [--set KEY=VALUE ...] [--paper DIR] [--threads N] [--resamples 1000] [--plot FILE]
//                 [--continuum-plot FILE]
#include <tbb/global_control.h>

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/bootstrap.hpp"
#include "analysis/displacement_coarse_graining.hpp"
#include "analysis/displacement_fluctuation.hpp"
#include "analysis/ensemble.hpp"
#include "analysis/error.hpp"
#include "analysis/fits.hpp"
#include "analysis/jamming_scaling.hpp"
#include "analysis/realisation_scatter.hpp"
#include "jamming_common.hpp"
#include "jamming_continuum.hpp"
#include "io/file_errors.hpp"
#include "io/hdf5_file.hpp"
#include "io/packing_file.hpp"
#include "io/response_file.hpp"
#include "io/results_file.hpp"
#include "kernels/generation/random_packing.hpp"
#include "render/line_plot.hpp"
#include "run/run_outputs.hpp"
#include "run/run_workflow.hpp"

namespace {

using gp::analysis::Interval;

std::vector<double> split_numbers(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(std::stod(item));
  return out;
}

using gp::bench::interval;
using gp::bench::LengthFit;
using gp::bench::num;

// Per realisation: the rescaled azimuthal profile at each depth, r <= h, at the width `width`
// (-1: profile_width, else an index into the coarse_graining widths).
using DepthProfiles = std::vector<std::vector<double>>;  // [depth][r]

std::vector<double> within_depth(const gp::Profile1D& radial, double depth) {
  std::vector<double> v;
  for (std::size_t k = 0; k < radial.x.size(); ++k)
    if (radial.x[k] <= depth) v.push_back(radial.value[k]);
  return v;
}

DepthProfiles depth_profiles(const gp::ResponseResult& r, int width = -1) {
  DepthProfiles out;
  for (const gp::DepthMaps& d : r.runs.front().depths)
    out.push_back(within_depth(width < 0 ? d.radial : d.widths[static_cast<std::size_t>(width)].radial, d.depth));
  return out;
}

// R(w) at depth index d over the coarse-graining widths, and the width where it reaches 1.
// profiles[r][j] = realisation r's DepthProfiles at width j.
double width_where_scatter_falls(const std::vector<double>& widths, const std::vector<std::vector<DepthProfiles>>& profiles,
                                 std::size_t d, const std::vector<std::size_t>& pick, std::vector<double>* ratio_out = nullptr) {
  std::vector<double> ratio;
  for (std::size_t j = 0; j < widths.size(); ++j) {
    std::vector<std::vector<double>> at;
    for (std::size_t i : pick) at.push_back(profiles[i][j][d]);
    ratio.push_back(gp::analysis::scatter_ratio(at).ratio);
  }
  if (ratio_out) *ratio_out = ratio;
  return gp::analysis::scale_where_ratio_reaches_one(widths, ratio);
}

struct LengthScale {
  std::vector<double> depths, ratio;  // R(h) of the whole ensemble
  double l_star = NAN;
  Interval l_star_interval;
};

// l*: where R(h) falls to 1, over the realisations `pick` of `all`.
double l_star_of(const std::vector<double>& depths, const std::vector<DepthProfiles>& all,
                 const std::vector<std::size_t>& pick, std::vector<double>* ratio_out = nullptr) {
  std::vector<double> ratio;
  for (std::size_t d = 0; d < depths.size(); ++d) {
    std::vector<std::vector<double>> profiles;
    for (std::size_t i : pick) profiles.push_back(all[i][d]);
    ratio.push_back(gp::analysis::scatter_ratio(profiles).ratio);
  }
  if (ratio_out) *ratio_out = ratio;
  return gp::analysis::scale_where_ratio_reaches_one(depths, ratio);
}

LengthScale length_scale(const std::vector<double>& depths, const std::vector<DepthProfiles>& all,
                         std::size_t resamples, std::uint64_t seed) {
  LengthScale out;
  out.depths = depths;
  if (all.size() < 2) return out;
  std::vector<std::size_t> every(all.size());
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
  out.l_star = l_star_of(depths, all, every, &out.ratio);
  if (resamples > 0)
    out.l_star_interval = gp::analysis::bootstrap_intervals(all.size(), resamples, seed, 1, [&](const auto& pick) {
      try {
        return std::vector<double>{l_star_of(depths, all, pick)};
      } catch (const gp::analysis::AnalysisError&) {
        return std::vector<double>{NAN};
      }
    })[0];
  return out;
}

// w*: the coarse-graining width at which the scatter falls below the mean at depth index d,
// with a bootstrap interval over realisations; `ratio` gets R(w) of the whole ensemble.
std::pair<double, Interval> coarse_graining_length(const std::vector<double>& widths,
                                                   const std::vector<std::vector<DepthProfiles>>& profiles, std::size_t d,
                                                   std::size_t resamples, std::uint64_t seed, std::vector<double>& ratio) {
  std::vector<std::size_t> every(profiles.size());
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
  const double w = width_where_scatter_falls(widths, profiles, d, every, &ratio);
  Interval iv;
  if (resamples > 0)
    iv = gp::analysis::bootstrap_intervals(profiles.size(), resamples, seed, 1, [&](const auto& pick) {
      try {
        return std::vector<double>{width_where_scatter_falls(widths, profiles, d, pick)};
      } catch (const gp::analysis::AnalysisError&) {
        return std::vector<double>{NAN};
      }
    })[0];
  return {w, iv};
}

std::string ratio_text(const LengthScale& l) {
  std::string s;
  for (std::size_t d = 0; d < l.depths.size(); ++d) s += (d ? " " : "") + num(l.depths[d], "%.2g") + ":" + num(l.ratio[d], "%.2f");
  return s;
}

// ---- The response length l* from the displacement field ----

using gp::analysis::DisplacementSample;

// The coarse-graining widths of the displacement field (0: the particles' own displacements).
const std::vector<double> field_widths = {0.0, 0.5, 1.0};

// One choice of the definition's free parameters; the first is the headline l*.
struct Variant {
  const char* name;
  std::size_t width;  // index into field_widths
  double shell;       // dr, d
  double reach;       // r_max as a fraction of L
  double threshold;   // Q at which the response counts as continuum-like
};
const std::vector<Variant> variants = {
    {"headline: w = 0, dr = 0.5 d, r <= L/4, Q = 1", 0, 0.5, 0.25, 1.0},
    {"threshold Q = 0.75", 0, 0.5, 0.25, 0.75},
    {"threshold Q = 1.5", 0, 0.5, 0.25, 1.5},
    {"coarse-grained w = 0.5 d", 1, 0.5, 0.25, 1.0},
    {"coarse-grained w = 1 d", 2, 0.5, 0.25, 1.0},
    {"shells dr = 0.25 d", 0, 0.25, 0.25, 1.0},
    {"shells dr = 1 d", 0, 1.0, 0.25, 1.0},
    {"r <= L/3", 0, 0.5, 1.0 / 3.0, 1.0},
};
constexpr double widest_reach = 1.0 / 3.0;  // of L: the samples keep the particles within it

// A set of realisations' displacement fields: one phi, or one C-series configuration.
struct FieldSet {
  double box = 0;                                          // L, d (the same for every realisation)
  double source_reach = 0;                                 // largest source particle's distance from the origin, d
  std::vector<std::vector<DisplacementSample>> by_width;   // [field_widths index][sample]
  std::vector<std::size_t> realisation;                    // realisation number of each sample
};

// run_0's displacement (3N, d) of a response file.
std::vector<double> read_displacement(const std::filesystem::path& path) {
  try {
    H5::H5File file = gp::io::open_for_reading(path);
    std::size_t rows = 0;
    return gp::io::read_matrix(file.openGroup("/response/run_0"), "displacement", 3, &rows);
  } catch (const H5::Exception& e) {
    throw gp::io::FileError(path.string() + ": no /response/run_0/displacement (" + gp::io::hdf5_error_text(e) + ")");
  }
}

// Adds one realisation: the particles the solve moved (rattlers keep u = 0 exactly) that are
// not the source's, within widest_reach L of the source, at every width of field_widths.
void add_realisation(FieldSet& set, std::size_t realisation, const gp::RelaxedPacking& rp, const gp::ResponseResult& rr,
                     const std::vector<double>& u) {
  const gp::PeriodicBox& box = rp.packing.box;
  const std::size_t n = rp.packing.size();
  if (u.size() != 3 * n) throw std::runtime_error("a response whose displacement does not match its packing");
  if (set.by_width.empty()) {
    set.box = box.L;
    set.by_width.resize(field_widths.size());
  } else if (box.L != set.box) {
    throw std::runtime_error("realisations of one configuration in boxes of different sides");
  }
  std::vector<bool> moved(n), source(n, false);
  for (std::size_t i = 0; i < n; ++i) moved[i] = u[3 * i] != 0 || u[3 * i + 1] != 0 || u[3 * i + 2] != 0;
  for (std::size_t s : rr.sources) {
    source.at(s) = true;
    const gp::Vec3 d = box.separation(rr.origin, rp.packing.position(s));
    set.source_reach = std::max(set.source_reach, std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
  }
  std::vector<std::size_t> at;
  std::vector<double> offsets;
  for (std::size_t i = 0; i < n; ++i) {
    const gp::Vec3 d = box.separation(rr.origin, rp.packing.position(i));
    if (!moved[i] || source[i] || std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) > widest_reach * box.L) continue;
    at.push_back(i);
    offsets.insert(offsets.end(), {d.x, d.y, d.z});
  }
  for (std::size_t w = 0; w < field_widths.size(); ++w) {
    DisplacementSample s;
    s.offset = offsets;
    if (field_widths[w] == 0)
      for (std::size_t i : at) s.displacement.insert(s.displacement.end(), {u[3 * i], u[3 * i + 1], u[3 * i + 2]});
    else
      s.displacement = gp::analysis::coarse_grain_displacement(rp.packing.positions, u, moved, box.L, field_widths[w], at);
    set.by_width[w].push_back(std::move(s));
  }
  set.realisation.push_back(realisation);
}

gp::analysis::ShellGrid grid_of(const Variant& v, double box) { return {0.5, v.reach * box, v.shell}; }

// l* of variant v over the samples `pick` of a set; NaN where it is undefined.
double l_star_variant(const FieldSet& set, const Variant& v, const std::vector<std::size_t>& pick) {
  try {
    return gp::analysis::fluctuation_length(gp::analysis::radial_fluctuation(set.by_width[v.width], pick, grid_of(v, set.box)),
                                            v.threshold);
  } catch (const gp::analysis::AnalysisError&) {
    return NAN;
  }
}

std::vector<std::size_t> all_samples(const FieldSet& set) {
  std::vector<std::size_t> every(set.realisation.size());
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
  return every;
}

// Per variant: l* of the whole set, its bootstrap interval over the set's realisations, and
// where the crossing lies when it is undefined.
struct SetLengths {
  std::vector<double> l_star;
  std::vector<Interval> interval;
  std::vector<std::string> note;               // "", "> r_max" or "< first shell"
  gp::analysis::RadialFluctuation headline;    // Q(r) of the headline variant
  // Q of the headline variant in the first shell centred at least 2.25 d beyond the source's
  // particles ([2, 2.5) d for one inflated particle), inside L/4 of every box studied: the
  // fluctuation ratio at one distance, comparable across Delta z when l* is out of range.
  double q_ref = NAN;
  Interval q_ref_interval;
};

constexpr double q_ref_distance = 2.25;  // d beyond the source's particles

double q_at_reference(const gp::analysis::RadialFluctuation& f, double source_reach) {
  for (std::size_t k = 0; k < f.r.size(); ++k)
    if (f.r[k] >= source_reach + q_ref_distance - 1e-9) return std::isfinite(f.ratio[k]) ? f.ratio[k] : NAN;
  return NAN;
}

double q_ref_of(const FieldSet& set, const std::vector<std::size_t>& pick) {
  try {
    return q_at_reference(gp::analysis::radial_fluctuation(set.by_width[0], pick, grid_of(variants.front(), set.box)),
                          set.source_reach);
  } catch (const gp::analysis::AnalysisError&) {
    return NAN;
  }
}

SetLengths set_lengths(const FieldSet& set, std::size_t resamples, std::uint64_t seed) {
  SetLengths out;
  const std::vector<std::size_t> every = all_samples(set);
  if (every.size() < 2) return out;
  for (const Variant& v : variants) {
    out.l_star.push_back(l_star_variant(set, v, every));
    const gp::analysis::RadialFluctuation f = gp::analysis::radial_fluctuation(set.by_width[v.width], every, grid_of(v, set.box));
    if (&v == &variants.front()) {
      out.headline = f;
      out.q_ref = q_at_reference(f, set.source_reach);
    }
    out.note.push_back(std::isfinite(out.l_star.back()) ? "" : f.ratio.back() >= v.threshold ? "> r_max" : "< first shell");
  }
  if (resamples > 0)
    out.interval = gp::analysis::bootstrap_intervals(every.size(), resamples, seed, variants.size() + 1, [&](const auto& pick) {
      std::vector<double> l;
      for (const Variant& v : variants) l.push_back(l_star_variant(set, v, pick));
      l.push_back(q_ref_of(set, pick));
      return l;
    });
  else
    out.interval.assign(variants.size() + 1, Interval{});
  out.q_ref_interval = out.interval.back();
  out.interval.pop_back();
  return out;
}

using SetLengthsList = std::vector<SetLengths>;

std::string q_text(const gp::analysis::RadialFluctuation& f) {
  std::string s;
  for (std::size_t k = 0; k < f.r.size(); ++k) s += (k ? " " : "") + num(f.r[k], "%.3g") + ":" + num(f.ratio[k], "%.2f");
  return s.empty() ? "-" : s;
}

// The RMS of r^2 |u| per shell, sqrt(F^2 + M^2), relative to the first shell's: flat where the
// response decays as the continuum's 1 / r^2, rising where it decays more slowly.
std::string growth_text(const gp::analysis::RadialFluctuation& f) {
  std::string s;
  if (f.r.empty()) return "-";
  const double first = std::hypot(f.fluctuation[0], f.mean[0]);
  for (std::size_t k = 0; k < f.r.size(); ++k)
    s += (k ? " " : "") + num(f.r[k], "%.3g") + ":" + num(std::hypot(f.fluctuation[k], f.mean[k]) / first, "%.2f");
  return s;
}

// The plot on log axes against Delta z: l* when the headline fit exists (with the fit and a
// 1 / Delta z guide through its geometric centre), else Q at 2.25 d beyond the source; the random packings'
// and the C-series' 95 % intervals as vertical bars.
void write_length_plot(const std::filesystem::path& path, const std::vector<double>& dz, const SetLengthsList& random,
                       const LengthFit& fit, const std::vector<double>& paper_dz, const SetLengthsList& paper) {
  const bool lengths = fit.defined;
  gp::render::LinePlot plot;
  plot.title = lengths ? "Response length of the displacement field" : "Fluctuation ratio 2.25 d beyond the source";
  plot.x = {"#gDz", "", true};
  plot.y = lengths ? gp::render::AxisLabel{"l*", "d"} : gp::render::AxisLabel{"Q at 2.25 d beyond the source", "", true};
  plot.log_x = plot.log_y = true;
  auto add_points = [&](const std::vector<double>& x, const SetLengthsList& sets, const char* label, gp::render::Rgb colour,
                        gp::render::Marker marker) {
    gp::render::Series s;
    s.label = label;
    s.style.colour = colour;
    s.style.marker = marker;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      if (sets[i].l_star.empty() || !(x[i] > 0)) continue;
      const double y = lengths ? sets[i].l_star[0] : sets[i].q_ref;
      const Interval& iv = lengths ? sets[i].interval[0] : sets[i].q_ref_interval;
      if (!std::isfinite(y) || !(y > 0)) continue;
      s.x.push_back(x[i]);
      s.y.push_back(y);
      if (std::isfinite(iv.lo) && iv.lo > 0 && std::isfinite(iv.hi)) {
        gp::render::Series bar;
        bar.style = {colour, gp::render::Marker::none, false, gp::render::LineStyle::solid};
        bar.x = {x[i], x[i]};
        bar.y = {iv.lo, iv.hi};
        plot.series.push_back(bar);
      }
    }
    if (!s.x.empty()) plot.series.push_back(s);
  };
  add_points(dz, random, "random packings (95 % bootstrap)", {0, 0, 0}, gp::render::Marker::circle);
  add_points(paper_dz, paper, "C-series (paper run)", {200, 0, 0}, gp::render::Marker::square);
  if (lengths) {
    gp::bench::add_length_law(plot, dz, fit);
  }
  bool any = false;
  for (const auto& s : plot.series) any = any || (s.data && !s.label.empty());
  if (!any) {
    std::cout << "\nnothing defined to plot; " << path.string() << " not written\n";
    return;
  }
  gp::render::write_line_plot_png(path, plot, {{"Software", "greenpack bench/jamming_study"}});
  std::cout << "\nplot written to " << path.string() << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  std::string workflow, out, cache, paper, plot_path, continuum_plot;
  std::vector<double> phis;
  std::vector<std::string> sets;
  std::size_t points = 3, resamples = 1000;
  double reference_depth = 3.0;
  int threads = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--phi") phis = split_numbers(next());
    else if (a == "--out") out = next();
    else if (a == "--cache") cache = next();
    else if (a == "--points") points = std::stoul(next());
    else if (a == "--set") sets.push_back(next());
    else if (a == "--paper") paper = next();
    else if (a == "--threads") threads = std::stoi(next());
    else if (a == "--resamples") resamples = std::stoul(next());
    else if (a == "--depth") reference_depth = std::stod(next());
    else if (a == "--plot") plot_path = next();
    else if (a == "--continuum-plot") continuum_plot = next();
    else if (workflow.empty() && a.rfind("--", 0) != 0) workflow = a;
    else {
      std::cerr << "jamming_study: unknown argument " << a << '\n';
      return 2;
    }
  }
  if (workflow.empty() || phis.empty() || out.empty() || cache.empty()) {
    std::cerr << "usage: jamming_study WORKFLOW --phi P1,P2,... --out DIR --cache DIR [--points 3] [--set K=V]...\n"
                 "                     [--paper DIR] [--threads 2] [--resamples 1000] [--plot FILE] [--continuum-plot FILE]\n";
    return 2;
  }
  std::sort(phis.begin(), phis.end());
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  try {
    std::vector<gp::analysis::PhiSamples> samples;
    std::vector<LengthScale> scales;
    std::vector<std::pair<double, Interval>> widths_star;
    std::vector<FieldSet> fields;  // per phi
    SetLengthsList lengths;        // per phi
    std::vector<gp::bench::ContinuumSet> continuum_sets;  // per phi
    std::cout << "| phi | jammed | z_nr | Delta z | pressure (k/d) | relax s (mean) | R(h) at h = depth:ratio | l* (d) | l* 95 % "
                 "| R(w) at h_ref, w = width:ratio | w* (d) | w* 95 % |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    gp::Workflow first;
    for (double phi : phis) {
      char name[64];
      std::snprintf(name, sizeof name, "jamming-phi%.5f", phi);
      std::vector<std::string> o = sets;
      o.push_back("packing.phi=" + num(phi, "%.17g"));
      o.push_back(std::string("name=\"") + name + "\"");
      const gp::Workflow w = gp::parse_workflow_file(workflow, o);
      if (samples.empty()) first = w;
      const std::filesystem::path dir = std::filesystem::path(out) / name;
      const gp::RunReport report = gp::run_workflow(w, {dir, cache, true});
      gp::write_run_outputs(dir, report);
      // Realisation r in order; the jammed ones listed, the others NaN.
      const std::size_t n = w.realisations;
      gp::analysis::PhiSamples s{phi, std::vector<double>(n, NAN), std::vector<double>(n, NAN)};
      std::vector<DepthProfiles> profiles;
      std::vector<std::vector<DepthProfiles>> by_width;  // [realisation][width]
      FieldSet field;
      gp::bench::ContinuumSet continuum;
      std::vector<double> z_nr, seconds;
      const gp::ConfigSummary& c = report.results.configs.at(0);
      for (std::size_t k = 0; k < c.packing_files.size(); ++k) {
        const gp::RelaxedPacking rp = gp::io::read_packing_file(dir / c.packing_files[k], {});
        const std::uint64_t seed = rp.spec.seed;
        std::size_t r = 0;
        while (r < n && gp::realisation_seed(w.seed, 0, r) != seed) ++r;
        if (r == n) throw std::runtime_error("a packing file of no realisation of this workflow");
        s.delta_z[r] = rp.stats.z_nr - gp::z_isostatic;
        s.pressure[r] = rp.stats.pressure;
        z_nr.push_back(rp.stats.z_nr);
        seconds.push_back(rp.relax.seconds);
        if (w.respond) {
          const gp::ResponseResult rr = gp::io::read_response_summary(dir / c.response_files[k]);
          const std::vector<double> u = read_displacement(dir / c.response_files[k]);
          add_realisation(field, r, rp, rr, u);
          gp::bench::add_continuum_realisation(continuum, r, rp, rr, u);
          profiles.push_back(depth_profiles(rr));
          by_width.emplace_back();
          for (std::size_t j = 0; j < w.response.coarse_graining.size(); ++j)
            by_width.back().push_back(depth_profiles(rr, static_cast<int>(j)));
        }
      }
      samples.push_back(s);
      lengths.push_back(set_lengths(field, resamples, w.seed));
      fields.push_back(std::move(field));
      continuum_sets.push_back(std::move(continuum));
      LengthScale l;
      if (w.respond) l = length_scale(w.response.depths, profiles, resamples, w.seed);
      scales.push_back(l);
      std::vector<double> ratio_w;
      std::pair<double, Interval> wstar{NAN, {}};
      std::size_t ref = 0;
      if (w.respond && by_width.size() >= 2) {
        for (std::size_t d = 0; d < w.response.depths.size(); ++d)
          if (std::abs(w.response.depths[d] - reference_depth) < std::abs(w.response.depths[ref] - reference_depth)) ref = d;
        wstar = coarse_graining_length(w.response.coarse_graining, by_width, ref, resamples, w.seed, ratio_w);
      }
      widths_star.push_back(wstar);
      LengthScale wl;
      wl.depths = w.response.coarse_graining;
      wl.ratio = ratio_w;
      std::vector<double> dz, p;
      for (std::size_t r = 0; r < n; ++r)
        if (std::isfinite(s.pressure[r])) {
          dz.push_back(s.delta_z[r]);
          p.push_back(s.pressure[r]);
        }
      auto est = [](const std::vector<double>& v, const char* f) {
        if (v.empty()) return std::string("-");
        const gp::analysis::Estimate e = gp::analysis::ensemble_mean(v);
        return num(e.mean, f) + " +- " + num(e.error, "%.2g");
      };
      double mean_seconds = 0;
      for (double t : seconds) mean_seconds += t / static_cast<double>(seconds.size());
      std::cout << "| " << num(phi, "%.4f") << " | " << c.realisations_ok << "/" << n << " | " << est(z_nr, "%.4f")
                << " | " << est(dz, "%.4f") << " | " << est(p, "%.4g") << " | " << num(mean_seconds, "%.3g") << " | "
                << (l.ratio.empty() ? "-" : ratio_text(l)) << " | " << num(l.l_star, "%.3g") << " | "
                << interval(l.l_star_interval, "%.3g") << " | h_ref " << num(w.response.depths[ref], "%.2g") << ": "
                << (wl.ratio.empty() ? "-" : ratio_text(wl)) << " | " << num(wstar.first, "%.3g") << " | "
                << interval(wstar.second, "%.3g") << " |\n";
      std::cout.flush();
    }
    const gp::analysis::JammingScaling js = gp::analysis::fit_jamming_scaling(samples, points, resamples, first.seed);
    std::cout << "\nphi_J = " << num(js.phi_j, "%.5f") << " (95 % bootstrap " << interval(js.phi_j_interval, "%.5f")
              << ") from p = b (phi - phi_J) through the lowest " << js.phi_j_points << " phi\n\n";
    std::cout << "| law | exponent +- se (dof) | 95 % bootstrap | against | t | p-value | verdict |\n|---|---|---|---|---|---|---|\n";
    auto law = [&](const char* name, const gp::analysis::PowerLawFit& f, const Interval& iv,
                   const gp::analysis::ExponentTest& t) {
      std::cout << "| " << name << " | " << num(f.exponent, "%.3f") << " +- " << num(f.exponent_error, "%.3f") << " ("
                << f.dof << ") | " << interval(iv, "%.3f") << " | " << num(t.target, "%.2g") << " | " << num(t.t, "%.2f")
                << " | " << num(t.p_value, "%.2g") << " | " << t.verdict << " |\n";
    };
    law("Delta z ~ (phi - phi_J)^a", js.delta_z, js.delta_z_exponent, js.delta_z_half);
    law("p ~ (phi - phi_J)^b", js.pressure, js.pressure_exponent, js.pressure_one);
    std::cout << "\n| phi - phi_J | Delta z | l* (d) | l* 95 % | w* (d) | w* 95 % |\n|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < samples.size(); ++i) {
      std::vector<double> dz;
      for (double v : samples[i].delta_z)
        if (std::isfinite(v)) dz.push_back(v);
      std::cout << "| " << num(samples[i].phi - js.phi_j, "%.3g") << " | "
                << (dz.size() ? num(gp::analysis::ensemble_mean(dz).mean, "%.3f") : "-") << " | "
                << num(scales[i].l_star, "%.3g") << " | " << interval(scales[i].l_star_interval, "%.3g") << " | "
                << num(widths_star[i].first, "%.3g") << " | " << interval(widths_star[i].second, "%.3g") << " |\n";
    }
    // The response length l* of the displacement field.
    std::vector<double> dz_mean(samples.size(), NAN);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      std::vector<double> dz;
      for (double v : samples[i].delta_z)
        if (std::isfinite(v)) dz.push_back(v);
      if (!dz.empty()) dz_mean[i] = gp::analysis::ensemble_mean(dz).mean;
    }
    std::cout << "\nResponse length l* of the displacement field (" << variants.front().name
              << "; Q(r) at shell centre r:Q)\n\n| phi | Delta z | L (d) | realisations | Q(r) | l* (d) | l* 95 % | Q 2.25 d beyond the source | 95 % "
                 "| RMS r^2 |u| / first shell's |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const SetLengths& sl = lengths[i];
      std::cout << "| " << num(samples[i].phi, "%.4f") << " | " << num(dz_mean[i], "%.3f") << " | "
                << num(fields[i].box, "%.3g") << " | " << fields[i].realisation.size() << " | "
                << (sl.l_star.empty() ? "-" : q_text(sl.headline)) << " | "
                << (sl.l_star.empty() ? "-" : num(sl.l_star[0], "%.3g") + (sl.note[0].empty() ? "" : " (" + sl.note[0] + ")"))
                << " | " << (sl.l_star.empty() ? "-" : interval(sl.interval[0], "%.3g")) << " | " << num(sl.q_ref, "%.3g")
                << " | " << interval(sl.q_ref_interval, "%.3g") << " | " << growth_text(sl.headline) << " |\n";
    }
    // Per variant: l* at every phi and the power law against Delta z, with a bootstrap over
    // realisation paths (realisation r at every phi, as for the exponents above).
    std::vector<LengthFit> fits;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      std::vector<double> l;
      std::vector<Interval> iv;
      for (const SetLengths& sl : lengths) {
        l.push_back(sl.l_star.empty() ? NAN : sl.l_star[v]);
        iv.push_back(sl.l_star.empty() ? Interval{} : sl.interval[v]);
      }
      fits.push_back(gp::bench::fit_length(dz_mean, l, iv));
    }
    std::vector<std::vector<std::size_t>> sample_realisation;
    std::vector<std::vector<double>> path_delta_z;
    std::vector<std::vector<Interval>> length_intervals;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      sample_realisation.push_back(fields[i].realisation);
      path_delta_z.push_back(samples[i].delta_z);
      length_intervals.push_back(lengths[i].interval);
    }
    const std::vector<Interval> exponent_iv = gp::bench::path_exponent_intervals(
        first.realisations, resamples, first.seed, sample_realisation, path_delta_z, fits, length_intervals,
        [&](std::size_t i, std::size_t v, const std::vector<std::size_t>& pick) { return l_star_variant(fields[i], variants[v], pick); });
    std::cout << "\nl* (d) per phi under each variant of the definition, and l* = A Delta z^e (weighted by the intervals)\n\n| variant |";
    for (const auto& s : samples) std::cout << ' ' << num(s.phi, "%.3f") << " |";
    std::cout << " points | e +- se (dof) | 95 % bootstrap | t against -1 | p-value | verdict |\n|---|";
    for (std::size_t i = 0; i < samples.size(); ++i) std::cout << "---|";
    std::cout << "---|---|---|---|---|---|\n";
    for (std::size_t v = 0; v < variants.size(); ++v) {
      std::cout << "| " << variants[v].name << " |";
      for (const SetLengths& sl : lengths)
        std::cout << ' ' << (sl.l_star.empty() ? "-" : std::isfinite(sl.l_star[v]) ? num(sl.l_star[v], "%.3g") : sl.note[v]) << " |";
      const LengthFit& f = fits[v];
      if (!f.defined) {
        std::cout << ' ' << f.used.size() << " | fewer than 3 defined | - | - | - | - |\n";
        continue;
      }
      std::cout << ' ' << f.used.size() << " | " << num(f.fit.exponent, "%.3f") << " +- " << num(f.fit.exponent_error, "%.3f")
                << " (" << f.fit.dof << ") | " << interval(exponent_iv[v], "%.3f") << " | "
                << num(f.against_minus_one.t, "%.2f") << " | " << num(f.against_minus_one.p_value, "%.2g") << " | "
                << f.against_minus_one.verdict << " |\n";
    }
    if (!paper.empty()) {
      // The paper run's C-series: z_nr - 6 and l* from its per-realisation response files.
      const gp::EnsembleResults pr = gp::io::read_results_file(std::filesystem::path(paper) / "results.h5");
      std::cout << "\nPaper run (" << paper << "): the same l* from its realisations (first response run)\n\n"
                << "| config | Delta z = z_nr - 6 | realisations | R(h) at h = depth:ratio | l* (d) | l* 95 % "
                   "| R(w) at h_ref, w = width:ratio | w* (d) | w* 95 % |\n"
                   "|---|---|---|---|---|---|---|---|---|\n";
      for (const gp::ConfigSummary& c : pr.configs) {
        std::vector<DepthProfiles> profiles;
        std::vector<std::vector<DepthProfiles>> by_width;
        std::vector<double> depths, widths;
        std::string unreadable;
        for (const std::string& f : c.response_files) {
          gp::ResponseResult r;
          try {
            r = gp::io::read_response_summary(std::filesystem::path(paper) / f);
          } catch (const std::exception& e) {  // e.g. a response file of an earlier format
            unreadable = e.what();
            break;
          }
          if (depths.empty()) {
            for (const gp::DepthMaps& d : r.runs.front().depths) depths.push_back(d.depth);
            for (const gp::WidthProfiles& wp : r.runs.front().depths.front().widths) widths.push_back(wp.width);
          }
          profiles.push_back(depth_profiles(r));
          by_width.emplace_back();
          for (std::size_t j = 0; j < widths.size(); ++j) by_width.back().push_back(depth_profiles(r, static_cast<int>(j)));
        }
        if (!unreadable.empty() || profiles.size() < 2) {
          std::cout << "| " << c.name << " | " << num(c.z_nr.mean - gp::z_isostatic, "%.3f") << " | " << profiles.size()
                    << " | not measured: " << (unreadable.empty() ? "fewer than 2 responses" : unreadable)
                    << " | - | - | - | - | - |\n";
          continue;
        }
        const LengthScale l = length_scale(depths, profiles, resamples, first.seed);
        std::size_t ref = 0;
        for (std::size_t d = 0; d < depths.size(); ++d)
          if (std::abs(depths[d] - reference_depth) < std::abs(depths[ref] - reference_depth)) ref = d;
        std::vector<double> ratio_w;
        const auto wstar = coarse_graining_length(widths, by_width, ref, resamples, first.seed, ratio_w);
        LengthScale wl;
        wl.depths = widths;
        wl.ratio = ratio_w;
        std::cout << "| " << c.name << " | " << num(c.z_nr.mean - gp::z_isostatic, "%.3f") << " | " << profiles.size()
                  << " | " << (l.ratio.empty() ? "-" : ratio_text(l)) << " | " << num(l.l_star, "%.3g") << " | "
                  << interval(l.l_star_interval, "%.3g") << " | h_ref " << num(depths[ref], "%.2g") << ": "
                  << ratio_text(wl) << " | " << num(wstar.first, "%.3g") << " | " << interval(wstar.second, "%.3g")
                  << " |\n";
      }
    }
    // The C-series on the same measure (its source is the paper workflow's, read from its files).
    std::vector<double> paper_dz;
    SetLengthsList paper_lengths;
    if (!paper.empty()) {
      const std::filesystem::path pdir(paper);
      const gp::EnsembleResults pr = gp::io::read_results_file(pdir / "results.h5");
      std::cout << "\nPaper run's C-series: l* of the displacement field (" << variants.front().name
                << ")\n\n| config | Delta z = z_nr - 6 | L (d) | realisations | Q(r) | l* (d) | l* 95 % | l* (w = 1 d) | 95 % "
                   "| Q 2.25 d beyond the source | 95 % | RMS r^2 |u| / first shell's |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const gp::ConfigSummary& c : pr.configs) {
        FieldSet field;
        std::string unreadable;
        for (std::size_t k = 0; k < c.response_files.size() && k < c.packing_files.size(); ++k) {
          try {
            const gp::RelaxedPacking rp = gp::io::read_packing_file(pdir / c.packing_files[k], {});
            const gp::ResponseResult rr = gp::io::read_response_summary(pdir / c.response_files[k]);
            add_realisation(field, k, rp, rr, read_displacement(pdir / c.response_files[k]));
          } catch (const std::exception& e) {  // e.g. a response file of an earlier format
            unreadable = e.what();
            break;
          }
        }
        paper_dz.push_back(c.z_nr.mean - gp::z_isostatic);
        paper_lengths.push_back(unreadable.empty() ? set_lengths(field, resamples, first.seed) : SetLengths{});
        const SetLengths& sl = paper_lengths.back();
        std::cout << "| " << c.name << " | " << num(paper_dz.back(), "%.3f") << " | " << num(field.box, "%.3g") << " | "
                  << field.realisation.size() << " | ";
        if (sl.l_star.empty()) {
          std::cout << "not measured: " << (unreadable.empty() ? "fewer than 2 responses" : unreadable)
                    << " | - | - | - | - | - | - | - |\n";
          continue;
        }
        auto with_note = [&](std::size_t v) { return num(sl.l_star[v], "%.3g") + (sl.note[v].empty() ? "" : " (" + sl.note[v] + ")"); };
        std::cout << q_text(sl.headline) << " | " << with_note(0) << " | " << interval(sl.interval[0], "%.3g") << " | "
                  << with_note(4) << " | " << interval(sl.interval[4], "%.3g") << " | " << num(sl.q_ref, "%.3g") << " | "
                  << interval(sl.q_ref_interval, "%.3g") << " | " << growth_text(sl.headline) << " |\n";
        std::cout.flush();
      }
    }
    if (!plot_path.empty()) write_length_plot(plot_path, dz_mean, lengths, fits.front(), paper_dz, paper_lengths);
    // The response length against each realisation's own continuum field (random packings
    // only: a cubic crystal's continuum is not isotropic).
    std::vector<double> q_ref;
    std::vector<Interval> q_ref_interval;
    for (const SetLengths& sl : lengths) {
      q_ref.push_back(sl.q_ref);
      q_ref_interval.push_back(sl.q_ref_interval);
    }
    std::vector<std::vector<double>> delta_z_each;
    for (const auto& s : samples) delta_z_each.push_back(s.delta_z);
    gp::bench::print_continuum_study(std::cout, phis, dz_mean, delta_z_each, continuum_sets, first.realisations, resamples,
                                     first.seed, q_ref, q_ref_interval, continuum_plot);
  } catch (const std::exception& e) {
    std::cerr << "jamming_study: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
