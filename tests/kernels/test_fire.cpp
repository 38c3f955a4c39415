#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "kernels/minimise/fire.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

Packing small_defected(int cells, std::uint64_t seed) {
  const Packing lattice = make_fcc({cells, 0.742});
  return remove_sites(lattice, lattice.size() / 10, seed, 0.742);
}

}  // namespace

template <class Law>
class Fire : public ::testing::Test {};
TYPED_TEST_SUITE(Fire, test::AllLaws, test::LawName);

TYPED_TEST(Fire, ReachesTheToleranceAtATrueMinimumOfDefectedPackings) {
  for (int cells : {4, 5, 6}) {
    SCOPED_TRACE("cells " + std::to_string(cells));
    Packing p = small_defected(cells, 1);
    FireParams params;  // default f_tol = 1e-13
    const FireResult r = minimise_fire(p, TypeParam{1.0}, params);
    ASSERT_TRUE(r.converged()) << r.describe(params);
    EXPECT_LT(r.final.max_force, 1e-13);
    // One re-evaluation per uphill step, and the Newton finish's own.
    EXPECT_EQ(r.force_evals, r.iterations + 1 + r.uphill_steps + r.newton.force_evals);
    EXPECT_NO_THROW(validate(p));  // positions back in [0, L)
    // A minimum: every small random displacement raises the energy (to second order).
    EXPECT_EQ(test::not_a_minimum<TypeParam>(p, 1.0, r.final.energy, 99), "");
    EXPECT_EQ(r.lbfgs.handovers, 0u);  // the default is FIRE alone
  }
}

// The forces do not depend on the skin while the list holds every pair in contact (pairs out
// of contact add +0), so runs with different skins follow the same trajectory to the bit
// unless a list went stale. A small skin makes FIRE rebuild dozens of times through the
// collapse of the vacancies, each time decided by its drift bound (fire.cpp).
TYPED_TEST(Fire, TheSkinChangesTheRebuildsNotTheTrajectory) {
  const Packing lattice = make_fcc({5, 0.742});
  const Packing start = remove_sites(lattice, lattice.size() / 3, 4, 0.742);
  auto relax = [&](double skin) {
    Packing p = start;
    FireParams params;
    params.skin = skin;
    const FireResult r = minimise_fire(p, TypeParam{1.0}, params);
    EXPECT_TRUE(r.converged()) << r.describe(params);
    return std::pair{p, r};
  };
  const auto [thin, r_thin] = relax(0.03);
  const auto [wide, r_wide] = relax(0.5);
  EXPECT_GT(r_thin.neighbour_builds, 3 * r_wide.neighbour_builds);
  EXPECT_GT(r_thin.neighbour_builds, 30u);
  EXPECT_EQ(r_thin.iterations, r_wide.iterations);
  EXPECT_EQ(thin.positions, wide.positions);
  EXPECT_NEAR(r_thin.final.energy, test::brute_force_energy<TypeParam>(thin, 1.0), 1e-12);
}

TYPED_TEST(Fire, BitIdenticalPositionsForOneAndTwoThreads) {
  auto relax = [] {
    Packing p = small_defected(6, 2);
    minimise_fire(p, TypeParam{1.0}, FireParams{});
    return p.positions;
  };
  EXPECT_EQ(test::with_threads(1, relax), test::with_threads(2, relax));
}

TYPED_TEST(Fire, ZeroEnergyStartReturnsAtOnce) {
  // Dilute crystal, no contacts: U = 0 exactly (the endless-loop case reported for a peer).
  Packing p = make_fcc({3, 0.3});
  const FireResult r = minimise_fire(p, TypeParam{1.0}, FireParams{});
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(r.iterations, 0u);
  EXPECT_EQ(r.final.energy, 0.0);
}

TYPED_TEST(Fire, StepLimitIsReportedNotHidden) {
  Packing p = small_defected(4, 3);
  FireParams params;
  params.max_steps = 5;
  const FireResult r = minimise_fire(p, TypeParam{1.0}, params);
  EXPECT_EQ(r.status, FireStatus::max_steps);
  EXPECT_EQ(r.iterations, 5u);
  EXPECT_THROW(require_converged(r, params, "relax (test)"), ConvergenceError);
  try {
    require_converged(r, params, "relax (C2, realisation 3)");
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("relax (C2, realisation 3): did not converge"), std::string::npos);
  }
}

TYPED_TEST(Fire, HostileStartsAreRejectedClearly) {
  Packing p = small_defected(4, 4);
  p.positions[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(minimise_fire(p, TypeParam{1.0}, FireParams{}), std::invalid_argument);
  p = small_defected(4, 4);
  p.diameters[2] = 0;
  EXPECT_THROW(minimise_fire(p, TypeParam{1.0}, FireParams{}), std::invalid_argument);
  p = small_defected(4, 4);
  p.positions[0] = p.box.L + 1;  // outside the box
  EXPECT_THROW(minimise_fire(p, TypeParam{1.0}, FireParams{}), std::invalid_argument);
  p = small_defected(4, 4);
  p.diameters[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(minimise_fire(p, TypeParam{1.0}, FireParams{}), std::invalid_argument);
  p = small_defected(4, 4);
  for (int a = 0; a < 3; ++a) p.positions[3 + a] = p.positions[a];  // two particles coincide
  const std::string what = test::invalid_argument_message([&] { minimise_fire(p, TypeParam{1.0}, FireParams{}); });
  EXPECT_NE(what.find("particles 0 and 1 sit at the same position"), std::string::npos) << what;
  Packing tiny = make_fcc({1, 0.742});  // L = 1.41 < 2 d: too small for a unique minimum image
  EXPECT_THROW(minimise_fire(tiny, TypeParam{1.0}, FireParams{}), std::invalid_argument);
}

// The hostile starts below run through FIRE (the default) and through L-BFGS from the start,
// the latter without the Newton finish (which would move these two-particle rattlers off their
// contact by itself, not by the descent under test).
const FireParams both_minimisers[] = {FireParams{}, test::lbfgs_from_start(false)};

TYPED_TEST(Fire, OverlapLargerThanARadiusIsResolved) {
  // Two particles 0.3 d apart (overlap 0.7 d): the bounded Hookean force pushes them apart.
  for (const FireParams& params : both_minimisers) {
    Packing p = make_fcc({3, 0.4});
    p.positions[3] = p.box.wrap(p.positions[0] + 0.3);
    p.positions[4] = p.positions[1];
    p.positions[5] = p.positions[2];
    const FireResult r = minimise_fire(p, TypeParam{1.0}, params);
    EXPECT_TRUE(r.converged()) << r.describe(params);
    EXPECT_EQ(r.lbfgs.steps > 0, params.lbfgs_below > 0);
    EXPECT_GE(norm(p.box.separation(p.position(0), p.position(1))), 1.0 - 1e-8);
  }
}

TYPED_TEST(Fire, ParticlesThatCrossAFaceAreFoldedBackIntoTheBox) {
  // Two particles 0.6 d apart along the diagonal, just inside the corner at the origin: they
  // push each other apart along the diagonal, about their fixed centre, until out of contact
  // (the minimiser may overshoot, so 1 d apart or more). That takes the first through the x,
  // y and z faces at once: FIRE's update pass and L-BFGS's step both fold.
  for (const FireParams& params : both_minimisers) {
    Packing p;
    p.box.L = 6.0;
    const double s = 0.6 / std::sqrt(3.0);
    p.positions = {0.05, 0.05, 0.05, 0.05 + s, 0.05 + s, 0.05 + s};
    p.diameters = {1.0, 1.0};
    const FireResult r = minimise_fire(p, TypeParam{1.0}, params);
    ASSERT_TRUE(r.converged()) << r.describe(params);
    EXPECT_NO_THROW(validate(p));  // every coordinate in [0, L)
    const double centre = 0.05 + 0.5 * s;
    const double half_gap = 0.5 / std::sqrt(3.0);  // per axis, at contact
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_GT(p.positions[c], p.box.L - 0.2) << c;  // crossed the face, folded back
      EXPECT_LE(p.positions[c], p.box.L + centre - half_gap + 1e-8) << c;
      EXPECT_NEAR(0.5 * (p.positions[c] - p.box.L + p.positions[3 + c]), centre, 1e-12) << c;
    }
  }
}

TYPED_TEST(Fire, NanForcesMidRunAreReportedAsDivergence) {
  // k = NaN passes no validation on purpose here: the first forces are NaN, which FIRE must
  // report as a divergence rather than as convergence (max|F| < f_tol is false for NaN, but a
  // max over NaN can hide it, so the check runs on the |F|^2 sum).
  Packing p = small_defected(4, 5);
  const FireResult r = minimise_fire(p, TypeParam{std::numeric_limits<double>::quiet_NaN()}, FireParams{});
  EXPECT_EQ(r.status, FireStatus::non_finite);
}

TYPED_TEST(Fire, NearlyCoincidentParticlesAreSeparatedWithoutLoss) {
  // Two particles 1e-6 apart (a peer's minimiser loses atoms from such starts): the huge
  // overlap force is bounded (k d), so the minimiser separates them and converges.
  for (const FireParams& params : both_minimisers) {
    Packing p = make_fcc({3, 0.5});
    p.positions[0] = p.positions[3] + 1e-6;
    p.positions[1] = p.positions[4];
    p.positions[2] = p.positions[5];
    const FireResult r = minimise_fire(p, TypeParam{1.0}, params);
    EXPECT_TRUE(r.converged()) << r.describe(params);
    EXPECT_GT(norm(p.box.separation(p.position(0), p.position(1))), 0.99);
  }
}

TEST(FireParameters, BadParametersAreRejected) {
  FireParams params;
  params.f_tol = -1;
  EXPECT_THROW(params.validate(), std::invalid_argument);
  params = FireParams{};
  params.dt_start = 10;  // above dt_max
  EXPECT_THROW(params.validate(), std::invalid_argument);
}

}  // namespace gp
