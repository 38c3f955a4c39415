#pragma once
// Limited-memory BFGS descent (Nocedal, Math. Comp. 35, 773 (1980)): the relaxation's opt-in
// alternative to FIRE 2.0 (fire.hpp, FireParams::lbfgs_below), between the start or a FIRE
// stretch and the Newton finish.
//
// Each step moves along d = H F, H the inverse-Hessian estimate from the last `memory` steps'
// position and force changes (s_i, y_i), in the compact form of Byrd, Nocedal and Schnabel
// (Math. Prog. 63, 129 (1994)): d is a combination of F and the stored vectors whose
// coefficients follow from a few small matrices of their dot products. So a step makes two
// passes over the particles besides the force pass: one stores the new pair and takes every
// dot product the next step needs, one forms d and moves the particles by it, instead of
// one pass per term of the usual two-loop recursion. The pairs are stored in float: they
// only shape the step; the forces, the step and the line search are double.
//
// Line search without the energy: U along the step s is piecewise quadratic to the order that
// matters here, and for a quadratic the trapezoid rule is exact,
//   U(x + s) - U(x) = -(F(x) + F(x + s)) . s / 2,
// so the Armijo test reads from the two forces' projections on s, which the force pass gives
// for free. A rejected step is cut back to the minimum of the quadratic through the two slopes
// (at least 10 %, at most 50 %). A step never moves a particle by more than max_move.
// Constant external forces (a force source) add a linear term, for which the rule is exact too.
//
// Units: forces k d, displacements d, H in d / (k d). Deterministic for any thread count: every
// pass goes through kernels/core/parallel.hpp, and the small Gram algebra is serial.
#include <cstddef>
#include <span>

#include "kernels/core/packing.hpp"
#include "kernels/interaction/contact_law.hpp"
#include "kernels/minimise/cancellation.hpp"
#include "kernels/neighbours/neighbour_list.hpp"

namespace gp {

struct LbfgsParams {
  std::size_t memory = 5;          // correction pairs kept (C12: 5 took fewer steps than 10)
  double max_move = 0.1;           // largest displacement of a particle in one step, d
  std::size_t max_backtracks = 30; // consecutive cut-backs of one step before giving up
  // Throws std::invalid_argument naming the offending field.
  void validate() const;
};

// When a descent stops short of stalling.
struct LbfgsStop {
  double target = 0;               // return once max|F| < target, k d
  std::size_t max_steps = 0;       // steps allowed
  // Stalled once the lowest max|F| has not halved in this many steps (0: never), as FIRE's
  // stagnation test (FireParams::stagnation_window): round-off ends the descent in seconds.
  std::size_t stagnation_window = 0;
  const CancelFlag* cancel = nullptr;  // read before every step
};

enum class LbfgsStatus { reached, max_steps, stalled, non_finite, cancelled };

struct LbfgsResult {
  LbfgsStatus status = LbfgsStatus::max_steps;
  std::size_t iterations = 0;      // steps taken (accepted)
  std::size_t force_evals = 0;     // force-kernel calls, cut-backs included
  std::size_t backtracks = 0;      // trial steps cut back
  std::size_t resets = 0;          // memory dropped because d was not a descent direction
  std::size_t capped = 0;          // steps cut to max_move
  double max_force = 0;            // at the returned positions, k d
};

// Descends from p until max|F| < stop.target, at most stop.max_steps steps. `forces` (3N) holds
// F at p on entry and on return; nlist must be valid for p and stays valid (updated as p
// moves). Positions stay in [0, L). On `stalled` (a step cut back max_backtracks times, no
// descent direction even from F itself, or no progress within the stagnation window) p is the
// last accepted state. `external`: constant forces (3N, k d) added to the contact forces, as
// in minimise_fire.
LbfgsResult descend_lbfgs(Packing& p, NeighbourList& nlist, const ContactLaw& law, std::span<double> forces,
                          const LbfgsStop& stop, const LbfgsParams& params, std::span<const double> external = {});

}  // namespace gp
