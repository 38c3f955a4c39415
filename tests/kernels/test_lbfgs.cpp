// The L-BFGS descent (kernels/minimise/lbfgs.hpp), alone and as the relaxation's opt-in
// method (FireParams::lbfgs_below), against independent truths: the compressed crystal's
// known minimum, the brute-force energy, conservation of the centre of mass, and FIRE.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kernels/interaction/forces.hpp"
#include "kernels/minimise/fire.hpp"
#include "kernels/minimise/lbfgs.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

const HookeanContact spring{1.0};

Packing defected(int cells, std::size_t removed, std::uint64_t seed) {
  return remove_sites(make_fcc({cells, 0.742}), removed, seed, 0.742);
}

std::vector<double> forces_of(const Packing& p, const NeighbourList& nlist) {
  std::vector<double> f(p.positions.size());
  compute_forces_only(p, nlist, spring, f);
  return f;
}

LbfgsStop stop_at(double target, std::size_t max_steps) {
  LbfgsStop s;
  s.target = target;
  s.max_steps = max_steps;
  return s;
}

}  // namespace

TEST(Lbfgs, ReturnsAPerturbedCrystalToTheLatticeShiftedByTheMeanDisplacement) {
  // The compressed FCC crystal is the minimum, unique up to a translation. Every step is a
  // combination of forces, which sum to zero, so the centre of mass does not move: a crystal
  // with one particle displaced by a must relax to the lattice shifted by a / N.
  const Packing lattice = make_fcc({4, 0.742});
  Packing p = lattice;
  const Vec3 a{0.03, -0.02, 0.012};
  for (int c = 0; c < 3; ++c) p.positions[c] = p.box.wrap(p.positions[c] + a[c]);
  const FireParams params = test::lbfgs_from_start(false);
  const FireResult r = minimise_fire(p, spring, params);
  ASSERT_TRUE(r.converged()) << r.describe(params);
  EXPECT_EQ(r.iterations, 0u) << "FIRE should not have run";
  EXPECT_GT(r.lbfgs.steps, 0u);
  EXPECT_EQ(r.newton.handovers, 0u);
  const double n = static_cast<double>(p.size());
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double expected = lattice.positions[3 * i + c] + a[c] / n;
      worst = std::max(worst, std::abs(p.box.minimum_image(p.positions[3 * i + c] - expected)));
    }
  EXPECT_LT(worst, 1e-9);
}

template <class Law>
class LbfgsLaws : public ::testing::Test {};
TYPED_TEST_SUITE(LbfgsLaws, test::AllLaws, test::LawName);

TYPED_TEST(LbfgsLaws, ReachesATrueMinimumWithoutTheNewtonFinish) {
  Packing p = defected(5, 50, 3);
  const FireParams params = test::lbfgs_from_start(false);
  const FireResult r = minimise_fire(p, TypeParam{1.0}, params);
  ASSERT_TRUE(r.converged()) << r.describe(params);
  EXPECT_LT(r.final.max_force, 1e-13);
  EXPECT_EQ(r.force_evals, 1 + r.lbfgs.force_evals);  // no FIRE step, no Newton step
  EXPECT_NO_THROW(validate(p));                       // positions in [0, L)
  EXPECT_EQ(test::not_a_minimum<TypeParam>(p, 1.0, r.final.energy, 5), "");
}

TEST(Lbfgs, TakesFewerForceEvaluationsThanFireToTheSameResidual) {
  // Why it exists: 1.5x or more fewer here (docs/benchmarks.md has the full-size figures).
  const Packing start = defected(6, 86, 5);
  Packing a = start, b = start;
  const FireResult rf = minimise_fire(a, spring, FireParams{});
  const FireResult rl = minimise_fire(b, spring, test::lbfgs_from_start());
  ASSERT_TRUE(rf.converged() && rl.converged());
  EXPECT_EQ(rf.lbfgs.handovers, 0u);
  EXPECT_LT(3 * rl.force_evals, 2 * rf.force_evals) << "L-BFGS " << rl.force_evals << ", FIRE " << rf.force_evals;
}

TEST(Lbfgs, AHandOverFromFireReachesTheSameKindOfMinimum) {
  // FIRE first, L-BFGS below max|F| = 1e-3, the Newton finish: every stage runs.
  Packing p = defected(5, 50, 4);
  FireParams params;
  params.lbfgs_below = 1e-3;
  const FireResult r = minimise_fire(p, spring, params);
  ASSERT_TRUE(r.converged()) << r.describe(params);
  EXPECT_GT(r.iterations, 0u);
  EXPECT_GE(r.lbfgs.handovers, 1u);
  EXPECT_GT(r.lbfgs.steps, 0u);
  EXPECT_EQ(test::not_a_minimum<HookeanContact>(p, 1.0, r.final.energy, 6), "");
}

TEST(Lbfgs, BitIdenticalForOneAndTwoThreads) {
  auto relax = [] {
    Packing p = defected(6, 200, 2);
    const FireResult r = minimise_fire(p, spring, test::lbfgs_from_start());
    EXPECT_TRUE(r.converged());
    EXPECT_GT(r.lbfgs.steps, 0u);
    return p.positions;
  };
  EXPECT_EQ(test::with_threads(1, relax), test::with_threads(2, relax));
}

TEST(Lbfgs, AnUphillDirectionStallsAndRestoresTheStart) {
  // Forces of the wrong sign make every step go uphill: the trapezoid test rejects each cut,
  // and the descent must give up at the start, with the true forces there.
  Packing p = defected(4, 25, 1);
  const Packing start = p;
  NeighbourList nlist(0.3);
  nlist.build(p);
  std::vector<double> f = forces_of(p, nlist);
  for (double& x : f) x = -x;
  LbfgsParams params;
  params.max_backtracks = 4;
  const LbfgsResult r = descend_lbfgs(p, nlist, spring, f, stop_at(1e-13, 100), params);
  EXPECT_EQ(r.status, LbfgsStatus::stalled);
  EXPECT_EQ(r.iterations, 0u);
  EXPECT_EQ(r.backtracks, 4u);
  for (std::size_t c = 0; c < p.positions.size(); ++c)
    EXPECT_NEAR(p.box.minimum_image(p.positions[c] - start.positions[c]), 0.0, 1e-13) << c;
  EXPECT_EQ(f, forces_of(p, nlist));
}

TEST(Lbfgs, StopsAtTheStepLimitAndBelowTheTarget) {
  Packing p = defected(4, 25, 2);
  NeighbourList nlist(0.3);
  nlist.build(p);
  std::vector<double> f = forces_of(p, nlist);
  const LbfgsResult limited = descend_lbfgs(p, nlist, spring, f, stop_at(1e-13, 3), LbfgsParams{});
  EXPECT_EQ(limited.status, LbfgsStatus::max_steps);
  EXPECT_EQ(limited.iterations, 3u);
  EXPECT_EQ(f, forces_of(p, nlist)) << "forces must be those of the returned positions";
  const LbfgsResult done = descend_lbfgs(p, nlist, spring, f, stop_at(1e9, 100), LbfgsParams{});
  EXPECT_EQ(done.status, LbfgsStatus::reached);
  EXPECT_EQ(done.iterations, 0u);
  EXPECT_EQ(done.force_evals, 0u);
  // The relaxation's step limit counts L-BFGS steps as FIRE's.
  Packing q = defected(4, 25, 2);
  FireParams params = test::lbfgs_from_start();
  params.max_steps = 5;
  const FireResult r = minimise_fire(q, spring, params);
  EXPECT_EQ(r.status, FireStatus::max_steps);
  EXPECT_EQ(r.lbfgs.steps, 5u);
  EXPECT_NE(r.describe(params).find("5 L-BFGS steps"), std::string::npos) << r.describe(params);
}

TEST(Lbfgs, AToleranceBelowRoundOffStopsAtTheFloorNotAtMaxSteps) {
  // L-BFGS stalls at round-off and FIRE's stagnation test then ends the relaxation, in about
  // a stagnation window of steps rather than all of max_steps.
  Packing p = defected(3, 5, 1);
  FireParams params = test::lbfgs_from_start();
  params.f_tol = 1e-20;
  const FireResult r = minimise_fire(p, spring, params);
  ASSERT_EQ(r.status, FireStatus::stagnated) << r.describe(params);
  EXPECT_LT(r.iterations + r.lbfgs.steps, 10 * params.stagnation_window);
  EXPECT_GE(r.lbfgs.stalls, 1u);
  EXPECT_LT(r.lowest_max_force, 1e-13);
}

TEST(Lbfgs, NanForcesAreReportedAsDivergence) {
  Packing p = defected(4, 25, 5);
  const FireResult r = minimise_fire(p, HookeanContact{std::numeric_limits<double>::quiet_NaN()}, test::lbfgs_from_start());
  EXPECT_EQ(r.status, FireStatus::non_finite);
  // Called directly with NaN forces, the descent reports them rather than "reached".
  Packing q = defected(4, 25, 5);
  NeighbourList nlist(0.3);
  nlist.build(q);
  std::vector<double> f = forces_of(q, nlist);
  f[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(descend_lbfgs(q, nlist, spring, f, stop_at(1e-13, 10), LbfgsParams{}).status, LbfgsStatus::non_finite);
}

TEST(Lbfgs, CancellationStopsTheDescent) {
  Packing p = defected(4, 25, 3);
  CancelFlag cancel{true};
  FireParams params = test::lbfgs_from_start();
  params.cancel = &cancel;
  EXPECT_EQ(minimise_fire(p, spring, params).status, FireStatus::cancelled);
  NeighbourList nlist(0.3);
  nlist.build(p);
  std::vector<double> f = forces_of(p, nlist);
  LbfgsStop stop = stop_at(1e-13, 100);
  stop.cancel = &cancel;
  const LbfgsResult r = descend_lbfgs(p, nlist, spring, f, stop, LbfgsParams{});
  EXPECT_EQ(r.status, LbfgsStatus::cancelled);
  EXPECT_EQ(r.iterations, 0u);
}

TEST(Lbfgs, BadParametersAreRejected) {
  LbfgsParams p;
  p.memory = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.memory = 17;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.max_move = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.max_move = std::numeric_limits<double>::infinity();
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.max_backtracks = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  FireParams f;
  f.lbfgs_below = -1;
  EXPECT_THROW(f.validate(), std::invalid_argument);
  f.lbfgs_below = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(f.validate(), std::invalid_argument);
  f = {};
  f.lbfgs_below = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(f.validate());
  f.lbfgs.memory = 17;
  EXPECT_THROW(f.validate(), std::invalid_argument);
}

}  // namespace gp
