#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>

#include "kernels/minimise/fire.hpp"
#include "kernels/interaction/hessian.hpp"
#include "kernels/response/linear_response.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

using test::flatten;
using test::rel_l2;
using test::relaxed_defected;

template <class Law>
std::vector<double> forces_of(const Packing& p) {
  NeighbourList nlist(0.3);
  nlist.build(p);
  std::vector<double> f(p.positions.size());
  compute_forces(p, nlist, Law{1.0}, f);
  return f;
}

}  // namespace

template <class Law>
class Hessian : public ::testing::Test {};
TYPED_TEST_SUITE(Hessian, test::AllLaws, test::LawName);
template <class Law>
class Stress : public ::testing::Test {};
TYPED_TEST_SUITE(Stress, test::AllLaws, test::LawName);
template <class Law>
class LinearResponseOf : public ::testing::Test {};
TYPED_TEST_SUITE(LinearResponseOf, test::AllLaws, test::LawName);
template <class Law>
class NonlinearResponseOf : public ::testing::Test {};
TYPED_TEST_SUITE(NonlinearResponseOf, test::AllLaws, test::LawName);

TYPED_TEST(Hessian, ProductEqualsTheFiniteDifferenceOfForces) {
  const Packing p = test::jittered_fcc(4, 0.76, 0.05, 21);  // many contacts, no rattlers
  NeighbourList nlist(0.3);
  nlist.build(p);
  const HessianOperator h(p, nlist, TypeParam{1.0}, std::vector<bool>(p.size(), true));
  Rng rng(4);
  std::vector<double> u(p.positions.size()), hu(u.size());
  for (double& x : u) x = uniform_unit(rng) - 0.5;
  h.apply(u, hu);
  const double eps = 1e-7;
  Packing plus = p, minus = p;
  for (std::size_t c = 0; c < u.size(); ++c) {
    plus.positions[c] = p.box.wrap(p.positions[c] + eps * u[c]);
    minus.positions[c] = p.box.wrap(p.positions[c] - eps * u[c]);
  }
  const auto fp = forces_of<TypeParam>(plus), fm = forces_of<TypeParam>(minus);
  std::vector<double> fd(u.size());
  for (std::size_t c = 0; c < u.size(); ++c) fd[c] = -(fp[c] - fm[c]) / (2 * eps);  // H = -dF/dx
  EXPECT_LT(rel_l2(hu, fd), 1e-6);
}

TYPED_TEST(Hessian, IsSymmetric) {
  const Packing& p = relaxed_defected<TypeParam>();
  NeighbourList nlist(0.3);
  nlist.build(p);
  const HessianOperator h(p, nlist, TypeParam{1.0}, std::vector<bool>(p.size(), true));
  Rng rng(8);
  std::vector<double> a(p.positions.size()), b(a.size()), ha(a.size()), hb(a.size());
  for (double& x : a) x = uniform_unit(rng) - 0.5;
  for (double& x : b) x = uniform_unit(rng) - 0.5;
  h.apply(a, ha);
  h.apply(b, hb);
  double bha = 0, ahb = 0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    bha += b[c] * ha[c];
    ahb += a[c] * hb[c];
  }
  EXPECT_NEAR(bha, ahb, 1e-12 * std::abs(bha));
}

TYPED_TEST(Hessian, FusedCurvatureMatchesTheSeparateProduct) {
  const Packing p = test::jittered_fcc(5, 0.76, 0.05, 8);  // 500 particles: two reduce chunks
  NeighbourList nlist(0.3);
  nlist.build(p);
  const HessianOperator h(p, nlist, TypeParam{1.0}, std::vector<bool>(p.size(), true));
  Rng rng(9);
  std::vector<double> u(p.positions.size()), hu(u.size()), fused(u.size());
  for (double& x : u) x = uniform_unit(rng) - 0.5;
  h.apply(u, hu);
  const double curvature = h.apply_and_dot(u, fused);
  EXPECT_EQ(fused, hu);
  double serial = 0;  // another summation order: equal to round-off
  for (std::size_t c = 0; c < u.size(); ++c) serial += u[c] * hu[c];
  EXPECT_NEAR(curvature, serial, 1e-13 * std::abs(serial));
}

TYPED_TEST(Stress, ParticleStressesAddUpToTheVirial) {
  const Packing& p = relaxed_defected<TypeParam>();
  NeighbourList nlist(0.3);
  nlist.build(p);
  std::vector<double> f(p.positions.size());
  const ForceSummary s = compute_forces(p, nlist, TypeParam{1.0}, f);
  const double v = volume_per_particle(p);
  const auto sigma = per_particle_stress(p, nlist, TypeParam{1.0}, v);
  for (int c = 0; c < 6; ++c) {
    double sum = 0;
    for (const auto& t : sigma) sum += t[c];
    EXPECT_NEAR(sum * v, s.virial[c], 1e-10 * std::abs(s.virial[0])) << c;
  }
}

TYPED_TEST(Stress, RateIsTheDerivativeOfTheStress) {
  // Finite difference of per_particle_stress along (u, rate) against stress_rate.
  const Packing& p = relaxed_defected<TypeParam>();
  NeighbourList nlist(0.3);
  nlist.build(p);
  Rng rng(17);
  std::vector<double> u(p.positions.size()), rate(p.size(), 0.0);
  for (double& x : u) x = uniform_unit(rng) - 0.5;
  rate[central_particle(p)] = 1.0;
  const std::vector<bool> all(p.size(), true);
  const double v = volume_per_particle(p);
  const auto exact = stress_rate(p, nlist, TypeParam{1.0}, u, rate, all, v);
  const double eps = 1e-7;
  auto shifted = [&](double s) {
    Packing q = p;
    for (std::size_t c = 0; c < u.size(); ++c) q.positions[c] = q.box.wrap(p.positions[c] + s * u[c]);
    for (std::size_t i = 0; i < p.size(); ++i) q.diameters[i] += s * rate[i];
    return flatten(per_particle_stress(q, nlist, TypeParam{1.0}, v));
  };
  const auto plus = shifted(eps), minus = shifted(-eps);
  std::vector<double> fd(plus.size());
  for (std::size_t c = 0; c < fd.size(); ++c) fd[c] = (plus[c] - minus[c]) / (2 * eps);
  EXPECT_LT(rel_l2(flatten(exact), fd), 1e-6);
}

TYPED_TEST(LinearResponseOf, SolvesTheEquilibriumEquation) {
  const Packing& p = relaxed_defected<TypeParam>();
  const Source source = inflation_source(p, central_particle(p), source_particles(p, 0.0));
  const std::vector<double>& rate = source.diameter_rate;
  const gp::LinearResponse lr = linear_response(p, source, TypeParam{1.0}, CgParams{});
  ASSERT_TRUE(lr.solve.converged()) << lr.solve.describe(CgParams{});
  // The forces at x + delta u with inflated diameters vanish to O(delta^2).
  // delta_d where the contact network holds: at 1e-3 one weak contact of this packing opens.
  for (double dd : {1e-4, 1e-5}) {
    Packing q = p;
    for (std::size_t c = 0; c < q.positions.size(); ++c) q.positions[c] = q.box.wrap(q.positions[c] + dd * lr.displacement_rate[c]);
    for (std::size_t i = 0; i < q.size(); ++i) q.diameters[i] += dd * rate[i];
    const auto f = forces_of<TypeParam>(q);
    double fmax = 0;
    for (double x : f) fmax = std::max(fmax, std::abs(x));
    EXPECT_LT(fmax, 50 * dd * dd + 1e-12) << dd;  // source force is dd/2: first order cancelled
  }
}

TYPED_TEST(LinearResponseOf, AgreesWithTheNonlinearRelaxationToOrderDeltaD) {
  const Packing& p = relaxed_defected<TypeParam>();
  const Source source = inflation_source(p, central_particle(p), source_particles(p, 0.0));
  const gp::LinearResponse lr = linear_response(p, source, TypeParam{1.0}, CgParams{});
  ASSERT_TRUE(lr.solve.converged());
  std::vector<double> errors;
  // delta_d where the contact network holds: at 1e-3 one weak contact of this packing opens.
  for (double dd : {1e-4, 1e-5}) {
    const gp::NonlinearResponse nl = nonlinear_response(p, source, dd, TypeParam{1.0}, FireParams{});
    ASSERT_TRUE(nl.relax.converged());
    EXPECT_EQ(nl.changes.broken, 0u);
    std::vector<double> linear = flatten(lr.stress_rate);
    for (double& x : linear) x *= dd;
    errors.push_back(rel_l2(flatten(nl.stress_change), linear));
  }
  // Documented bound (docs/response.md): relative L2 difference below 10 delta_d, and it
  // shrinks with delta_d (the difference is second order).
  EXPECT_LT(errors[0], 10 * 1e-4);
  EXPECT_LT(errors[1], 10 * 1e-5);
  EXPECT_LT(errors[1], errors[0] / 3);
}

TYPED_TEST(LinearResponseOf, BitIdenticalForOneAndTwoThreads) {
  // 1900 particles: eight chunks for the fused CG reductions to split between threads.
  Packing p = remove_sites(make_fcc({8, 0.742}), 148, 5, 0.742);
  ASSERT_TRUE(minimise_fire(p, TypeParam{1.0}, FireParams{}).converged());
  const Source source = inflation_source(p, central_particle(p), source_particles(p, 0.0));
  for (bool precondition : {true, false}) {
    CgParams cg;
    cg.precondition = precondition;
    auto solve = [&] { return linear_response(p, source, TypeParam{1.0}, cg); };
    const gp::LinearResponse one = test::with_threads(1, solve), two = test::with_threads(2, solve);
    ASSERT_TRUE(one.solve.converged());
    EXPECT_EQ(one.solve.iterations, two.solve.iterations);
    EXPECT_EQ(one.solve.rel_residual, two.solve.rel_residual);
    EXPECT_EQ(one.displacement_rate, two.displacement_rate);
    EXPECT_EQ(flatten(one.stress_rate), flatten(two.stress_rate));
  }
}

TYPED_TEST(LinearResponseOf, PerfectCrystalRespectsCubicSymmetry) {
  const Packing p = make_fcc({6, 0.742});
  const std::size_t s = central_particle(p);
  const gp::LinearResponse lr = linear_response(p, inflation_source(p, s, {s}), TypeParam{1.0}, CgParams{});
  ASSERT_TRUE(lr.solve.converged());
  // The displacement field is odd under inversion through the source, and the stress is the
  // same at sites related by the cubic point group: compare each site with its image under
  // x -> y -> z cycling.
  const Vec3 rs = p.position(s);
  auto find = [&](const Vec3& r) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (norm(p.box.separation(r, p.position(i))) < 1e-6) return i;
    ADD_FAILURE() << "no site at image";
    return std::size_t{0};
  };
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 d = p.box.separation(rs, p.position(i));
    const std::size_t inv = find(rs - d), cyc = find(rs + Vec3{d.z, d.x, d.y});
    const Vec3 ui = load3(lr.displacement_rate, i), uinv = load3(lr.displacement_rate, inv);
    const Vec3 ucyc = load3(lr.displacement_rate, cyc);
    worst = std::max({worst, norm(ui + uinv), norm(Vec3{ui.z, ui.x, ui.y} - ucyc)});
    const auto& si = lr.stress_rate[i];
    const auto& sc = lr.stress_rate[cyc];  // zz -> xx, xx -> yy, yy -> zz
    worst = std::max({worst, std::abs(si[2] - sc[0]), std::abs(si[0] - sc[1]), std::abs(si[1] - sc[2])});
    scale = std::max(scale, norm(ui));
  }
  EXPECT_LT(worst, 1e-8 * scale);
}

TEST(HookeanNonlinearResponse, PerfectCrystalContactChangesAsDocumented) {
  // At phi = 0.742 the crystal's overlap is only 6.8e-4 d. Up to delta_d = 1e-3 no contact
  // breaks. At 1e-2 the first shell is pushed out by more than that overlap and exactly the
  // 24 bonds among the source's 12 neighbours open (docs/response.md); with more compression
  // (phi = 0.76, overlap 8e-3) nothing breaks even at 1e-2.
  auto broken = [](double phi, double dd) {
    const Packing p = make_fcc({5, phi});
    const Source source = inflation_source(p, central_particle(p), source_particles(p, 0.0));
    const NonlinearResponse nl = nonlinear_response(p, source, dd, HookeanContact{1.0}, FireParams{});
    EXPECT_TRUE(nl.relax.converged());
    EXPECT_GT(nl.max_displacement, 0.0);
    return nl.changes.broken;
  };
  EXPECT_EQ(broken(0.742, 1e-4), 0u);
  EXPECT_EQ(broken(0.742, 1e-3), 0u);
  EXPECT_EQ(broken(0.742, 1e-2), 24u);
  EXPECT_EQ(broken(0.76, 1e-2), 0u);
}

TYPED_TEST(NonlinearResponseOf, ContactChangesMatchABruteForceCount) {
  // Two states of the same particles: the relaxed packing, and one jittered with grown
  // diameters, so that contacts both open and close.
  const Packing& before = relaxed_defected<TypeParam>();
  Packing after = before;
  jitter_positions(after, 0.05, 17);
  for (double& d : after.diameters) d *= 1.01;
  auto contacts = [](const Packing& p) {  // all pairs, independent of neighbour lists
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        const Vec3 r = p.box.separation(p.position(i), p.position(j));
        const double dij = 0.5 * (p.diameters[i] + p.diameters[j]);
        if (norm(r) < dij) out.emplace_back(i, j);
      }
    return out;
  };
  const auto a = contacts(before), b = contacts(after);
  std::vector<std::pair<std::size_t, std::size_t>> broken, made;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(broken));
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(made));
  ASSERT_GT(broken.size(), 0u);
  ASSERT_GT(made.size(), 0u);
  NeighbourList nb(0.3), na(0.3);
  nb.build(before);
  na.build(after);
  const ContactChanges c = contact_changes(before, nb, after, na, TypeParam{1.0});
  EXPECT_EQ(c.broken, broken.size());
  EXPECT_EQ(c.made, made.size());
}

TEST(Perturbation, SourceIsNearestTheCentreAndRadiusAddsNeighbours) {
  const Packing p = make_fcc({4, 0.742});
  const std::size_t c = central_particle(p);
  EXPECT_NEAR(norm(p.position(c) - Vec3{p.box.L / 2, p.box.L / 2, p.box.L / 2}), 0.0, 1e-12);
  EXPECT_EQ(source_particles(p, 0.0).size(), 1u);
  EXPECT_EQ(source_particles(p, 1.0).size(), 13u);  // the centre and its 12 neighbours
  EXPECT_THROW(source_particles(p, -1.0), std::invalid_argument);
  // A rattler at the centre is passed over for the nearest particle that is not one.
  std::vector<bool> rattler(p.size(), false);
  rattler[c] = true;
  const std::size_t next = central_particle(p, rattler);
  EXPECT_NE(next, c);
  EXPECT_NEAR(norm(p.box.separation(p.position(c), p.position(next))), p.box.L / 4 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(source_particles(p, 0.0, rattler), std::vector<std::size_t>{next});
}

}  // namespace gp
