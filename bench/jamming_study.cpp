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
//   jamming_study WORKFLOW --phi 0.66,0.67,... --out DIR --cache DIR [--points 3] [--depth 3]
//                 [--set KEY=VALUE ...] [--paper DIR] [--threads N] [--resamples 1000]
#include <tbb/global_control.h>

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
#include "analysis/ensemble.hpp"
#include "analysis/jamming_scaling.hpp"
#include "analysis/realisation_scatter.hpp"
#include "io/packing_file.hpp"
#include "io/response_file.hpp"
#include "io/results_file.hpp"
#include "kernels/generation/random_packing.hpp"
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

std::string num(double v, const char* format = "%.4g") {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string interval(const Interval& iv, const char* format = "%.4g") {
  return std::isfinite(iv.lo) ? "[" + num(iv.lo, format) + ", " + num(iv.hi, format) + "]" : "-";
}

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

}  // namespace

int main(int argc, char** argv) {
  std::string workflow, out, cache, paper;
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
    else if (workflow.empty() && a.rfind("--", 0) != 0) workflow = a;
    else {
      std::cerr << "jamming_study: unknown argument " << a << '\n';
      return 2;
    }
  }
  if (workflow.empty() || phis.empty() || out.empty() || cache.empty()) {
    std::cerr << "usage: jamming_study WORKFLOW --phi P1,P2,... --out DIR --cache DIR [--points 3] [--set K=V]...\n"
                 "                     [--paper DIR] [--threads 2] [--resamples 1000]\n";
    return 2;
  }
  std::sort(phis.begin(), phis.end());
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  try {
    std::vector<gp::analysis::PhiSamples> samples;
    std::vector<LengthScale> scales;
    std::vector<std::pair<double, Interval>> widths_star;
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
          profiles.push_back(depth_profiles(rr));
          by_width.emplace_back();
          for (std::size_t j = 0; j < w.response.coarse_graining.size(); ++j)
            by_width.back().push_back(depth_profiles(rr, static_cast<int>(j)));
        }
      }
      samples.push_back(s);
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
  } catch (const std::exception& e) {
    std::cerr << "jamming_study: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
