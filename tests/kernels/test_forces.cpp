#include <gtest/gtest.h>

#include <cmath>

#include "kernels/core/fast_image.hpp"
#include "kernels/interaction/forces.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

struct Evaluated {
  std::vector<double> f;
  ForceSummary s;
};

template <class Law>
Evaluated evaluate(const Packing& p, double k = 1.0) {
  NeighbourList nlist(0.3);
  nlist.build(p);
  Evaluated e{std::vector<double>(p.positions.size()), {}};
  e.s = compute_forces(p, nlist, Law{k}, e.f);
  return e;
}

// A polydisperse, strongly overlapping configuration so that many pairs are in contact and
// some list pairs are not.
Packing test_packing() {
  Packing p = test::jittered_fcc(4, 0.80, 0.15, 11);
  Rng rng(5);
  for (double& d : p.diameters) d = 0.95 + 0.1 * uniform_unit(rng);
  return p;
}

}  // namespace

template <class Law>
class Forces : public ::testing::Test {};
TYPED_TEST_SUITE(Forces, test::AllLaws, test::LawName);

TYPED_TEST(Forces, EnergyMatchesBruteForce) {
  const Packing p = test_packing();
  EXPECT_NEAR(evaluate<TypeParam>(p, 2.5).s.energy, test::brute_force_energy<TypeParam>(p, 2.5), 1e-12);
}

TYPED_TEST(Forces, AreMinusTheFiniteDifferenceGradient) {
  const Packing p = test_packing();
  const Evaluated e = evaluate<TypeParam>(p);
  const double h = 1e-6;
  double worst = 0;
  for (std::size_t c = 0; c < p.positions.size(); c += 7) {
    Packing plus = p, minus = p;
    plus.positions[c] += h;
    minus.positions[c] -= h;
    const double fd =
        -(test::brute_force_energy<TypeParam>(plus, 1.0) - test::brute_force_energy<TypeParam>(minus, 1.0)) / (2 * h);
    worst = std::max(worst, std::abs(fd - e.f[c]));
  }
  EXPECT_LT(worst, 1e-8);  // central difference error O(h^2) plus round-off U eps / h
}

TYPED_TEST(Forces, VirialIsMinusTheStrainDerivativeOfTheEnergy) {
  const Packing p = test_packing();
  const Evaluated e = evaluate<TypeParam>(p);
  // Homogeneous strain x -> (I + eps) x of all separations, eps = h in one component (a, b):
  // dU/d eps_ab = -W^{ab}. Evaluated on the unwrapped minimum-image separations through a
  // pair sum written here, independent of the kernel.
  auto strained_energy = [&](int a, int b, double h) {
    double u = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        Vec3 d = p.box.separation(p.position(i), p.position(j));
        Vec3 s = d;
        s[a] += h * d[b];
        const double dij = 0.5 * (p.diameters[i] + p.diameters[j]);
        const double r = norm(s);
        if (r < dij) u += test::Truth<TypeParam>::energy(1.0, dij - r);
      }
    return u;
  };
  const int comp[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  const double h = 1e-6;
  for (int c = 0; c < 6; ++c) {
    const auto [a, b] = comp[c];
    const double dU = (strained_energy(a, b, h) - strained_energy(a, b, -h)) / (2 * h);
    EXPECT_NEAR(-dU, e.s.virial[c], 1e-7 * std::max(1.0, std::abs(e.s.virial[c]))) << c;
  }
}

TYPED_TEST(Forces, NewtonsThirdLawGivesZeroTotalForce) {
  const Evaluated e = evaluate<TypeParam>(test_packing());
  Vec3 total;
  for (std::size_t i = 0; i < e.f.size() / 3; ++i) total += load3(e.f, i);
  EXPECT_LT(norm(total), 1e-12);
}

TYPED_TEST(Forces, BitIdenticalForOneAndTwoThreads) {
  const Packing p = test::jittered_fcc(8, 0.742, 0.02, 3);
  const Evaluated one = test::with_threads(1, [&] { return evaluate<TypeParam>(p); });
  const Evaluated two = test::with_threads(2, [&] { return evaluate<TypeParam>(p); });
  EXPECT_EQ(one.f, two.f);
  EXPECT_EQ(one.s.energy, two.s.energy);
  EXPECT_EQ(one.s.virial, two.s.virial);
}

TYPED_TEST(Forces, BitIdenticalToAScalarSumOverTheRows) {
  // The reference: per particle, in row order, F_i = -g over the pairs (i, j > i), then + g
  // over the pairs (j < i, i), with g = (f / r) r_ij of the owner's pair, computed one pair at
  // a time in scalar code. The kernel must give these bits for any lane count, particle count
  // (N not a multiple of the slice width; chunks that split a slice) and thread count.
  for (const std::size_t drop : {0, 1, 3}) {
    Packing p = test_packing();
    p.positions.resize(3 * (p.size() - drop));
    p.diameters.resize(p.size() - drop);
    Packing bigger = test::jittered_fcc(7, 0.742, 0.05, 8);  // N = 1372: chunks of 171 / 172
    bigger.positions.resize(3 * (bigger.size() - drop));
    bigger.diameters.resize(bigger.size() - drop);
    for (const Packing* q : {&p, &bigger}) {
      NeighbourList nlist(0.3);
      nlist.build(*q);
      const TypeParam contact{1.7};
      const FastImage image(q->box.L);
      auto g = [&](std::size_t i, std::size_t j) {  // the pair (i < j)
        const Vec3 r = image.separation(q->position(i), q->position(j));
        const double r2 = dot(r, r);
        const double dij = TypeParam::contact_distance(q->diameters[i], q->diameters[j]);
        const double f_over_r = contact.force(std::max(0.0, dij - std::sqrt(r2))) / std::sqrt(r2);
        return Vec3{f_over_r * r.x, f_over_r * r.y, f_over_r * r.z};
      };
      std::vector<double> expected(q->positions.size());
      double max_f2 = 0;
      for (std::size_t i = 0; i < q->size(); ++i) {
        Vec3 fi;
        for (std::uint32_t j : nlist.neighbours(i))
          if (j > i) fi -= g(i, j);
        for (std::uint32_t j : nlist.neighbours(i))
          if (j < i) fi += g(j, i);
        store3(expected, i, fi);
        max_f2 = std::max(max_f2, dot(fi, fi));
      }
      for (std::size_t threads : {1, 2}) {
        std::vector<double> f(q->positions.size()), fast(q->positions.size());
        const ForceSummary s = test::with_threads(threads, [&] { return compute_forces(*q, nlist, contact, f); });
        const double max_force = test::with_threads(threads, [&] { return compute_forces_only(*q, nlist, contact, fast); });
        EXPECT_EQ(f, expected) << "N " << q->size() << " threads " << threads;
        EXPECT_EQ(fast, expected) << "N " << q->size() << " threads " << threads;
        EXPECT_EQ(s.max_force, std::sqrt(max_f2));
        EXPECT_EQ(max_force, std::sqrt(max_f2));
      }
    }
  }
}

TYPED_TEST(Forces, FastVariantGivesTheSameForces) {
  const Packing p = test_packing();
  NeighbourList nlist(0.3);
  nlist.build(p);
  std::vector<double> fast(p.positions.size());
  const double max_force = compute_forces_only(p, nlist, TypeParam{1.0}, fast);
  const Evaluated e = evaluate<TypeParam>(p);
  EXPECT_EQ(fast, e.f);
  EXPECT_EQ(max_force, e.s.max_force);
}

TYPED_TEST(Forces, FusedPowersAreTheSumsOverParticles) {
  const Packing p = test_packing();
  NeighbourList nlist(0.3);
  nlist.build(p);
  Rng rng(17);
  std::vector<double> v(p.positions.size());
  for (double& x : v) x = uniform_unit(rng) - 0.5;
  std::vector<double> f(p.positions.size()), plain(p.positions.size());
  const ForcePowers pw = test::with_threads(
      1, [&] { return compute_forces_and_powers(p, nlist, TypeParam{1.0}, f, v); });
  EXPECT_EQ(pw.max_force, compute_forces_only(p, nlist, TypeParam{1.0}, plain));
  EXPECT_EQ(f, plain);
  double fv = 0, ff = 0, vv = 0;  // serial sums: another order, so equal to round-off only
  for (std::size_t c = 0; c < f.size(); ++c) {
    fv += f[c] * v[c];
    ff += f[c] * f[c];
    vv += v[c] * v[c];
  }
  EXPECT_NEAR(pw.fv, fv, 1e-12 * (std::abs(fv) + 1));
  EXPECT_NEAR(pw.ff, ff, 1e-12 * ff);
  EXPECT_NEAR(pw.vv, vv, 1e-12 * vv);
  const ForcePowers two = test::with_threads(2, [&] {
    std::vector<double> f2(f.size());
    return compute_forces_and_powers(p, nlist, TypeParam{1.0}, f2, v);
  });
  EXPECT_EQ(two.fv, pw.fv);
  EXPECT_EQ(two.ff, pw.ff);
  EXPECT_EQ(two.vv, pw.vv);
}

}  // namespace gp
