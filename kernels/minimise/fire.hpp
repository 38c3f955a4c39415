#pragma once
// FIRE 2.0 energy minimisation at fixed box, with a Newton finish (Guenole et al., Comput. Mater. Sci. 173, 109584
// (2020), Algorithm 2: semi-implicit Euler, mixing after the velocity update, half step back
// and velocity reset on uphill steps, initial delay).
//
// Details where the paper leaves a choice, settled by measurement (docs/benchmarks.md):
// - uphill step (P = F.v <= 0): dt shrinks, x -= dt_new v / 2, v = 0, and the forces are
//   re-evaluated at the stepped-back positions before the kick (as LAMMPS's min_fire does;
//   kicking with the forces of the pre-step-back positions cost ~20 % more steps on C2);
// - mixing uses alpha before this step's adaptation and |v| before the kick, both as LAMMPS
//   (the paper's |v| after the kick took 39 % more C2 steps and 16 % more C12 steps);
// - no per-step displacement cap (LAMMPS's dmax 0.1 d never binds for these packings);
// - dt_start 0.05 and dt_max 0.5: dt_max 0.3 or 0.7 and dt_start 0.1 or 0.2 were tried on C2
//   and C12 and lost on one or the other (C12, a disordered packing, is path dependent).
//
// Units: times in sqrt(m/k), k the law's stiffness prefactor (contact_law.hpp); the time
// steps below are scaled by 1/sqrt(k) internally, so the defaults are right for any k. Masses are all m = 1.
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

#include "kernels/interaction/forces.hpp"
#include "kernels/minimise/cancellation.hpp"
#include "kernels/minimise/lbfgs.hpp"
#include "kernels/minimise/newton_polish.hpp"

namespace gp {

struct FireParams {
  double f_tol = 1e-13;            // converged when max_i |F_i| < f_tol, units k d
  std::size_t max_steps = 1000000; // MD steps before giving up
  double dt_start = 0.05;          // initial time step, sqrt(m/k)
  double dt_max = 0.5;             // tmax = 10 dt_start (LAMMPS tmax 10)
  double dt_min = 0.001;           // tmin = 0.02 dt_start (LAMMPS tmin 0.02)
  int n_delay = 20;                // steps with P > 0 before dt may grow (delaystep)
  double f_inc = 1.1;              // dtgrow
  double f_dec = 0.5;              // dtshrink
  double alpha_start = 0.25;       // alpha0
  double f_alpha = 0.99;           // alphashrink
  int max_uphill = 2000;           // consecutive P <= 0 steps before declaring a stall
  // Stagnation: every stagnation_window steps the lowest max|F| so far must have fallen below
  // half of the lowest one stagnation_window steps before, else FIRE stops with status
  // stagnated, so an f_tol below the packing's round-off floor (~1e-15 k d) fails in seconds
  // instead of running all of max_steps. Relaxations do have plateaus: the longest measured
  // (docs/stability.md) needed a window between 1600 and 3200 steps (C12, N = 10384), so the
  // default leaves a factor 6. 0: never. A relaxation that converges within it is unchanged.
  std::size_t stagnation_window = 20000;
  bool initial_delay = true;       // no dt shrink during the first n_delay steps
  bool half_step_back = true;      // x -= dt v / 2 on an uphill step
  double skin = 0.3;               // neighbour-list skin, d
  // L-BFGS (lbfgs.hpp) instead of FIRE once max|F| < lbfgs_below, k d: 0, the default, FIRE
  // throughout; inf from the start. Opt-in: it takes fewer force evaluations but reaches
  // other minima than FIRE (docs/benchmarks.md, "L-BFGS"). Where L-BFGS stalls, FIRE goes on
  // from there and hands back a decade lower; the Newton finish follows either.
  double lbfgs_below = 0;
  LbfgsParams lbfgs;
  // The finish: Newton steps once max|F| < newton.start_below (newton_polish.hpp). A step
  // that does not pay is undone and the descent goes on; it tries again a decade lower.
  NewtonParams newton;
  // Read every step; once set, FIRE returns with status cancelled (cancellation.hpp). Not a
  // parameter of the result, so not part of any cache key.
  const CancelFlag* cancel = nullptr;

  // Throws std::invalid_argument naming the offending field.
  void validate() const;
};

enum class FireStatus { converged, max_steps, stalled, stagnated, non_finite, cancelled };

struct NewtonTotals {
  std::size_t handovers = 0;       // times FIRE handed over to Newton
  std::size_t steps = 0;           // Newton steps kept
  std::size_t rejected = 0;        // Newton steps undone (FIRE went on)
  std::size_t cg_iterations = 0;   // of all Newton steps
  std::size_t force_evals = 0;     // force-kernel calls of the hand-overs, FIRE's restart included
};

struct LbfgsTotals {
  std::size_t handovers = 0;       // times FIRE handed over to L-BFGS
  std::size_t steps = 0;           // L-BFGS steps
  std::size_t backtracks = 0;      // trial steps cut back
  std::size_t force_evals = 0;     // force-kernel calls of L-BFGS
  std::size_t stalls = 0;          // hand-overs that ended with FIRE taking over again
};

struct FireResult {
  FireStatus status = FireStatus::max_steps;
  std::size_t iterations = 0;      // MD steps taken
  // force-kernel calls: 1 + iterations + uphill_steps + lbfgs.force_evals + newton.force_evals
  // (+ 1 for each FIRE restart after a stalled L-BFGS)
  std::size_t force_evals = 0;
  std::size_t uphill_steps = 0;    // steps with P = F.v <= 0 (each re-evaluates the forces)
  std::size_t neighbour_builds = 0;
  LbfgsTotals lbfgs;               // the L-BFGS descent's share of the work
  NewtonTotals newton;             // the finish's share of the work
  ForceSummary final;              // energy, virial, residual max|F| at the returned state
  double lowest_max_force = 0;     // the lowest max|F| of any evaluated state (the floor reached)
  double seconds = 0;              // wall time

  bool converged() const { return status == FireStatus::converged; }
  // One line saying what happened, e.g. "did not converge: max|F| = 3e-9 > f_tol = 1e-13 within
  // max_steps = 1000000".
  std::string describe(const FireParams& params) const;
};

// Minimises U over positions in place, keeping them in [0, L). Throws std::invalid_argument
// for an invalid packing or parameters (see validate); otherwise never throws for physics
// reasons: a NaN or a stall is reported in the status, so callers can name the stage and
// realisation (see require_converged).
// `external`: constant forces (3N, k d) added to the contact forces, as a force source applies
// them (kernels/response/source.hpp); empty for none. The convergence test is on the total
// force; the energy reported is the contacts'.
FireResult minimise_fire(Packing& p, const ContactLaw& law, const FireParams& params,
                         std::span<const double> external = {});

// Throws gp::ConvergenceError("<context>: <describe>") unless the result converged, and
// gp::Cancelled("<context>: cancelled") if it was cancelled.
struct ConvergenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
void require_converged(const FireResult& result, const FireParams& params, const std::string& context);

}  // namespace gp
