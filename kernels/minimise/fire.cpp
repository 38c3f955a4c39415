#include "kernels/minimise/fire.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/core/parallel.hpp"
#include "kernels/minimise/fold.hpp"

namespace gp {

void FireParams::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0))
      throw std::invalid_argument(std::string("FIRE ") + name + " must be finite and positive");
  };
  positive(f_tol, "f_tol");
  positive(dt_start, "dt_start");
  positive(dt_max, "dt_max");
  positive(dt_min, "dt_min");
  positive(skin, "skin");
  if (!(lbfgs_below >= 0)) throw std::invalid_argument("FIRE lbfgs_below (the L-BFGS hand-over) must be non-negative");
  lbfgs.validate();
  newton.validate();
  if (max_steps == 0) throw std::invalid_argument("FIRE max_steps must be at least 1");
  if (!(dt_min <= dt_start && dt_start <= dt_max))
    throw std::invalid_argument("FIRE time steps must satisfy dt_min <= dt_start <= dt_max");
  if (!(f_inc > 1 && f_dec > 0 && f_dec < 1 && alpha_start > 0 && alpha_start < 1 &&
        f_alpha > 0 && f_alpha <= 1 && n_delay >= 0 && max_uphill > 0))
    throw std::invalid_argument("FIRE adaptation parameters out of range");
}

std::string FireResult::describe(const FireParams& params) const {
  std::ostringstream s;
  s.precision(3);
  switch (status) {
    case FireStatus::converged:
      s << "converged: max|F| = " << final.max_force << " < f_tol = " << params.f_tol << " in "
        << iterations << " steps";
      if (lbfgs.steps) s << ", " << lbfgs.steps << " L-BFGS steps";
      if (newton.steps) s << " and " << newton.steps << " Newton steps";
      break;
    case FireStatus::max_steps:
      // iterations counts MD steps; each hand-over to Newton took one of the max_steps too.
      s << "did not converge: max|F| = " << final.max_force << " > f_tol = " << params.f_tol
        << " within max_steps = " << params.max_steps << " (" << iterations << " FIRE steps";
      if (lbfgs.steps) s << ", " << lbfgs.steps << " L-BFGS steps";
      if (newton.handovers) s << ", " << newton.handovers << (newton.handovers == 1 ? " Newton hand-over" : " Newton hand-overs");
      s << ")";
      break;
    case FireStatus::stalled:
      s << "stalled: " << params.max_uphill << " consecutive uphill steps at step " << iterations
        << ", max|F| = " << final.max_force;
      break;
    case FireStatus::stagnated:
      s << "stagnated: max|F| stopped decreasing at " << lowest_max_force << " (the floor reached), above f_tol = "
        << params.f_tol << ": it did not halve in " << params.stagnation_window << " steps (at step " << iterations
        << "); an f_tol below the round-off floor of this packing cannot be met";
      break;
    case FireStatus::non_finite:
      s << "diverged: non-finite energy or forces at step " << iterations;
      break;
    case FireStatus::cancelled:
      s << "cancelled at step " << iterations << ", max|F| = " << final.max_force;
      break;
  }
  return s.str();
}

void require_converged(const FireResult& result, const FireParams& params, const std::string& context) {
  if (result.status == FireStatus::cancelled) throw Cancelled(context + ": cancelled");
  if (!result.converged()) throw ConvergenceError(context + ": " + result.describe(params));
}

namespace {

// FIRE's velocity and position update over all particles: v <- keep (v + dt F) + mix F, then
// x <- x + dt v, folded back into [0, L). Returns max_i |v_i|^2 of the new velocities.
// Each chunk runs as flat loops over its components, which the compiler vectorises (the
// arrays never alias); the rare coordinate that left the box is folded in a second loop.
// The arithmetic is the per-component one, so the bits do not depend on the vectorisation.
double kick_mix_drift(Packing& p, std::span<const double> f, std::span<double> v, double dt,
                      double keep, double mix) {
  const PeriodicBox box = p.box;
  const double* __restrict force = f.data();
  double* __restrict velocity = v.data();
  double* __restrict x = p.positions.data();
  return reduce_particle_ranges(
      p.positions.size() / 3, 0.0,
      [=](std::size_t begin, std::size_t end, double& max_speed2) {
        const std::size_t c0 = 3 * begin, c1 = 3 * end;
        int outside = 0;
        for (std::size_t c = c0; c < c1; ++c) {
          const double vk = velocity[c] + dt * force[c];
          const double vc = keep * vk + mix * force[c];
          velocity[c] = vc;
          const double xc = x[c] + dt * vc;
          x[c] = xc;
          outside |= (xc < 0) | (xc >= box.L);
        }
        if (outside)
          for (std::size_t c = c0; c < c1; ++c)
            x[c] = fold_into_box(box, x[c]);
        for (std::size_t c = c0; c < c1; c += 3) {
          const double v2 = velocity[c] * velocity[c] + velocity[c + 1] * velocity[c + 1] +
                            velocity[c + 2] * velocity[c + 2];
          max_speed2 = std::max(max_speed2, v2);
        }
      },
      [](double& a, double b) { a = std::max(a, b); });
}

}  // namespace

FireResult minimise_fire(Packing& p, const ContactLaw& law, const FireParams& params,
                         std::span<const double> external) {
  params.validate();
  validate(p);
  if (!external.empty() && external.size() != p.positions.size())
    throw std::invalid_argument("FIRE: external forces have " + std::to_string(external.size()) +
                                " components for " + std::to_string(p.size()) + " particles");
  for (double x : external)
    if (!std::isfinite(x)) throw std::invalid_argument("FIRE: an external force is not finite");
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n3 = p.positions.size();
  const double time_unit = 1.0 / std::sqrt(law_stiffness(law));  // sqrt(m/k) with m = 1
  const double dt_max = params.dt_max * time_unit, dt_min = params.dt_min * time_unit;
  double dt = params.dt_start * time_unit;
  double alpha = params.alpha_start;
  std::vector<double> f(n3), v(n3, 0.0);
  NeighbourList nlist(params.skin);
  nlist.build(p);

  // Positions stay in [0, L) at every step, so the returned state is exactly the evaluated one.
  const PeriodicBox box = p.box;
  FireResult result;
  ForcePowers pw;  // max|F| and F.v, |F|^2, |v|^2 at the current positions and velocities
  auto evaluate = [&] {  // nlist must be valid for the current positions
    pw = compute_forces_and_powers(p, nlist, law, f, v, external);
    ++result.force_evals;
  };
  auto finish = [&](FireStatus status) {
    // Energy and virial of the result; the forces are recomputed by the same arithmetic, so
    // the residual is the one the convergence test saw.
    result.final = compute_forces(p, nlist, law, f, external);
    result.lowest_max_force = std::min(result.lowest_max_force, result.final.max_force);
    result.status = std::isfinite(result.final.energy) ? status : FireStatus::non_finite;
    result.neighbour_builds = nlist.builds();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };

  evaluate();
  result.lowest_max_force = pw.max_force;
  // Stagnation test (FireParams::stagnation_window): the lowest max|F| at the window's start.
  double window_lowest = pw.max_force;
  std::size_t window_start = 0;
  int n_positive = 0, n_negative = 0;
  double newton_below = params.newton.start_below;
  double lbfgs_below = params.lbfgs_below;
  // FIRE from rest at the current positions, after another method moved them (Newton, L-BFGS).
  auto start_afresh = [&] {
    std::fill(v.begin(), v.end(), 0.0);
    dt = params.dt_start * time_unit;
    alpha = params.alpha_start;
    n_positive = 0;
    evaluate();
  };
  // An upper bound on every particle's displacement since the list's build, in d: the sum
  // over steps of the step's largest drift |dt v_i|, plus a rounding allowance for x + dt v
  // (ulps of coordinates < L, far below this). The exact check, a pass over the positions
  // at the build, runs only once the bound passes skin/2, so the list rebuilds at the very
  // steps an exact check every step would pick, and the update pass streams three arrays,
  // not four. Steps that move particles otherwise (half step back, Newton) reset the bound
  // to the exact displacement.
  constexpr double rounding_allowance = 1e-12;
  double drift_bound = 0;
  auto check_list = [&] {
    const double exact2 = nlist.max_displacement_squared(p);
    drift_bound = nlist.update(p, exact2) ? 0.0 : std::sqrt(exact2);
  };
  for (std::size_t step = 0;; ++step) {
    if (!std::isfinite(pw.ff) || !std::isfinite(pw.vv)) return finish(FireStatus::non_finite);
    if (pw.max_force < params.f_tol) return finish(FireStatus::converged);
    if (cancel_requested(params.cancel)) return finish(FireStatus::cancelled);
    result.lowest_max_force = std::min(result.lowest_max_force, pw.max_force);
    if (params.stagnation_window && step - window_start >= params.stagnation_window) {
      if (!(result.lowest_max_force < 0.5 * window_lowest)) return finish(FireStatus::stagnated);
      window_lowest = result.lowest_max_force;
      window_start = step;
    }
    if (pw.max_force < newton_below) {
      const NewtonResult nr =
          polish_newton(p, nlist, law, params.f_tol, pw.max_force, params.newton, external, params.cancel);
      NewtonTotals& t = result.newton;
      ++t.handovers;
      t.steps += nr.steps;
      t.rejected += nr.rejected;
      t.cg_iterations += nr.cg_iterations;
      const std::size_t evals = 1 + nr.steps + 2 * nr.rejected;  // polish_newton's own
      t.force_evals += evals;
      result.force_evals += evals;
      if (nr.converged) return finish(FireStatus::converged);
      if (nr.cancelled) return finish(FireStatus::cancelled);
      newton_below = 0.1 * nr.max_force;
      check_list();
      if (nr.steps) {  // the descent starts afresh from the Newton iterate
        start_afresh();
        ++t.force_evals;
        continue;
      }
    }
    if (pw.max_force < lbfgs_below) {
      // L-BFGS down to the Newton hand-over (or f_tol), on the steps left of max_steps.
      LbfgsStop stop;
      stop.target = std::max(params.f_tol, newton_below);
      stop.max_steps = params.max_steps - std::min(params.max_steps, step + result.lbfgs.steps);
      stop.stagnation_window = params.stagnation_window;
      stop.cancel = params.cancel;
      const LbfgsResult lr = descend_lbfgs(p, nlist, law, f, stop, params.lbfgs, external);
      LbfgsTotals& t = result.lbfgs;
      ++t.handovers;
      t.steps += lr.iterations;
      t.backtracks += lr.backtracks;
      t.force_evals += lr.force_evals;
      result.force_evals += lr.force_evals;
      result.lowest_max_force = std::min(result.lowest_max_force, lr.max_force);
      // The residual for the tests above; FIRE's sums are taken afresh if it goes on (a stall).
      pw = ForcePowers{lr.max_force, 0, 0, 0};
      check_list();  // the drift bound, exact again after L-BFGS's moves
      switch (lr.status) {
        case LbfgsStatus::non_finite: return finish(FireStatus::non_finite);
        case LbfgsStatus::max_steps: return finish(FireStatus::max_steps);
        case LbfgsStatus::cancelled: return finish(FireStatus::cancelled);
        case LbfgsStatus::reached: continue;  // converged, or the Newton finish
        case LbfgsStatus::stalled: break;
      }
      // Stalled: FIRE goes on from here, afresh, and hands over again a decade lower.
      ++t.stalls;
      lbfgs_below = 0.1 * lr.max_force;
      start_afresh();
      continue;
    }
    // The L-BFGS steps count against max_steps as FIRE's do.
    if (step + result.lbfgs.steps >= params.max_steps) return finish(FireStatus::max_steps);

    // alpha of the mixing: the value at the start of the step, before it adapts below (as in
    // the FIRE 2.0 authors' LAMMPS implementation, min_fire.cpp).
    const bool downhill = pw.fv > 0;
    const double alpha_mix = alpha;
    // FIRE mixing v <- (1 - alpha) v + alpha |v| F/|F|, applied to the kicked velocity below,
    // with |v| taken before the kick (LAMMPS's min_fire: scale2 = alpha |v| / |F| from this
    // step's sums). The paper's |v| after the kick took 39 % more C2 steps (1729 against 1241;
    // docs/benchmarks.md). On an uphill step v = 0 and there is no mixing.
    double keep = 1.0, mix = 0.0;
    if (downhill && pw.ff > 0) {
      keep = 1 - alpha_mix;
      mix = alpha_mix * std::sqrt(pw.vv / pw.ff);
    }
    if (downhill) {
      n_negative = 0;
      if (++n_positive > params.n_delay) {
        dt = std::min(dt * params.f_inc, dt_max);
        alpha *= params.f_alpha;
      }
    } else {
      n_positive = 0;
      ++result.uphill_steps;
      if (++n_negative > params.max_uphill) return finish(FireStatus::stalled);
      if (!(params.initial_delay && step < static_cast<std::size_t>(params.n_delay))) {
        if (dt * params.f_dec >= dt_min) dt *= params.f_dec;
        alpha = params.alpha_start;
      }
      const double back = params.half_step_back ? 0.5 * dt : 0.0;
      for_each_particle(n3 / 3, [&](std::size_t i) {
        for (std::size_t c = 3 * i; c < 3 * i + 3; ++c) {
          p.positions[c] = fold_into_box(box, p.positions[c] - back * v[c]);
          v[c] = 0;
        }
      });
      // The kick below must use the forces where the particles now are, not where they were
      // before the half step back: one extra evaluation per uphill step.
      if (params.half_step_back) {
        check_list();
        evaluate();
        if (pw.max_force < params.f_tol) return finish(FireStatus::converged);
      }
    }
    // One pass: semi-implicit Euler kick, mixing, drift, and the step's largest |v_i|^2 for
    // the drift bound (so the list's staleness check needs no pass of its own).
    const double max_v2 = kick_mix_drift(p, f, v, dt, keep, mix);
    drift_bound += dt * std::sqrt(max_v2) + rounding_allowance;
    if (!(drift_bound <= 0.5 * nlist.skin())) check_list();  // also for a NaN velocity
    ++result.iterations;
    evaluate();
  }
}

}  // namespace gp
