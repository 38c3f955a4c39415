// How the solvers stop when they cannot or may not go on: stagnation at the round-off floor,
// cancellation (kernels/minimise/cancellation.hpp), and what their messages say.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "kernels/minimise/fire.hpp"
#include "kernels/response/linear_response.hpp"
#include "kernels/response/perturbation.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

Packing defected(int cells, double fraction, std::uint64_t seed) {
  const Packing lattice = make_fcc({cells, 0.742});
  return remove_sites(lattice, static_cast<std::size_t>(fraction * static_cast<double>(lattice.size())), seed, 0.742);
}

const Packing& relaxed() {
  static const Packing p = [] {
    Packing q = defected(4, 0.1, 5);
    const FireResult r = minimise_fire(q, HookeanContact{1.0}, FireParams{});
    if (!r.converged()) throw std::runtime_error("fixture did not relax");
    return q;
  }();
  return p;
}

// Relaxes a small defected packing towards an f_tol far below its round-off floor.
FireResult relax_below_round_off(FireParams& params, std::size_t max_steps) {
  Packing p = defected(3, 0.05, 1);
  params.f_tol = 1e-20;
  params.max_steps = max_steps;
  return minimise_fire(p, HookeanContact{1.0}, params);
}

}  // namespace

TEST(Stagnation, AToleranceBelowRoundOffStopsAtTheFloorNotAtMaxSteps) {
  FireParams params;
  const FireResult r = relax_below_round_off(params, 1000000);
  ASSERT_EQ(r.status, FireStatus::stagnated) << r.describe(params);
  EXPECT_LT(r.iterations, 5 * params.stagnation_window);
  EXPECT_GT(r.lowest_max_force, params.f_tol);
  EXPECT_LT(r.lowest_max_force, 1e-13);  // the floor: where a converged relaxation ends
  EXPECT_LE(r.lowest_max_force, r.final.max_force);
  const std::string text = r.describe(params);
  EXPECT_NE(text.find("the floor reached"), std::string::npos) << text;
  EXPECT_NE(text.find("f_tol = 1e-20"), std::string::npos) << text;
  EXPECT_THROW(require_converged(r, params, "relax (test)"), ConvergenceError);
  // Without the test the same relaxation runs to its step limit.
  params.stagnation_window = 0;
  EXPECT_EQ(relax_below_round_off(params, 3 * FireParams{}.stagnation_window).status, FireStatus::max_steps);
}

TEST(Stagnation, ARelaxationWithAPlateauIsUntouchedByTheDefaultWindow) {
  // This packing's max|F| stays above half its lowest value for more than 200 steps on the way
  // down (a window of 200 stops it), yet converges: the default window reproduces every step
  // of the run without the test, to the bit.
  const Packing start = defected(5, 0.3, 2);
  Packing a = start, b = start, c = start;
  FireParams with, without, short_window;
  without.stagnation_window = 0;
  short_window.stagnation_window = 200;
  EXPECT_EQ(minimise_fire(c, HookeanContact{1.0}, short_window).status, FireStatus::stagnated);
  const FireResult ra = minimise_fire(a, HookeanContact{1.0}, with);
  const FireResult rb = minimise_fire(b, HookeanContact{1.0}, without);
  ASSERT_TRUE(ra.converged()) << ra.describe(with);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(a.positions, b.positions);
}

TEST(StepLimit, TheMessageNamesMaxStepsAsGiven) {
  // A Newton hand-over takes one of the max_steps without an MD step.
  FireParams params;
  const FireResult r = relax_below_round_off(params, 2000);
  ASSERT_EQ(r.status, FireStatus::max_steps);
  ASSERT_GT(r.newton.handovers, 0u);
  EXPECT_LT(r.iterations, params.max_steps);
  const std::string text = r.describe(params);
  EXPECT_NE(text.find("within max_steps = 2000"), std::string::npos) << text;
}

TEST(Cancellation, FireStopsWithinAStepAndReturnsTheStateReachedSoFar) {
  const Packing start = defected(10, 0.3, 3);
  FireParams params;
  params.newton.start_below = 0;  // FIRE alone: a long run
  params.f_tol = 1e-14;
  CancelFlag cancel{false};
  params.cancel = &cancel;
  Packing p = start;
  std::chrono::steady_clock::time_point set_at;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    set_at = std::chrono::steady_clock::now();
    cancel = true;
  });
  const FireResult r = minimise_fire(p, HookeanContact{1.0}, params);
  const auto returned_at = std::chrono::steady_clock::now();
  canceller.join();
  ASSERT_EQ(r.status, FireStatus::cancelled) << r.describe(params);
  EXPECT_LT(returned_at - set_at, std::chrono::milliseconds(500));
  EXPECT_GT(r.iterations, 0u);
  EXPECT_THROW(require_converged(r, params, "relax (test)"), Cancelled);
  // The state is the one FIRE reaches in that many steps.
  Packing q = start;
  FireParams limited = params;
  limited.cancel = nullptr;
  limited.max_steps = r.iterations;
  EXPECT_EQ(minimise_fire(q, HookeanContact{1.0}, limited).status, FireStatus::max_steps);
  EXPECT_EQ(p.positions, q.positions);
}

TEST(Cancellation, ConjugateGradientsAndNewtonStopToo) {
  CancelFlag cancel{true};
  const Packing& p = relaxed();
  const Source source = inflation_source(p, central_particle(p), source_particles(p, 0.0));
  CgParams cg;
  cg.cancel = &cancel;
  const LinearResponse lr = linear_response(p, source, HookeanContact{1.0}, cg);
  EXPECT_EQ(lr.solve.status, CgStatus::cancelled);
  EXPECT_EQ(lr.solve.iterations, 0u);
  EXPECT_THROW(require_converged(lr.solve, cg, "perturb (test)"), Cancelled);
  // Newton's hand-over: FIRE with the flag set reports cancelled, not converged.
  Packing q = defected(4, 0.1, 5);
  FireParams params;
  params.cancel = &cancel;
  EXPECT_EQ(minimise_fire(q, HookeanContact{1.0}, params).status, FireStatus::cancelled);
  NeighbourList nlist(params.skin);
  nlist.build(q);
  std::vector<double> f(q.positions.size());
  const double max_force = compute_forces_only(q, nlist, HookeanContact{1.0}, f);
  const NewtonResult nr = polish_newton(q, nlist, HookeanContact{1.0}, 1e-13, max_force, NewtonParams{}, {}, &cancel);
  EXPECT_TRUE(nr.cancelled);
  EXPECT_FALSE(nr.converged);
  EXPECT_EQ(nr.steps, 0u);
}

TEST(RoundOff, ACgToleranceBelowPrecisionIsReportedAsSuchNotAsANonRigidNetwork) {
  const Packing& p = relaxed();
  const Source source = inflation_source(p, central_particle(p), source_particles(p, 0.0));
  CgParams cg;
  cg.rel_tol = 1e-300;
  const LinearResponse lr = linear_response(p, source, HookeanContact{1.0}, cg);
  ASSERT_FALSE(lr.solve.converged());
  const std::string text = lr.solve.describe(cg);
  EXPECT_NE(text.find("double precision"), std::string::npos) << text;
  EXPECT_EQ(text.find("not rigid"), std::string::npos) << text;
}

}  // namespace gp
