#pragma once
// Newton's method for the last decades of a relaxation, where FIRE is slowest.
//
// Near a minimum with a settled contact network, U is smooth and its Hessian H positive on the
// non-rattlers (translations aside), so the step H dx = F converges quadratically: from
// max|F| ~ 1e-6 to 1e-13 in two steps, where FIRE needs 690 (C2). Each step is one
// conjugate-gradient solve with the response's Hessian operator (hessian.hpp) over the
// contacts among non-rattlers at the current positions; the rattlers, which at a minimum touch
// nothing, are moved off their contacts. A step is kept only if it cuts max|F| by at least
// `min_decrease`; otherwise the positions are restored and the caller goes back to FIRE (the
// contact network was still changing).
//
// Units: forces k d, displacements d. Deterministic for any thread count (every kernel used is).
#include <cstddef>
#include <span>
#include <string>

#include "kernels/interaction/contact_law.hpp"
#include "kernels/minimise/cancellation.hpp"
#include "kernels/neighbours/neighbour_list.hpp"
#include "kernels/core/packing.hpp"

namespace gp {

struct NewtonParams {
  double start_below = 1e-6;   // FIRE hands over once max|F| < start_below, k d (0: never)
  double min_cg_tol = 1e-4;    // CG relative tolerance of a step, at its tightest
  double min_decrease = 0.1;   // keep a step only if max|F| falls below this fraction of before
  std::size_t max_steps = 8;   // Newton steps per hand-over
  // Throws std::invalid_argument naming the offending field.
  void validate() const;
};

struct NewtonResult {
  bool converged = false;          // max|F| < f_tol at the returned positions
  std::size_t steps = 0;           // steps kept
  std::size_t rejected = 0;        // steps tried and undone (0 or 1)
  std::size_t cg_iterations = 0;   // over all steps, kept or not
  double max_force = 0;            // at the returned positions, k d
  bool cancelled = false;          // `cancel` was set (p holds the steps kept before)
  std::string stopped;             // why it handed back, when it did not converge
};

// Newton steps from p (whose max|F| is `max_force`, evaluated with `nlist`) until
// max|F| < f_tol, a step fails to decrease it enough, or max_steps. p keeps only the kept
// steps; nlist stays valid for p (it is updated or rebuilt as the positions move).
// `external`: constant forces (3N, k d) added to the contact forces, as in minimise_fire.
// `cancel` (cancellation.hpp) is read before each step and by the CG solves.
NewtonResult polish_newton(Packing& p, NeighbourList& nlist, const ContactLaw& law, double f_tol,
                           double max_force, const NewtonParams& params, std::span<const double> external = {},
                           const CancelFlag* cancel = nullptr);

}  // namespace gp
