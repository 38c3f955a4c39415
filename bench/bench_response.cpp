// bench_response: time and error of the stress response of C2 (n = 16, 1000 sites
// removed, seed 1) to an inflation delta_d = 1e-4 of the source, by the exact linear solve
// (CG, with and without block-Jacobi preconditioning) and by the paper's nonlinear FIRE
// re-relaxation, each over a range of tolerances, against two tightly converged references:
//
//   linear reference     CG at rel_tol 1e-14 (or the tightest that converges): the
//                        delta_d -> 0 limit, scaled by delta_d;
//   nonlinear reference  FIRE to f_tol 1e-14 (or the tightest that converges, of 1e-14 and
//                        2e-14; on C2 1e-15 and 5e-15 stall at max|F| ~ 1.4e-14 to 2e-14, round-off): the response
//                        at this delta_d.
//
// The two differ at O(delta_d) (the nonlinearity), so each method is judged against both.
// Error = relative L2 error of the per-particle stress change, all 6 components of every
// particle, sqrt(sum_i sum_c (s_ic - r_ic)^2 / sum_i sum_c r_ic^2); and the same over the pixels
// of the six-face mean map at h = 3 sqrt2 (plain binning, pixel 0.5, the response stage's slab).
//
// A documented harness rather than Google Benchmark: every case is run --reps times back to
// back (default 3) on --threads threads (default 2) and the table gives the median, min and
// max wall time of the whole call from the packing (linear_response: neighbour list, rattlers,
// Hessian set-up, CG, stress rate; nonlinear_response: neighbour lists, FIRE, both stress
// fields, contact changes), the median of the solver alone (CG or FIRE) and the median of the
// rest (the set-up). A header line gives the median time of the shared state (neighbour list
// and rattlers), which the response stage builds once for all its runs.
//
// --lammps-dump LABEL=FILE (repeatable) scores LAMMPS's final positions of the same
// perturbation (bench/lammps/perturb.in writes them) with the same metric; --tsv FILE writes
// every row for bench/lammps/compare_response.sh. See docs/response-benchmarks.md.
//
//   bench_response [--packing C2.h5 | --cells 16 --remove 1000 --seed 1] [--threads 2] [--reps 3]
//                  [--lammps-dump np2-1e-10=final.dump ...] [--tsv rows.tsv]
#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "io/packing_file.hpp"
#include "kernels/core/heap_reuse.hpp"
#include "kernels/response/linear_response.hpp"
#include "kernels/stress/stress_maps.hpp"
#include "lammps/lammps_io.hpp"
#include "relative_error.hpp"
#include "response_source.hpp"
#include "stages/packing_stages.hpp"
#include "stages/response_stage.hpp"
#include "wall_clock.hpp"

namespace {

using gp::bench::Clock;
using gp::bench::median;
using gp::bench::rel_l2;
using gp::bench::seconds_since;
using Stress = std::vector<gp::SymTensor>;

double rel_l2(const Stress& a, const Stress& ref) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < ref.size(); ++i)
    for (int c = 0; c < 6; ++c) {
      const double d = a[i][c] - ref[i][c];
      num += d * d;
      den += ref[i][c] * ref[i][c];
    }
  return std::sqrt(num / den);
}

Stress scaled(const Stress& t, double s) {
  Stress out(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    for (int c = 0; c < 6; ++c) out[i][c] = s * t[i][c];
  return out;
}

struct Context {
  const gp::RelaxedPacking* rp = nullptr;
  std::size_t source = 0;
  gp::Source source_terms;
  gp::HookeanContact contact;
  double delta_d = 1e-4;
  double depth = 3 * std::sqrt(2.0);
  gp::MapGrid grid;
  gp::StressMap map(const Stress& s) const {
    const gp::Packing& p = rp->packing;
    const gp::StressSample sample{p.box, p.positions, gp::volume_weights(p.diameters), s, p.position(source)};
    return gp::six_face_mean(sample, depth, grid);
  }
};

struct Reference {
  std::string what;
  Stress stress;
  gp::StressMap map;
};

struct Row {
  std::string method, setting;
  std::vector<double> times, relax_times, setup_times;
  std::size_t iterations = 0;
  double residual = NAN;
  bool converged = false;
  std::string status;
  double err_lin = NAN, err_nl = NAN, map_lin = NAN, map_nl = NAN;
};

void score(Row& row, const Stress& s, const Context& cx, const Reference& lin, const Reference& nl) {
  const gp::StressMap m = cx.map(s);
  row.err_lin = rel_l2(s, lin.stress);
  row.err_nl = rel_l2(s, nl.stress);
  row.map_lin = rel_l2(m, lin.map);
  row.map_nl = rel_l2(m, nl.map);
}

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string cg_setting(double tol, bool pre) { return "rel_tol " + fmt("%.0e", tol) + (pre ? ", block Jacobi" : ", plain"); }

// The linear solve at one setting; the stress change is delta_d times the rate.
gp::CgParams cg_params(double tol, bool pre) {
  gp::CgParams cg;
  cg.rel_tol = tol;
  cg.precondition = pre;
  return cg;
}

gp::LinearResponse run_linear(const Context& cx, double tol, bool pre) {
  return gp::linear_response(cx.rp->packing, cx.source_terms, cx.contact, cg_params(tol, pre));
}

// The packing's FIRE parameters with another f_tol (and step limit, if max_steps > 0).
gp::FireParams fire_params(const Context& cx, double f_tol, std::size_t max_steps) {
  gp::FireParams fire = cx.rp->spec.fire;
  fire.f_tol = f_tol;
  if (max_steps) fire.max_steps = max_steps;
  return fire;
}

gp::NonlinearResponse run_fire(const Context& cx, double f_tol, std::size_t max_steps) {
  return gp::nonlinear_response(cx.rp->packing, cx.source_terms, cx.delta_d, cx.contact, fire_params(cx, f_tol, max_steps));
}

}  // namespace

int main(int argc, char** argv) {
  gp::retain_freed_memory();  // as the greenpack command does
  CLI::App app{"Time and error of the linear and nonlinear stress response (docs/response-benchmarks.md)"};
  gp::PackingSpec spec;
  spec.remove = 1000;
  spec.seed = 1;
  std::string packing_file, tsv;
  int threads = 2, reps = 3;
  double delta_d = 1e-4;
  std::vector<double> cg_tols{1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
  std::vector<double> fire_tols{1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13};
  std::vector<double> ref_cg_tols{1e-14, 2e-14, 5e-14, 1e-13};
  std::vector<double> ref_fire_tols{1e-14, 2e-14};
  std::size_t ref_max_steps = 10000;  // several times the steps a reachable f_tol needs
  std::vector<std::string> dumps;
  app.add_option("--packing", packing_file, "Relaxed packing file (greenpack packing --out); else relax the spec");
  app.add_option("--cells", spec.cells, "FCC cells a side")->capture_default_str();
  app.add_option("--remove", spec.remove, "Sites removed")->capture_default_str();
  app.add_option("--seed", spec.seed, "Seed")->capture_default_str();
  app.add_option("--threads", threads, "TBB threads")->capture_default_str();
  app.add_option("--reps", reps, "Runs per case (median)")->capture_default_str();
  app.add_option("--delta-d", delta_d, "Source inflation")->capture_default_str();
  app.add_option("--cg-tols", cg_tols, "CG rel_tol sweep")->delimiter(',');
  app.add_option("--fire-tols", fire_tols, "FIRE f_tol sweep (empty: none)")->delimiter(',');
  app.add_option("--ref-cg-tols", ref_cg_tols, "Linear reference: the first that converges")->delimiter(',');
  app.add_option("--ref-fire-tols", ref_fire_tols, "Nonlinear reference: the first that converges")->delimiter(',');
  app.add_option("--ref-max-steps", ref_max_steps, "FIRE step limit of each reference attempt")->capture_default_str();
  app.add_option("--lammps-dump", dumps, "LABEL=FILE: score LAMMPS's final positions (repeatable)");
  app.add_option("--tsv", tsv, "Write every row as tab-separated values");
  CLI11_PARSE(app, argc, argv);
  if (threads < 1 || reps < 1) {
    std::cerr << "bench_response: threads and reps must be >= 1\n";
    return 2;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines appear as they happen
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  try {
    const auto t_setup = Clock::now();
    const gp::RelaxedPacking rp =
        packing_file.empty() ? gp::make_relaxed_packing(spec, "bench_response") : gp::io::read_packing_file(packing_file);
    const gp::Packing& p = rp.packing;
    Context cx;
    cx.rp = &rp;
    cx.contact = gp::HookeanContact{rp.spec.k};
    cx.source = gp::bench::response_source(p, cx.contact);
    cx.source_terms = gp::inflation_source(p, cx.source, {cx.source});
    cx.delta_d = delta_d;
    gp::ResponseSpec rs;  // slab 0: the response stage's automatic slab
    cx.grid = gp::MapGrid{rs.pixel, gp::slab_for(rs, rp), 0.0};
    const double volume = gp::volume_per_particle(p);
    std::vector<double> state_times;
    for (int k = 0; k < reps; ++k) {
      const auto t0 = Clock::now();
      const gp::ResponseState state = gp::response_state(p, cx.contact);
      state_times.push_back(seconds_since(t0));
    }
    const gp::ResponseState state = gp::response_state(p, cx.contact);
    const Stress s0 = gp::per_particle_stress(p, state.nlist, cx.contact, volume);

    std::printf("# bench_response: cells %d, removed %zu, seed %llu: N = %zu, L = %.6f, z = %.6f, rattlers %zu,"
                " relaxed to max|F| = %.3g\n",
                rp.spec.cells, rp.spec.remove, static_cast<unsigned long long>(rp.spec.seed), p.size(), p.box.L,
                rp.stats.z, rp.stats.rattlers, rp.relax.final.max_force);
    std::printf("# source %zu (LAMMPS id %zu), delta_d %.3g, F = k delta_d / 2 = %.3g; threads %d, reps %d;"
                " map: six-face mean at h = %.4f, pixel %.2f, slab %.4f\n",
                cx.source, cx.source + 1, delta_d, rp.spec.k * delta_d / 2, threads, reps, cx.depth, cx.grid.pixel,
                cx.grid.slab);
    std::printf("# shared state (neighbour list, rattlers; part of every call's set-up): median %.4f s\n",
                median(state_times));

    // References.
    Reference lin, nl;
    for (double tol : ref_cg_tols) {
      const auto t0 = Clock::now();
      const gp::LinearResponse r = run_linear(cx, tol, true);
      std::printf("# linear reference attempt: %s -> %s, %zu iterations, residual %.3g, %.2f s\n",
                  cg_setting(tol, true).c_str(), r.solve.converged() ? "converged" : "not converged",
                  r.solve.iterations, r.solve.rel_residual, seconds_since(t0));
      if (r.solve.converged()) {
        lin.what = "CG " + cg_setting(tol, true) + fmt(", residual %.2g", r.solve.rel_residual);
        lin.stress = scaled(r.stress_rate, delta_d);
        break;
      }
    }
    for (double tol : ref_fire_tols) {
      const auto t0 = Clock::now();
      const gp::NonlinearResponse r = run_fire(cx, tol, ref_max_steps);
      std::printf("# nonlinear reference attempt: FIRE f_tol %.0e -> %s, %zu steps, max|F| %.3g, %.2f s\n", tol,
                  r.relax.converged() ? "converged" : r.relax.describe(fire_params(cx, tol, ref_max_steps)).c_str(), r.relax.iterations,
                  r.relax.final.max_force, seconds_since(t0));
      if (r.relax.converged()) {
        nl.what = "FIRE " + fmt("f_tol %.0e", tol) + fmt(", max|F| %.2g", r.relax.final.max_force) +
                  ", contacts broken " + std::to_string(r.changes.broken) + " made " + std::to_string(r.changes.made);
        nl.stress = r.stress_change;
        break;
      }
    }
    if (lin.stress.empty() || nl.stress.empty()) throw std::runtime_error("a reference did not converge");
    lin.map = cx.map(lin.stress);
    nl.map = cx.map(nl.stress);
    double norm2 = 0;
    for (const auto& t : nl.stress)
      for (double x : t) norm2 += x * x;
    std::printf("# linear reference: %s\n# nonlinear reference: %s\n", lin.what.c_str(), nl.what.c_str());
    std::printf("# |nonlinear reference| = %.4g k/d (L2 over particles and components); reference difference"
                " |lin - nl| / |nl| = %.4g (particles), %.4g (map)\n",
                std::sqrt(norm2), rel_l2(lin.stress, nl.stress), rel_l2(lin.map, nl.map));
    std::printf("# set-up (packing, references) %.1f s\n", seconds_since(t_setup));
    std::fflush(stdout);

    std::vector<Row> rows;
    for (bool pre : {true, false})
      for (double tol : cg_tols) {
        Row row;
        row.method = pre ? "linear (CG, block Jacobi)" : "linear (CG, plain)";
        row.setting = fmt("rel_tol %.0e", tol);
        gp::LinearResponse r;
        for (int k = 0; k < reps; ++k) {
          const auto t0 = Clock::now();
          r = run_linear(cx, tol, pre);
          row.times.push_back(seconds_since(t0));
          row.relax_times.push_back(r.solve.seconds);
          row.setup_times.push_back(row.times.back() - r.solve.seconds);
        }
        row.iterations = r.solve.iterations;
        row.residual = r.solve.rel_residual;
        row.converged = r.solve.converged();
        row.status = row.converged ? "converged" : r.solve.describe(cg_params(tol, pre));
        score(row, scaled(r.stress_rate, delta_d), cx, lin, nl);
        rows.push_back(std::move(row));
      }
    for (double tol : fire_tols) {
      Row row;
      row.method = "nonlinear (FIRE 2.0)";
      row.setting = fmt("f_tol %.0e", tol);
      gp::NonlinearResponse r;
      for (int k = 0; k < reps; ++k) {
        const auto t0 = Clock::now();
        r = run_fire(cx, tol, 0);
        row.times.push_back(seconds_since(t0));
        row.relax_times.push_back(r.relax.seconds);
        row.setup_times.push_back(row.times.back() - r.relax.seconds);
      }
      row.iterations = r.relax.iterations;
      row.residual = r.relax.final.max_force;
      row.converged = r.relax.converged();
      row.status = row.converged ? "converged" : r.relax.describe(fire_params(cx, tol, 0));
      score(row, r.stress_change, cx, lin, nl);
      rows.push_back(std::move(row));
    }
    // LAMMPS's final states, scored the same way (time is LAMMPS's, taken by the script).
    for (const std::string& spec_str : dumps) {
      const auto eq = spec_str.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--lammps-dump wants LABEL=FILE, got " + spec_str);
      Row row;
      row.method = "lammps";
      row.setting = spec_str.substr(0, eq);
      gp::Packing fin = p;
      fin.diameters[cx.source] += delta_d;
      fin.positions = gp::lammps::read_dump_positions(spec_str.substr(eq + 1), p.size(), p.box.L);
      gp::NeighbourList nl1(rp.spec.fire.skin);
      nl1.build(fin);
      std::vector<double> f(fin.positions.size());
      row.residual = gp::compute_forces(fin, nl1, cx.contact, f).max_force;  // our evaluation
      const Stress s1 = gp::per_particle_stress(fin, nl1, cx.contact, volume);
      Stress ds(p.size());
      for (std::size_t i = 0; i < p.size(); ++i)
        for (int c = 0; c < 6; ++c) ds[i][c] = s1[i][c] - s0[i][c];
      row.converged = true;
      row.status = "scored";
      score(row, ds, cx, lin, nl);
      rows.push_back(std::move(row));
    }

    std::printf("\n| method | setting | wall time, median (s) | min..max (s) | solver time, median (s) |"
                " set-up, median (s) | iterations | final residual | error vs linear ref | error vs nonlinear ref |"
                " map error vs linear ref | map error vs nonlinear ref |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
      if (r.method == "lammps") continue;
      const auto [lo, hi] = std::minmax_element(r.times.begin(), r.times.end());
      std::printf("| %s | %s%s | %.4f | %.4f..%.4f | %.4f | %.4f | %zu | %.3g | %.3g | %.3g | %.3g | %.3g |\n",
                  r.method.c_str(), r.setting.c_str(), r.converged ? "" : (" (" + r.status + ")").c_str(),
                  median(r.times), *lo, *hi, median(r.relax_times), median(r.setup_times), r.iterations, r.residual,
                  r.err_lin, r.err_nl, r.map_lin, r.map_nl);
    }
    bool any_lammps = false;
    for (const Row& r : rows) {
      if (r.method != "lammps") continue;
      if (!any_lammps)
        std::printf("\nLAMMPS final states (residual: max|F| in greenpack's evaluation)\n\n| LAMMPS run | residual |"
                    " error vs linear ref | error vs nonlinear ref | map error vs linear ref | map error vs nonlinear"
                    " ref |\n|---|---|---|---|---|---|\n");
      any_lammps = true;
      std::printf("| %s | %.3g | %.3g | %.3g | %.3g | %.3g |\n", r.setting.c_str(), r.residual, r.err_lin, r.err_nl,
                  r.map_lin, r.map_nl);
    }
    if (!tsv.empty()) {
      std::ofstream out(tsv);
      out << "method\tsetting\tmedian_s\tsolver_median_s\titerations\tresidual\tconverged\terr_lin\terr_nl\tmap_lin\tmap_nl"
             "\tsetup_median_s\n";
      char buf[512];
      for (const Row& r : rows) {
        std::snprintf(buf, sizeof buf, "%s\t%s\t%.6g\t%.6g\t%zu\t%.6g\t%d\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n",
                      r.method.c_str(), r.setting.c_str(), median(r.times), median(r.relax_times), r.iterations,
                      r.residual, r.converged ? 1 : 0, r.err_lin, r.err_nl, r.map_lin, r.map_nl, median(r.setup_times));
        out << buf;
      }
      if (!out) throw std::runtime_error("cannot write " + tsv);
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "bench_response: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_response: failed: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
