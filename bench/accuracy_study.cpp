// accuracy_study: run time against error of the response solvers, the measurements
// behind the workflow's accuracy presets (pipeline/workflow/accuracy.hpp, docs/performance.md
// "Accuracy against time").
//
// For C2 (cells 16, 1000 removed, seed 1) and C12 (cells 16, 6000 removed, seed 1), relaxed as
// the default workflow relaxes them (FIRE 2.0 to 1e-13), the response to delta_d = 1e-4 of the
// central source is computed by the perturb stage (perturb_packing, what `greenpack run` pays)
// at each setting:
//   linear    CG relative residual 1e-4 .. 1e-12, with and without block Jacobi;
//   nonlinear FIRE re-relaxation f_tol 1e-6 .. 1e-13 (1e-14 is below the packing's residual,
//             which the stage refuses; it is tried as the first nonlinear reference instead);
//   skin      0.1, 0.2, 0.3, 0.5 d at the chosen linear and nonlinear defaults, and for the
//             relax stage, which shares the skin.
// Each is mapped by the stress stage (map_response) and scored against its own method's
// reference (the two limits differ at O(delta_d), so neither is the other's truth):
//   linear reference     CG with block Jacobi at the smallest relative residual that converges
//                        of 1e-14, 2e-14, 5e-14, 1e-13: the delta_d -> 0 limit, times delta_d;
//   nonlinear reference  FIRE at the smallest f_tol that converges of 1e-14, 2e-14, 5e-14
//                        (below ~1.5e-14 the force is round-off, k ulp(L)): the response at
//                        this delta_d.
// The error is the relative L2 error over the pixels of the six-face mean map and over the
// points of its central cut (bench/relative_error.hpp) at h = 3 sqrt2 and at h = 5 sqrt2, the
// largest depth of workflows/default.toml, where the signal is smallest. The presets are chosen
// on the larger of the two errors at the largest depth, over both packings.
//
// Times: wall time of the perturb stage, median of --reps runs back to back on --threads
// threads. Prints Markdown tables; --csv writes every row, --plot the error against time.
//
//   accuracy_study [--threads 2] [--reps 3] [--csv FILE] [--plot FILE.png] [--ref-max-steps 5000]
#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/response/linear_response.hpp"
#include "relative_error.hpp"
#include "render/line_plot.hpp"
#include "response_source.hpp"
#include "stages/packing_stages.hpp"
#include "stages/response_stage.hpp"
#include "wall_clock.hpp"

namespace {

using gp::bench::Clock;
using gp::bench::median;
using gp::bench::seconds_since;

const double kDeltaD = 1e-4;
const std::vector<double> kDepths{3 * std::sqrt(2.0), 5 * std::sqrt(2.0)};  // last: the largest default depth
const std::vector<double> kSkins{0.1, 0.2, 0.3, 0.5};
const double kDefaultThreshold = 1e-3, kFastThreshold = 1e-2;

enum class Family { linear_jacobi, linear_plain, fire };
const char* family_name(Family f) {
  return f == Family::linear_jacobi ? "linear, block Jacobi" : f == Family::linear_plain ? "linear, plain CG" : "nonlinear, FIRE";
}

struct Study {
  std::string name;
  gp::RelaxedPacking rp;
  gp::ResponseSpec spec;  // the study's maps; methods and solver settings set per row
  gp::ResponseRun linear_ref, fire_ref;
  std::string linear_ref_what, fire_ref_what;
};

// Error of one field against a reference at each depth: map and central cut.
struct Errors {
  std::vector<double> map, cut;
  double worst_at_largest() const { return std::max(map.back(), cut.back()); }
};

Errors errors(const gp::ResponseRun& run, const gp::ResponseRun& ref, double pixel) {
  Errors e;
  for (std::size_t d = 0; d < ref.depths.size(); ++d) {
    e.map.push_back(gp::bench::rel_l2(run.depths[d].mean, ref.depths[d].mean));
    e.cut.push_back(gp::bench::rel_l2(run.depths[d].cut, ref.depths[d].cut, pixel));
  }
  return e;
}

struct Row {
  std::string packing;
  Family family = Family::linear_jacobi;
  double tol = 0, skin = 0;
  std::vector<double> times;
  std::size_t iterations = 0;
  double residual = NAN;
  Errors err;
  double time() const { return median(times); }
};

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// A single stress field through the stress stage, as a run of the response the stage would
// have made for the study's source.
gp::ResponseRun mapped(const Study& s, gp::ResponseMethod method, std::vector<gp::SymTensor> stress) {
  gp::ResponseResult r;
  r.centre = gp::bench::response_source(s.rp.packing, gp::HookeanContact{s.rp.spec.k});
  r.sources = {r.centre};
  r.slab = gp::slab_for(s.spec, s.rp);
  gp::ResponseRun run;
  run.method = method;
  run.delta_d = kDeltaD;
  run.force = s.rp.spec.k * kDeltaD / 2;
  run.stress = std::move(stress);
  r.runs.push_back(std::move(run));
  gp::map_response(r, s.rp, s.spec);
  return std::move(r.runs[0]);
}

void make_references(Study& s, std::size_t max_steps) {
  const gp::Packing& p = s.rp.packing;
  const std::size_t source = gp::bench::response_source(p, gp::HookeanContact{s.rp.spec.k});
  const gp::Source inflation = gp::inflation_source(p, source, {source});
  const gp::HookeanContact contact{s.rp.spec.k};
  bool have_linear = false, have_fire = false;
  for (double tol : {1e-14, 2e-14, 5e-14, 1e-13}) {
    gp::CgParams cg;
    cg.rel_tol = tol;
    cg.max_iterations = 20000;  // ~100x what a reachable tolerance needs: a stall ends soon
    const gp::LinearResponse r = gp::linear_response(p, inflation, contact, cg);
    std::printf("# %s linear reference attempt: rel_tol %.0e -> %s, %zu iterations, residual %.3g\n", s.name.c_str(),
                tol, r.solve.converged() ? "converged" : r.solve.describe(cg).c_str(), r.solve.iterations,
                r.solve.rel_residual);
    if (!r.solve.converged()) continue;
    std::vector<gp::SymTensor> stress = r.stress_rate;
    for (auto& t : stress)
      for (double& c : t) c *= kDeltaD;
    s.linear_ref = mapped(s, gp::ResponseMethod::linear, std::move(stress));
    s.linear_ref_what = "CG, block Jacobi, rel_tol " + fmt("%.0e", tol) + fmt(" (true residual %.2g, ", r.solve.rel_residual) +
                        std::to_string(r.solve.iterations) + " iterations)";
    have_linear = true;
    break;
  }
  for (double tol : {1e-14, 2e-14, 5e-14}) {
    gp::FireParams fire = s.rp.spec.fire;
    fire.f_tol = tol;
    fire.max_steps = max_steps;
    const gp::NonlinearResponse r = gp::nonlinear_response(p, inflation, kDeltaD, contact, fire);
    std::printf("# %s nonlinear reference attempt: f_tol %.0e -> %s, %zu steps, max|F| %.3g\n", s.name.c_str(), tol,
                r.relax.converged() ? "converged" : r.relax.describe(fire).c_str(), r.relax.iterations,
                r.relax.final.max_force);
    if (!r.relax.converged()) continue;
    s.fire_ref = mapped(s, gp::ResponseMethod::nonlinear, r.stress_change);
    s.fire_ref_what = "FIRE 2.0, f_tol " + fmt("%.0e", tol) + fmt(" (max|F| %.2g, ", r.relax.final.max_force) +
                      std::to_string(r.relax.iterations) + " steps, contacts broken " + std::to_string(r.changes.broken) +
                      " made " + std::to_string(r.changes.made) + ")";
    have_fire = true;
    break;
  }
  if (!have_linear || !have_fire) throw std::runtime_error(s.name + ": a reference did not converge");
}

// One setting through the perturb stage (timed, --reps times) and the stress stage (once).
Row measure(const Study& s, Family family, double tol, double skin, int reps) {
  gp::ResponseSpec spec = s.spec;
  spec.fire.skin = skin;
  if (family == Family::fire) {
    spec.methods = {gp::ResponseMethod::nonlinear};
    spec.fire.f_tol = tol;
  } else {
    spec.methods = {gp::ResponseMethod::linear};
    spec.cg.rel_tol = tol;
    spec.cg.precondition = family == Family::linear_jacobi;
  }
  Row row;
  row.packing = s.name;
  row.family = family;
  row.tol = tol;
  row.skin = skin;
  gp::ResponseResult result;
  for (int k = 0; k < reps; ++k) {
    const auto t0 = Clock::now();
    result = gp::perturb_packing(s.rp, spec, "accuracy_study " + s.name);
    row.times.push_back(seconds_since(t0));
  }
  gp::map_response(result, s.rp, spec);
  const gp::ResponseRun& run = result.runs[0];
  row.iterations = run.iterations;
  row.residual = run.residual;
  row.err = errors(run, family == Family::fire ? s.fire_ref : s.linear_ref, spec.pixel);
  std::printf("#   %s %s %s skin %.2f: %.3f s, %zu iterations, error at h = %.3f: %.3g\n", s.name.c_str(),
              family_name(family), fmt("%.0e", tol).c_str(), skin, row.time(), row.iterations, kDepths.back(),
              row.err.worst_at_largest());
  return row;
}

// The loosest tolerance of `family` whose error at the largest depth is below `threshold` on
// every packing (and stays below at every tighter tolerance: the choice must not rest on a
// lucky row), with its summed median time.
struct Choice {
  double tol = NAN, time = NAN, error = NAN;
};
Choice choose(const std::vector<Row>& rows, Family family, double threshold, const std::vector<double>& tols) {
  Choice best;
  for (auto t = tols.rbegin(); t != tols.rend(); ++t) {  // tightest first
    double time = 0, worst = 0;
    for (const Row& r : rows)
      if (r.family == family && r.tol == *t && r.skin == 0.3) {
        time += r.time();
        worst = std::max(worst, r.err.worst_at_largest());
      }
    if (!(worst < threshold)) break;
    best = {*t, time, worst};
  }
  return best;
}

void print_table(const std::vector<Row>& rows, bool skin_rows) {
  std::printf("\n| packing | method | %s | time, median (s) | min..max (s) | iterations | final residual |", skin_rows ? "tolerance | skin (d)" : "tolerance");
  for (double h : kDepths) std::printf(" map error, h = %.2f | cut error, h = %.2f |", h, h);
  std::printf("\n|---|---|---|%s---|---|---|---|", skin_rows ? "---|" : "");
  for (std::size_t d = 0; d < kDepths.size(); ++d) std::printf("---|---|");
  std::printf("\n");
  for (const Row& r : rows) {
    const auto [lo, hi] = std::minmax_element(r.times.begin(), r.times.end());
    std::printf("| %s | %s | %s%s | %.3f | %.3f..%.3f | %zu | %.3g |", r.packing.c_str(), family_name(r.family),
                fmt("%.0e", r.tol).c_str(), skin_rows ? fmt(" | %.1f", r.skin).c_str() : "", r.time(), *lo, *hi,
                r.iterations, r.residual);
    for (std::size_t d = 0; d < kDepths.size(); ++d) std::printf(" %.3g | %.3g |", r.err.map[d], r.err.cut[d]);
    std::printf("\n");
  }
}

void write_csv(const std::string& path, const std::vector<Row>& rows) {
  std::ofstream out(path);
  out << "packing,method,tolerance,skin,median_s,min_s,max_s,iterations,residual";
  for (double h : kDepths) out << ",map_error_h" << fmt("%.4f", h) << ",cut_error_h" << fmt("%.4f", h);
  out << '\n';
  for (const Row& r : rows) {
    const auto [lo, hi] = std::minmax_element(r.times.begin(), r.times.end());
    out << r.packing << ',' << family_name(r.family) << ',' << fmt("%.0e", r.tol) << ',' << r.skin << ','
        << fmt("%.4f", r.time()) << ',' << fmt("%.4f", *lo) << ',' << fmt("%.4f", *hi) << ',' << r.iterations << ','
        << fmt("%.3g", r.residual);
    for (std::size_t d = 0; d < kDepths.size(); ++d) out << ',' << fmt("%.3g", r.err.map[d]) << ',' << fmt("%.3g", r.err.cut[d]);
    out << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

// Error at the largest depth against time: one series per packing and method family (the
// tolerance sweeps at skin 0.3), and the 1e-3 line the default preset is chosen by.
void write_plot(const std::string& path, const std::vector<Row>& rows, const std::vector<std::string>& packings) {
  gp::render::LinePlot plot;
  plot.title = "Response error at h = 5 sqrt2 against time (delta_d = 1e-4)";
  plot.x = {"perturb-stage wall time, median", "s"};
  plot.y = {"relative L2 error (max of map, cut)", "", true};
  plot.log_x = plot.log_y = true;
  const gp::render::Rgb colours[3] = {{0, 90, 200}, {0, 150, 60}, {210, 40, 30}};
  double t_lo = INFINITY, t_hi = 0;
  for (std::size_t pk = 0; pk < packings.size(); ++pk)
    for (Family f : {Family::linear_jacobi, Family::linear_plain, Family::fire}) {
      gp::render::Series s;
      s.label = packings[pk] + ", " + family_name(f);
      s.style = {colours[static_cast<int>(f)], pk == 0 ? gp::render::Marker::circle : gp::render::Marker::square,
                 false, pk > 0 ? gp::render::LineStyle::dashed : gp::render::LineStyle::solid};
      for (const Row& r : rows)
        if (r.packing == packings[pk] && r.family == f && r.skin == 0.3 && r.err.worst_at_largest() > 0) {
          s.x.push_back(r.time());
          s.y.push_back(r.err.worst_at_largest());
          t_lo = std::min(t_lo, r.time());
          t_hi = std::max(t_hi, r.time());
        }
      if (!s.x.empty()) plot.series.push_back(std::move(s));
    }
  gp::render::Series line;
  line.label = "1e-3 (default preset)";
  line.style = {{120, 120, 120}, gp::render::Marker::none, false, gp::render::LineStyle::dashed};
  line.data = false;
  line.x = {t_lo, t_hi};
  line.y = {kDefaultThreshold, kDefaultThreshold};
  plot.series.push_back(std::move(line));
  gp::render::write_line_plot_png(path, plot, {{"Software", "greenpack bench/accuracy_study"}}, {120.0, 80.0});
  std::printf("\nplot written to %s\n", path.c_str());
}

// The skin is also the relax stage's (relax.skin): the relax of each packing from its defect
// state, where particles move far enough to rebuild the list, timed at every skin.
void print_relax_skins(const std::vector<Study>& studies, int reps) {
  std::printf("\n## Relax stage (FIRE 2.0 to 1e-13 from the defect state) against skin\n\n"
              "| packing | skin (d) | time, median (s) | min..max (s) | FIRE steps | list builds | max abs F |\n"
              "|---|---|---|---|---|---|---|\n");
  for (const Study& s : studies)
    for (double skin : kSkins) {
      gp::PackingSpec ps = s.rp.spec;
      ps.fire.skin = skin;
      std::vector<double> times;
      gp::RelaxedPacking rp;
      for (int k = 0; k < reps; ++k) {
        const auto t0 = Clock::now();
        rp = gp::make_relaxed_packing(ps, "accuracy_study relax");
        times.push_back(seconds_since(t0));
      }
      const auto [lo, hi] = std::minmax_element(times.begin(), times.end());
      std::printf("| %s | %.1f | %.2f | %.2f..%.2f | %zu | %zu | %.3g |\n", s.name.c_str(), skin, median(times), *lo, *hi,
                  rp.relax.iterations, rp.relax.neighbour_builds, rp.relax.final.max_force);
    }
}

void print_choice(const char* level, const std::vector<Row>& rows, double threshold, const std::vector<double>& cg_tols,
                  const std::vector<double>& fire_tols) {
  const Choice jac = choose(rows, Family::linear_jacobi, threshold, cg_tols);
  const Choice plain = choose(rows, Family::linear_plain, threshold, cg_tols);
  const Choice fire = choose(rows, Family::fire, threshold, fire_tols);
  std::printf("- %s (error < %.0e at h = %.3f on every packing): linear block Jacobi rel_tol %.0e (%.3f s summed, error %.3g);"
              " plain CG rel_tol %.0e (%.3f s, error %.3g); FIRE f_tol %.0e (%.3f s, error %.3g)\n",
              level, threshold, kDepths.back(), jac.tol, jac.time, jac.error, plain.tol, plain.time, plain.error, fire.tol,
              fire.time, fire.error);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run time against error of the response solvers (docs/performance.md)"};
  int threads = 2, reps = 3;
  std::size_t ref_max_steps = 5000;  // ~5x the steps of a reachable reference
  std::string csv, plot;
  app.add_option("--threads", threads, "TBB threads")->capture_default_str();
  app.add_option("--reps", reps, "Runs per setting (median)")->capture_default_str();
  app.add_option("--ref-max-steps", ref_max_steps, "FIRE step limit of each nonlinear reference attempt")->capture_default_str();
  app.add_option("--csv", csv, "Write every row as CSV");
  app.add_option("--plot", plot, "Write the error-against-time plot (PNG)");
  CLI11_PARSE(app, argc, argv);
  if (threads < 1 || reps < 1) {
    std::fprintf(stderr, "accuracy_study: threads and reps must be >= 1\n");
    return 2;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines appear as they happen
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  const std::vector<double> cg_tols{1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12};
  const std::vector<double> fire_tols{1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13};
  try {
    const auto t_start = Clock::now();
    std::vector<Study> studies;
    for (auto [name, removed] : {std::pair<const char*, std::size_t>{"C2", 1000}, {"C12", 6000}}) {
      gp::PackingSpec ps;  // cells 16, phi 0.742, k 1, FIRE to 1e-13, skin 0.3: the default workflow's
      ps.remove = removed;
      ps.seed = 1;
      const auto t0 = Clock::now();
      Study s;
      s.name = name;
      s.rp = gp::make_relaxed_packing(ps, "accuracy_study");
      s.spec.delta_d = {kDeltaD};
      s.spec.depths = kDepths;
      s.spec.fire = ps.fire;
      std::printf("# %s: N = %zu, L = %.4f, z = %.4f, rattlers %zu, relaxed to max|F| = %.3g in %zu steps, %.1f s\n",
                  name, s.rp.packing.size(), s.rp.packing.box.L, s.rp.stats.z, s.rp.stats.rattlers,
                  s.rp.relax.final.max_force, s.rp.relax.iterations, seconds_since(t0));
      make_references(s, ref_max_steps);
      const Errors between = errors(s.linear_ref, s.fire_ref, s.spec.pixel);
      std::printf("# %s linear reference: %s\n# %s nonlinear reference: %s\n# %s references apart (linear vs nonlinear):",
                  name, s.linear_ref_what.c_str(), name, s.fire_ref_what.c_str(), name);
      for (std::size_t d = 0; d < kDepths.size(); ++d)
        std::printf(" h = %.3f map %.3g cut %.3g;", kDepths[d], between.map[d], between.cut[d]);
      std::printf("\n");
      studies.push_back(std::move(s));
    }
    std::printf("# threads %d, reps %d; set-up %.1f s\n", threads, reps, seconds_since(t_start));

    std::vector<Row> rows;
    for (const Study& s : studies) {
      for (Family f : {Family::linear_jacobi, Family::linear_plain})
        for (double tol : cg_tols) rows.push_back(measure(s, f, tol, 0.3, reps));
      for (double tol : fire_tols) rows.push_back(measure(s, Family::fire, tol, 0.3, reps));
    }
    std::vector<Row> skin_rows;
    const Choice lin = choose(rows, Family::linear_jacobi, kDefaultThreshold, cg_tols);
    const Choice fire = choose(rows, Family::fire, kDefaultThreshold, fire_tols);
    for (const Study& s : studies)
      for (double skin : kSkins) {
        skin_rows.push_back(measure(s, Family::linear_jacobi, lin.tol, skin, reps));
        skin_rows.push_back(measure(s, Family::fire, fire.tol, skin, reps));
      }

    std::printf("\n## Tolerance sweeps (skin 0.3); errors against the method's own reference\n");
    print_table(rows, false);
    std::printf("\n## Skin sweep at the default tolerances\n");
    print_table(skin_rows, true);
    print_relax_skins(studies, reps);
    std::printf("\n## Choices (loosest tolerance below the threshold at every tighter one too)\n\n");
    print_choice("fast", rows, kFastThreshold, cg_tols, fire_tols);
    print_choice("default", rows, kDefaultThreshold, cg_tols, fire_tols);
    for (double skin : kSkins) {
      double lin_t = 0, fire_t = 0;
      for (const Row& r : skin_rows)
        if (r.skin == skin) (r.family == Family::fire ? fire_t : lin_t) += r.time();
      std::printf("- skin %.1f: linear %.3f s, FIRE %.3f s (summed over packings)\n", skin, lin_t, fire_t);
    }
    if (!csv.empty()) {
      std::vector<Row> all = rows;
      all.insert(all.end(), skin_rows.begin(), skin_rows.end());
      write_csv(csv, all);
    }
    if (!plot.empty()) write_plot(plot, rows, {"C2", "C12"});
    std::printf("\ntotal %.1f s\n", seconds_since(t_start));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "accuracy_study: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "accuracy_study: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
