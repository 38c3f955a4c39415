// Numerical stability of the relax and response stages over the parameter space:
// k over five orders of magnitude, phi - phi_fcc over three, delta_d from 1e-6 to 1e-2.
// For each case: converged or not (with the message), NaNs, FIRE iterations, z, and the
// rescaled central cut sigma h^2 / F at one depth compared with the k = 1, phi = 0.742
// reference (relative L2 over the common finite points), for the linear and the nonlinear
// method. Prints Markdown tables (docs/stability.md); optionally writes the delta_d plot.
//
//   stability_sweep [--cells 8] [--remove 125] [--seed 1] [--no-reference] [--plot FILE.png]
//
// Exit 0 unless a case other than the deliberate "unscaled f_tol at k = 1e3" row fails.
//
// The f_tol of docs/protocol.md is absolute (1e-13 k d at k = 1); every case here uses
// f_tol = 1e-13 k, except the rows marked "unscaled", which keep 1e-13 to show what happens.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kernels/core/box.hpp"
#include "relative_error.hpp"
#include "render/line_plot.hpp"
#include "stages/packing_stages.hpp"
#include "stages/response_stage.hpp"
#include "wall_clock.hpp"

namespace {

using gp::ResponseMethod;

const double kPhiFcc = std::sqrt(2.0) * M_PI / 6.0;
const double kDepth = 3.0 * std::sqrt(2.0);  // h = 3 sqrt2; L/2 = 5.5 for cells = 8

using gp::bench::seconds_since;

struct Config {
  int cells = 8;
  std::size_t remove = 125;
  std::uint64_t seed = 1;
  bool reference_line = true;
  std::string plot;
};

// One relaxed packing plus its responses.
struct Outcome {
  bool ok = false;           // relaxed and every response computed
  std::string message;       // the failure, or empty
  bool nan = false;          // a non-finite position, stress or cut value behind a weight
  std::optional<gp::RelaxedPacking> rp;
  gp::FireResult relax;      // also filled on failure (from the error path)
  std::optional<gp::ResponseResult> response;
  double seconds = 0;
};

Outcome run_case(const gp::PackingSpec& spec, const std::vector<double>& delta_d, bool nonlinear) {
  Outcome o;
  const auto t0 = gp::bench::Clock::now();
  try {
    o.rp = gp::make_relaxed_packing(spec, "stability");
    o.relax = o.rp->relax;
    for (double x : o.rp->packing.positions) o.nan |= !std::isfinite(x);
    gp::ResponseSpec rs;
    rs.delta_d = delta_d;
    rs.methods = {ResponseMethod::linear};
    if (nonlinear) rs.methods.push_back(ResponseMethod::nonlinear);
    rs.depths = {kDepth};
    rs.fire = spec.fire;  // same f_tol as the packing
    o.response = gp::compute_response(*o.rp, rs, "stability");
    for (const auto& run : o.response->runs) {
      for (const auto& s : run.stress)
        for (double c : s) o.nan |= !std::isfinite(c);
      const auto& cut = run.depths[0].cut;
      for (std::size_t i = 0; i < cut.x.size(); ++i)
        if (cut.weight[i] > 0 && !std::isfinite(cut.value[i])) o.nan = true;
    }
    o.ok = !o.nan;
    if (o.nan) o.message = "non-finite values in the result";
  } catch (const std::exception& e) {
    o.message = e.what();
  }
  o.seconds = seconds_since(t0);
  return o;
}

const gp::ResponseRun* find_run(const Outcome& o, ResponseMethod m, double dd) {
  if (!o.response) return nullptr;
  for (const auto& run : o.response->runs)
    if (run.method == m && run.delta_d == dd) return &run;
  return nullptr;
}

double cut_diff(const Outcome& a, ResponseMethod ma, double dda, const Outcome& b, ResponseMethod mb, double ddb) {
  const auto* ra = find_run(a, ma, dda);
  const auto* rb = find_run(b, mb, ddb);
  if (!ra || !rb) return NAN;
  return gp::bench::rel_l2(ra->depths[0].cut, rb->depths[0].cut, 0.5);
}

// Largest minimum-image coordinate difference between the relaxed positions of two packings
// of the same particles in the same box, the same after removing the mean (a uniform
// translation, the zero mode of a periodic box, which leaves the response unchanged), and
// whether they are bit-identical.
struct PositionDiff {
  double max = NAN, max_no_translation = NAN;
  bool identical = false;
};
PositionDiff position_diff(const Outcome& a, const Outcome& b) {
  PositionDiff d;
  if (!a.rp || !b.rp || a.rp->packing.positions.size() != b.rp->packing.positions.size()) return d;
  const auto& pa = a.rp->packing.positions;
  const auto& pb = b.rp->packing.positions;
  const gp::PeriodicBox& box = b.rp->packing.box;
  const std::size_t n = pa.size() / 3;
  std::vector<double> diff(pa.size());
  double mean[3] = {0, 0, 0};
  d.identical = a.rp->packing.box.L == box.L;
  d.max = 0;
  for (std::size_t c = 0; c < pa.size(); ++c) {
    d.identical &= pa[c] == pb[c];
    diff[c] = box.minimum_image(pa[c] - pb[c]);
    d.max = std::max(d.max, std::abs(diff[c]));
    mean[c % 3] += diff[c] / static_cast<double>(n);
  }
  d.max_no_translation = 0;
  for (std::size_t c = 0; c < pa.size(); ++c)
    d.max_no_translation = std::max(d.max_no_translation, std::abs(diff[c] - mean[c % 3]));
  return d;
}

std::string num(double x, const char* fmt = "%.3g") {
  if (std::isnan(x)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

std::string status(const Outcome& o) {
  if (o.ok) return "converged";
  return "**failed**";
}

std::string relax_iters(const Outcome& o) { return o.rp ? std::to_string(o.relax.iterations) : "–"; }
std::string z_of(const Outcome& o) { return o.rp ? num(o.rp->stats.z, "%.4f") : "–"; }
std::string iters_of(const Outcome& o, ResponseMethod m, double dd) {
  const auto* r = find_run(o, m, dd);
  return r ? std::to_string(r->iterations) : "–";
}

gp::PackingSpec base_spec(const Config& c) {
  gp::PackingSpec s;
  s.cells = c.cells;
  s.remove = c.remove;
  s.seed = c.seed;
  s.phi = 0.742;
  s.k = 1.0;
  s.fire.f_tol = 1e-13;
  return s;
}

// Failures, and how many of them were not the deliberate unscaled-f_tol demonstration.
std::vector<std::string> failures;
int unexpected_failures = 0;
void note_failure(const std::string& what, const Outcome& o, bool expected = false) {
  if (o.ok) return;
  failures.push_back(what + ": " + o.message + (expected ? " (expected: f_tol is below the round-off floor of the force, a few k ulp(L))" : ""));
  if (!expected) ++unexpected_failures;
}

}  // namespace

int main(int argc, char** argv) {
  Config cfg;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto next = [&]() -> std::string {
      if (a + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", arg.c_str()); std::exit(2); }
      return argv[++a];
    };
    if (arg == "--cells") cfg.cells = std::stoi(next());
    else if (arg == "--remove") cfg.remove = std::stoul(next());
    else if (arg == "--seed") cfg.seed = std::stoull(next());
    else if (arg == "--no-reference") cfg.reference_line = false;
    else if (arg == "--plot") cfg.plot = next();
    else { std::fprintf(stderr, "unknown argument %s\n", arg.c_str()); return 2; }
  }
  const auto t_start = gp::bench::Clock::now();
  const double dd0 = 1e-4;
  const std::vector<double> dd_sweep{1e-6, 1e-5, 1e-4, 1e-3, 1e-2};

  std::printf("# Stability sweep: cells = %d (N = %d sites), M = %zu removed, seed %llu, depth h = 3 sqrt2 = %.4f\n\n",
              cfg.cells, 4 * cfg.cells * cfg.cells * cfg.cells, cfg.remove,
              static_cast<unsigned long long>(cfg.seed), kDepth);
  std::printf("Reference: k = 1, phi = 0.742, f_tol = 1e-13, delta_d = 1e-4 (linear cut for the linear "
              "columns, nonlinear cut for the nonlinear ones). Relative L2 over the common finite points "
              "of the rescaled central cut sigma h^2 / F.\n\n");

  // The reference carries the whole delta_d sweep (linear: one solve; nonlinear: one relax each).
  const gp::PackingSpec ref_spec = base_spec(cfg);
  const Outcome ref = run_case(ref_spec, dd_sweep, true);
  note_failure("reference", ref);
  if (!ref.ok) {
    std::printf("reference failed: %s\n", ref.message.c_str());
    return 1;
  }

  // ---- k sweep ----
  std::printf("## k sweep (phi = 0.742, delta_d = 1e-4)\n\n");
  std::printf("| k | f_tol | status | NaN | FIRE iters | z | max abs dx vs k=1 (d) | same, translation removed | bit-identical | CG iters | "
              "linear vs ref | NL FIRE iters | NL vs NL ref | NL vs linear | s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  struct KCase { double k; bool scaled; std::size_t max_steps; };
  const std::vector<KCase> kcases{{1e-2, true, 1000000}, {1e-1, true, 1000000}, {1.0, true, 1000000},
                                  {10.0, true, 1000000}, {1e2, true, 1000000}, {1e3, true, 1000000},
                                  {1.0 / 16, true, 1000000}, {16.0, true, 1000000},
                                  {1e-2, false, 1000000}, {1e3, false, 100000}};
  for (const KCase& kc : kcases) {
    gp::PackingSpec s = base_spec(cfg);
    s.k = kc.k;
    s.fire.f_tol = kc.scaled ? 1e-13 * kc.k : 1e-13;
    s.fire.max_steps = kc.max_steps;
    const Outcome o = (kc.k == 1.0 && kc.scaled) ? ref : run_case(s, {dd0}, true);
    char label[64];
    std::snprintf(label, sizeof label, "k = %g, f_tol = %g%s", kc.k, s.fire.f_tol, kc.scaled ? "" : " (unscaled)");
    note_failure(label, o, !kc.scaled && kc.k > 1);
    const PositionDiff dx = position_diff(o, ref);
    std::printf("| %g | %s%s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.1f |\n", kc.k,
                num(s.fire.f_tol).c_str(), kc.scaled ? "" : " (unscaled)", status(o).c_str(), o.nan ? "yes" : "no",
                relax_iters(o).c_str(), z_of(o).c_str(), num(dx.max).c_str(), num(dx.max_no_translation).c_str(),
                o.rp ? (dx.identical ? "yes" : "no") : "–",
                iters_of(o, ResponseMethod::linear, dd0).c_str(),
                num(cut_diff(o, ResponseMethod::linear, dd0, ref, ResponseMethod::linear, dd0)).c_str(),
                iters_of(o, ResponseMethod::nonlinear, dd0).c_str(),
                num(cut_diff(o, ResponseMethod::nonlinear, dd0, ref, ResponseMethod::nonlinear, dd0)).c_str(),
                num(cut_diff(o, ResponseMethod::nonlinear, dd0, o, ResponseMethod::linear, dd0)).c_str(), o.seconds);
    std::fflush(stdout);
  }

  // ---- phi sweep ----
  std::printf("\n## phi sweep (k = 1, f_tol = 1e-13, delta_d = 1e-4); phi_fcc = sqrt(2) pi / 6 = %.6f\n\n", kPhiFcc);
  std::printf("| phi - phi_fcc | phi | L' | status | NaN | FIRE iters | z | z_nr | rattlers | mean overlap | CG iters | "
              "linear vs ref | NL FIRE iters | NL vs NL ref | NL vs linear | broken/made | s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (double dphi : {1e-4, 1e-3, 0.742 - kPhiFcc, 1e-2, 1e-1}) {
    const bool is_ref = std::abs(dphi - (0.742 - kPhiFcc)) < 1e-12;
    gp::PackingSpec s = base_spec(cfg);
    s.phi = is_ref ? 0.742 : kPhiFcc + dphi;
    const Outcome o = is_ref ? ref : run_case(s, {dd0}, true);
    note_failure("phi = " + num(s.phi, "%.6f"), o);
    const auto* nl = find_run(o, ResponseMethod::nonlinear, dd0);
    std::printf("| %s | %.6f | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.1f |\n",
                num(dphi, "%.2e").c_str(), s.phi, o.rp ? num(o.rp->packing.box.L, "%.4f").c_str() : "–",
                status(o).c_str(), o.nan ? "yes" : "no", relax_iters(o).c_str(), z_of(o).c_str(),
                o.rp ? num(o.rp->stats.z_nr, "%.4f").c_str() : "–",
                o.rp ? std::to_string(o.rp->stats.rattlers).c_str() : "–",
                o.rp ? num(o.rp->stats.mean_overlap, "%.3e").c_str() : "–",
                iters_of(o, ResponseMethod::linear, dd0).c_str(),
                num(cut_diff(o, ResponseMethod::linear, dd0, ref, ResponseMethod::linear, dd0)).c_str(),
                iters_of(o, ResponseMethod::nonlinear, dd0).c_str(),
                num(cut_diff(o, ResponseMethod::nonlinear, dd0, ref, ResponseMethod::nonlinear, dd0)).c_str(),
                num(cut_diff(o, ResponseMethod::nonlinear, dd0, o, ResponseMethod::linear, dd0)).c_str(),
                nl ? (std::to_string(nl->contacts_broken) + "/" + std::to_string(nl->contacts_made)).c_str() : "–",
                o.seconds);
    std::fflush(stdout);
  }

  // ---- delta_d sweep ----
  std::printf("\n## delta_d sweep (k = 1, phi = 0.742, f_tol = 1e-13)\n\n");
  std::printf("| delta_d | linear vs linear(1e-4) | NL FIRE iters | NL residual max abs F | NL vs linear | (NL vs linear) / delta_d | "
              "broken/made | NL max displacement (d) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::vector<double> plot_x, plot_y;
  for (double dd : dd_sweep) {
    const auto* nl = find_run(ref, ResponseMethod::nonlinear, dd);
    const double dev = cut_diff(ref, ResponseMethod::nonlinear, dd, ref, ResponseMethod::linear, dd);
    if (std::isfinite(dev) && dev > 0) { plot_x.push_back(dd); plot_y.push_back(dev); }
    std::printf("| %g | %s | %s | %s | %s | %s | %s | %s |\n", dd,
                num(cut_diff(ref, ResponseMethod::linear, dd, ref, ResponseMethod::linear, dd0)).c_str(),
                iters_of(ref, ResponseMethod::nonlinear, dd).c_str(), nl ? num(nl->residual).c_str() : "–",
                num(dev).c_str(), num(dev / dd).c_str(),
                nl ? (std::to_string(nl->contacts_broken) + "/" + std::to_string(nl->contacts_made)).c_str() : "–",
                nl ? num(nl->max_displacement).c_str() : "–");
  }
  std::fflush(stdout);

  // ---- the paper's size, one line ----
  if (cfg.reference_line) {
    std::printf("\n## Reference line at the paper's size: C2 (cells = 16, N = 16384, M = 1000), k = 1 and k = 1e3\n\n");
    std::printf("| k | f_tol | status | NaN | FIRE iters | z | max abs dx vs k=1 (d) | same, translation removed | CG iters | "
                "linear k vs k=1 | NL FIRE iters | NL vs linear (delta_d 1e-4) | NL k vs k=1 | s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    gp::PackingSpec s = base_spec(cfg);
    s.cells = 16;
    s.remove = 1000;
    const Outcome c1 = run_case(s, {dd0}, true);
    note_failure("C2, k = 1", c1);
    s.k = 1e3;
    s.fire.f_tol = 1e-13 * s.k;
    const Outcome c3 = run_case(s, {dd0}, true);
    note_failure("C2, k = 1e3", c3);
    for (const Outcome* o : {&c1, &c3}) {
      const double k = o == &c1 ? 1.0 : 1e3;
      const PositionDiff dx = position_diff(*o, c1);
      std::printf("| %g | %g | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.1f |\n", k, 1e-13 * k,
                  status(*o).c_str(), o->nan ? "yes" : "no", relax_iters(*o).c_str(), z_of(*o).c_str(),
                  num(dx.max).c_str(), num(dx.max_no_translation).c_str(), iters_of(*o, ResponseMethod::linear, dd0).c_str(),
                  num(cut_diff(*o, ResponseMethod::linear, dd0, c1, ResponseMethod::linear, dd0)).c_str(),
                  iters_of(*o, ResponseMethod::nonlinear, dd0).c_str(),
                  num(cut_diff(*o, ResponseMethod::nonlinear, dd0, *o, ResponseMethod::linear, dd0)).c_str(),
                  num(cut_diff(*o, ResponseMethod::nonlinear, dd0, c1, ResponseMethod::nonlinear, dd0)).c_str(),
                  o->seconds);
    }
  }

  std::printf("\n## Failures\n\n");
  if (failures.empty()) std::printf("none\n");
  for (const auto& f : failures) std::printf("- %s\n", f.c_str());

  if (!cfg.plot.empty() && plot_x.size() >= 2) {
    gp::render::LinePlot plot;
    plot.title = "Nonlinear against linear response, rescaled central cut at h = 3 sqrt2";
    plot.x = {"δd", "d"};
    plot.y = {"relative L2 difference", "", true};
    plot.log_x = plot.log_y = true;
    gp::render::Series data;
    data.label = "nonlinear vs linear (cells 8, M 125)";
    data.x = plot_x;
    data.y = plot_y;
    data.style.marker = gp::render::Marker::circle;
    plot.series.push_back(data);
    // Guide line: slope 1 through the delta_d = 1e-3 point.
    gp::render::Series guide;
    guide.label = "slope 1";
    guide.style = {{200, 0, 0}, gp::render::Marker::none, false, gp::render::LineStyle::dashed};
    guide.data = false;
    double anchor = NAN;
    for (std::size_t i = 0; i < plot_x.size(); ++i)
      if (plot_x[i] == 1e-3) anchor = plot_y[i];
    if (std::isfinite(anchor)) {
      for (double x : plot_x) { guide.x.push_back(x); guide.y.push_back(anchor * x / 1e-3); }
      plot.series.push_back(guide);
    }
    gp::render::write_line_plot_png(cfg.plot, plot, {{"Software", "greenpack bench/stability_sweep"}});
    std::printf("\nplot written to %s\n", cfg.plot.c_str());
  }
  std::printf("\ntotal %.1f s\n", seconds_since(t_start));
  return unexpected_failures == 0 ? 0 : 1;
}
