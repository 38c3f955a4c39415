#include <gtest/gtest.h>

#include <cmath>

#include "kernels/interaction/contacts.hpp"
#include "kernels/minimise/fire.hpp"
#include "kernels/minimise/newton_polish.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

// A defected packing relaxed by FIRE alone to 1e-13: the reference minimum.
template <class Law>
Packing fire_minimum(int cells, std::uint64_t seed) {
  const Law spring{1.0};
  const Packing lattice = make_fcc({cells, 0.742});
  Packing p = remove_sites(lattice, lattice.size() / 10, seed, 0.742);
  FireParams fire;
  fire.newton.start_below = 0;
  const FireResult r = minimise_fire(p, spring, fire);
  if (!r.converged()) throw std::runtime_error(r.describe(fire));
  return p;
}

template <class Law>
double max_force(const Packing& p, const NeighbourList& nlist) {
  const Law spring{1.0};
  std::vector<double> f(p.positions.size());
  return compute_forces(p, nlist, spring, f).max_force;
}

// The minimum displaced at random by up to +-amplitude per coordinate (non-rattlers only).
Packing displaced(const Packing& minimum, const ContactNetwork& net, double amplitude, std::uint64_t seed) {
  Packing q = minimum;
  Rng rng(seed);
  for (std::size_t i = 0; i < q.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double shift = amplitude * (2 * uniform_unit(rng) - 1);
      if (!net.rattler[i]) q.positions[3 * i + c] = q.box.wrap(q.positions[3 * i + c] + shift);
    }
  return q;
}

// max|F| after one Newton step with an exact (CG 1e-13) solve.
template <class Law>
double one_exact_step(Packing q) {
  const Law spring{1.0};
  NeighbourList nlist(0.3);
  nlist.build(q);
  NewtonParams once;
  once.max_steps = 1;
  once.min_cg_tol = 1e-13;
  once.min_decrease = 0.5;
  const NewtonResult r = polish_newton(q, nlist, spring, 1e-30, max_force<Law>(q, nlist), once);
  EXPECT_EQ(r.steps, 1u) << r.stopped;
  return r.max_force;
}

}  // namespace

template <class Law>
class NewtonPolish : public ::testing::Test {
 protected:
  const Law spring{1.0};
};
TYPED_TEST_SUITE(NewtonPolish, test::AllLaws, test::LawName);

TYPED_TEST(NewtonPolish, ConvergesQuadraticallyNearAMinimum) {
  // Newton's step leaves a residual of second order in the distance to the minimum, so a ten
  // times smaller displacement leaves a hundred times smaller residual (a first-order method
  // would leave ten times smaller).
  const Packing minimum = fire_minimum<TypeParam>(5, 1);
  NeighbourList nlist(0.3);
  nlist.build(minimum);
  const ContactNetwork net = contact_network(minimum, nlist, this->spring);
  const double coarse = one_exact_step<TypeParam>(displaced(minimum, net, 1e-5, 7));
  const double fine = one_exact_step<TypeParam>(displaced(minimum, net, 1e-6, 7));
  EXPECT_GT(coarse, 1e-13) << "the residual should sit above round-off";
  EXPECT_GT(coarse / fine, 50.0) << "coarse " << coarse << ", fine " << fine;
  EXPECT_LT(coarse / fine, 200.0) << "coarse " << coarse << ", fine " << fine;
}

TYPED_TEST(NewtonPolish, ReturnsToTheMinimumFireFinds) {
  const Packing minimum = fire_minimum<TypeParam>(5, 1);
  NeighbourList ref_list(0.3);
  ref_list.build(minimum);
  const ContactNetwork net = contact_network(minimum, ref_list, this->spring);
  Packing q = displaced(minimum, net, 1e-5, 11);
  NeighbourList nlist(0.3);
  nlist.build(q);
  const NewtonResult r = polish_newton(q, nlist, this->spring, 1e-13, max_force<TypeParam>(q, nlist), NewtonParams{});
  ASSERT_TRUE(r.converged) << r.stopped;
  EXPECT_LE(r.steps, 4u);
  EXPECT_LT(max_force<TypeParam>(q, nlist), 1e-13);
  // The same minimum up to the rigid translation in the random displacement, which no force
  // resists: compare the displacements from the minimum about their mean.
  auto shift = [&](std::size_t i, int c) {
    const double d = q.positions[3 * i + c] - minimum.positions[3 * i + c];
    return d - q.box.L * std::round(d / q.box.L);
  };
  double mean[3] = {0, 0, 0};
  std::size_t moving = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!net.rattler[i]) {
      ++moving;
      for (int c = 0; c < 3; ++c) mean[c] += shift(i, c);
    }
  double worst = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!net.rattler[i])
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(shift(i, c) - mean[c] / moving));
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(test::brute_force_energy<TypeParam>(q, 1.0), test::brute_force_energy<TypeParam>(minimum, 1.0), 1e-12);
}

TYPED_TEST(NewtonPolish, FreesARattlerPushedIntoContact) {
  // Held still by the Hessian (its row is empty), a rattler in contact would keep its force;
  // the polish moves it off its contacts and rebalances its neighbours.
  Packing q = fire_minimum<TypeParam>(5, 1);
  NeighbourList nlist(0.3);
  nlist.build(q);
  const ContactNetwork net = contact_network(q, nlist, this->spring);
  std::size_t rattler = q.size();
  for (std::size_t i = 0; i < q.size() && rattler == q.size(); ++i)
    if (net.rattler[i] && net.degree[i] == 0) rattler = i;
  ASSERT_LT(rattler, q.size()) << "the test packing needs a rattler";
  // Move it towards its nearest partner until they overlap by 1e-5 (Hookean), or by as much
  // as it takes for a contact force of 1e-5 (a softer law needs more).
  std::size_t nearest = q.size();
  double gap = 1e9;
  for (std::uint32_t j : nlist.neighbours(rattler)) {
    const Vec3 s = q.box.separation(q.position(rattler), q.position(j));
    const double g = std::sqrt(dot(s, s)) - 1.0;
    if (g < gap) gap = g, nearest = j;
  }
  ASSERT_LT(nearest, q.size());
  const Vec3 s = q.box.separation(q.position(rattler), q.position(nearest));
  double overlap = 1e-5;
  while (this->spring.force(overlap) < 1e-5) overlap *= 2;
  const Vec3 move = ((gap + overlap) / std::sqrt(dot(s, s))) * s;
  for (int c = 0; c < 3; ++c)
    q.positions[3 * rattler + c] = q.box.wrap(q.positions[3 * rattler + c] + (&move.x)[c]);
  nlist.update(q);
  const double before = max_force<TypeParam>(q, nlist);
  ASSERT_GT(before, 1e-6);
  const NewtonResult r = polish_newton(q, nlist, this->spring, 1e-13, before, NewtonParams{});
  ASSERT_TRUE(r.converged) << r.stopped;
  EXPECT_LT(max_force<TypeParam>(q, nlist), 1e-13);
  EXPECT_EQ(contact_network(q, nlist, this->spring).degree[rattler], 0u);
}

TYPED_TEST(NewtonPolish, AStepThatDoesNotPayIsUndoneExactly) {
  const Packing minimum = fire_minimum<TypeParam>(4, 2);
  NeighbourList nlist(0.3);
  nlist.build(minimum);
  Packing q = displaced(minimum, contact_network(minimum, nlist, this->spring), 1e-5, 3);
  const Packing start = q;
  nlist.update(q);
  NewtonParams demanding;
  demanding.min_decrease = 1e-300;  // no step can cut max|F| that far
  const NewtonResult r = polish_newton(q, nlist, this->spring, 1e-13, max_force<TypeParam>(q, nlist), demanding);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.steps, 0u);
  EXPECT_EQ(r.rejected, 1u);
  EXPECT_GT(r.cg_iterations, 0u);
  EXPECT_EQ(q.positions, start.positions);
  EXPECT_FALSE(r.stopped.empty());
}

TYPED_TEST(NewtonPolish, FireWithTheFinishReachesTheSameMinimumInFewerSteps) {
  const Packing lattice = make_fcc({6, 0.742});
  const Packing start = remove_sites(lattice, lattice.size() / 10, 5, 0.742);
  Packing alone = start, finished = start;
  FireParams fire_alone;
  fire_alone.newton.start_below = 0;
  const FireResult a = minimise_fire(alone, this->spring, fire_alone);
  const FireResult b = minimise_fire(finished, this->spring, FireParams{});
  ASSERT_TRUE(a.converged() && b.converged()) << a.describe(fire_alone) << "; " << b.describe(FireParams{});
  EXPECT_EQ(a.newton.handovers, 0u);
  EXPECT_GE(b.newton.steps, 1u);
  EXPECT_LT(b.iterations, a.iterations);
  EXPECT_EQ(b.force_evals, b.iterations + 1 + b.uphill_steps + b.newton.force_evals);
  EXPECT_NEAR(b.final.energy, a.final.energy, 1e-11);
}

TEST(NewtonParameters, RejectsBadParameters) {
  NewtonParams p;
  p.start_below = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.min_cg_tol = 1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.min_decrease = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.max_steps = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  FireParams f;
  f.newton.start_below = std::nan("");
  EXPECT_THROW(f.validate(), std::invalid_argument);
}

}  // namespace gp
