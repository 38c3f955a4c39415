// The source seam (kernels/response/source.hpp): the point force and the force dipole, their
// linear response against the nonlinear re-relaxation and against force balance, their
// symmetry in the perfect crystal, and the plane sum rule with a point force (docs/response.md,
// "Sources"). Every test runs once per contact law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kernels/minimise/fire.hpp"
#include "kernels/response/linear_response.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

template <class Law>
Source source_of(const Packing& p, SourceKind kind, int axis = 2) {
  return make_source(p, response_state(p, Law{1.0}), Law{1.0}, SourceSpec{kind, 0.0, axis});
}

// The normal force transmitted through the plane z = c by brute force over all pairs: each
// contact whose centres lie on both sides of the plane (or of a periodic image of it) adds
// the z-force of its lower particle on its upper one, f |r^z| / r (> 0 in compression).
template <class Law>
double transmitted_force(const Packing& p, double c) {
  const double L = p.box.L;
  double t = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Vec3 r = p.box.separation(p.position(i), p.position(j));
      const double dij = 0.5 * (p.diameters[i] + p.diameters[j]), len = norm(r);
      if (!(len < dij)) continue;
      const double zi = p.box.minimum_image(p.positions[3 * i + 2] - c), zj = zi + r.z;
      for (double image : {-L, 0.0, L})
        if (std::min(zi, zj) < image && image < std::max(zi, zj)) {
          const double h = 1e-6 * (dij - len);  // f = U' of the law's truth
          const double f = (test::Truth<Law>::energy(1.0, dij - len + h) - test::Truth<Law>::energy(1.0, dij - len - h)) / (2 * h);
          t += f * std::abs(r.z) / len;
        }
    }
  return t;
}

}  // namespace

template <class Law>
class Sources : public ::testing::Test {};
TYPED_TEST_SUITE(Sources, test::AllLaws, test::LawName);

TYPED_TEST(Sources, PointLoadIsBalancedOverTheOtherNonRattlers) {
  const Packing& p = test::relaxed_defected<TypeParam>();
  const ResponseState state = response_state(p, TypeParam{1.0});
  const Source s = source_of<TypeParam>(p, SourceKind::point, 0);
  EXPECT_EQ(s.centre, central_particle(p, state.network.rattler));
  EXPECT_EQ(s.particles, std::vector<std::size_t>{s.centre});
  std::size_t others = 0, rattlers = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    others += !state.network.rattler[i] && i != s.centre;
    rattlers += state.network.rattler[i];
  }
  ASSERT_GT(rattlers, 0u);  // the packing has rattlers, which must carry nothing
  Vec3 total;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 f = load3(s.load, i);
    total += f;
    EXPECT_EQ(f.y, 0.0);
    EXPECT_EQ(f.z, 0.0);
    if (i == s.centre) {
      EXPECT_EQ(f.x, 1.0);
    } else if (state.network.rattler[i]) {
      EXPECT_EQ(f.x, 0.0);
    } else {
      EXPECT_DOUBLE_EQ(f.x, -1.0 / static_cast<double>(others));
    }
    EXPECT_EQ(s.diameter_rate[i], 0.0);
  }
  EXPECT_LT(norm(total), 1e-14);
  EXPECT_EQ(force_scale(p, state, TypeParam{1.0}, s), 1.0);
}

TYPED_TEST(Sources, DipoleActsOnTheContactClosestToTheAxis) {
  const Packing& p = test::relaxed_defected<TypeParam>();
  const ResponseState state = response_state(p, TypeParam{1.0});
  for (int axis : {0, 1, 2}) {
    const Source s = source_of<TypeParam>(p, SourceKind::dipole, axis);
    ASSERT_EQ(s.particles.size(), 2u);
    const std::size_t c = s.particles[0], partner = s.particles[1];
    // By brute force: the non-rattler in contact with c whose unit separation has the largest
    // |component along the axis|.
    std::size_t best = p.size();
    double along = -1;
    for (std::size_t j = 0; j < p.size(); ++j) {
      const Vec3 r = p.box.separation(p.position(c), p.position(j));
      if (j == c || state.network.rattler[j] || !(norm(r) < 0.5 * (p.diameters[c] + p.diameters[j]))) continue;
      if (std::abs(r[axis]) / norm(r) > along) along = std::abs(r[axis]) / norm(r), best = j;
    }
    EXPECT_EQ(partner, best) << axis;
    const Vec3 n = (1.0 / norm(p.box.separation(p.position(c), p.position(partner)))) *
                   p.box.separation(p.position(c), p.position(partner));
    EXPECT_LT(norm(load3(s.load, partner) - n), 1e-15);
    EXPECT_LT(norm(load3(s.load, c) + n), 1e-15);
    EXPECT_LT(norm(p.box.separation(s.origin, p.position(c)) + p.box.separation(s.origin, p.position(partner))), 1e-12);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (i != c && i != partner) {
        ASSERT_EQ(norm(load3(s.load, i)), 0.0) << i;
      }
    }
  }
}

TYPED_TEST(Sources, LinearForceResponseBalancesTheLoad) {
  // At x + F u the contact forces cancel the load F g to O(F^2).
  const Packing& p = test::relaxed_defected<TypeParam>();
  for (SourceKind kind : {SourceKind::point, SourceKind::dipole}) {
    const Source s = source_of<TypeParam>(p, kind);
    const LinearResponse lr = linear_response(p, s, TypeParam{1.0}, CgParams{});
    ASSERT_TRUE(lr.solve.converged()) << to_string(kind);
    for (double force : {1e-4, 1e-5}) {
      Packing q = p;
      for (std::size_t c = 0; c < q.positions.size(); ++c)
        q.positions[c] = q.box.wrap(q.positions[c] + force * lr.displacement_rate[c]);
      std::vector<double> external(s.load), f(q.positions.size());
      for (double& x : external) x *= force;
      NeighbourList nlist(0.3);
      nlist.build(q);
      const double residual = compute_forces(q, nlist, TypeParam{1.0}, f, external).max_force;
      EXPECT_LT(residual, 1e-2 * force) << to_string(kind) << " F = " << force;  // the load itself is F
      EXPECT_LT(residual, 2e3 * force * force + 1e-12) << to_string(kind) << " F = " << force;
    }
  }
}

TYPED_TEST(Sources, LinearAgreesWithTheNonlinearRelaxationToOrderF) {
  const Packing& p = test::relaxed_defected<TypeParam>();
  for (SourceKind kind : {SourceKind::point, SourceKind::dipole}) {
    const Source s = source_of<TypeParam>(p, kind);
    const LinearResponse lr = linear_response(p, s, TypeParam{1.0}, CgParams{});
    ASSERT_TRUE(lr.solve.converged());
    // The re-relaxation by FIRE (the default) and by L-BFGS from the start, which must carry
    // the source's constant forces through its line search as FIRE does.
    for (const FireParams& relax : {FireParams{}, test::lbfgs_from_start()}) {
      std::vector<double> errors;
      for (double force : {1e-4, 1e-5}) {
        const NonlinearResponse nl = nonlinear_response(p, s, force, TypeParam{1.0}, relax);
        ASSERT_TRUE(nl.relax.converged()) << nl.relax.describe(relax);
        EXPECT_EQ(nl.relax.lbfgs.handovers > 0, relax.lbfgs_below > 0);
        EXPECT_EQ(nl.changes.broken + nl.changes.made, 0u);
        std::vector<double> linear = test::flatten(lr.stress_rate);
        for (double& x : linear) x *= force;
        errors.push_back(test::rel_l2(test::flatten(nl.stress_change), linear));
      }
      // Second order: the difference is O(F) relative and falls with F.
      EXPECT_LT(errors[0], 100 * 1e-4) << to_string(kind);
      EXPECT_LT(errors[1], errors[0] / 3) << to_string(kind) << ": " << errors[0] << " -> " << errors[1];
    }
  }
}

TYPED_TEST(Sources, PerfectCrystalResponseHasTheSourcesParity) {
  // Inversion through the source maps the balanced point load to minus itself, so the
  // displacement is even and the stress odd; a dipole's load is invariant under inversion
  // through its midpoint, so its displacement is odd and its stress even. map_faces pools the
  // -e face with sign -1 (point) or +1 (dipole) because of this.
  const Packing p = make_fcc({5, 0.742});
  auto find = [&](const Vec3& r) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (norm(p.box.separation(r, p.position(i))) < 1e-6) return i;
    ADD_FAILURE() << "no site at the image";
    return std::size_t{0};
  };
  for (SourceKind kind : {SourceKind::point, SourceKind::dipole}) {
    const Source s = source_of<TypeParam>(p, kind);
    const LinearResponse lr = linear_response(p, s, TypeParam{1.0}, CgParams{});
    ASSERT_TRUE(lr.solve.converged());
    const double u_sign = kind == SourceKind::point ? 1.0 : -1.0, sigma_sign = -u_sign;
    double worst_u = 0, worst_s = 0, scale_u = 0, scale_s = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::size_t j = find(s.origin - p.box.separation(s.origin, p.position(i)));
      worst_u = std::max(worst_u, norm(load3(lr.displacement_rate, j) - u_sign * load3(lr.displacement_rate, i)));
      scale_u = std::max(scale_u, norm(load3(lr.displacement_rate, i)));
      for (int c = 0; c < 6; ++c) {
        worst_s = std::max(worst_s, std::abs(lr.stress_rate[j][c] - sigma_sign * lr.stress_rate[i][c]));
        scale_s = std::max(scale_s, std::abs(lr.stress_rate[i][c]));
      }
    }
    EXPECT_LT(worst_u, 1e-7 * scale_u) << to_string(kind);
    EXPECT_LT(worst_s, 1e-7 * scale_s) << to_string(kind);
  }
}

TYPED_TEST(Sources, PlaneSumRuleOfAPointForce) {
  // With a force F e on the source s and -F e / (N_nr - 1) on every other non-rattler, force
  // balance of the slab between two planes makes the transmitted force vary linearly between
  // them: T(z_s + h) = W_zz / L + F (nbar - n(h)) / (N_nr - 1) for 0 < h < L, n(h) the
  // non-rattlers other than s with heights in (0, h) above s (mod L) and nbar its mean over
  // planes, sum_i (1 - h_i / L) (docs/response.md, "Sources"). At the relaxed state, without
  // the load, T is the same through every plane, W_zz / L.
  const Packing& p = test::relaxed_defected<TypeParam>();
  const TypeParam law{1.0};
  const Source s = source_of<TypeParam>(p, SourceKind::point);
  const ResponseState state = response_state(p, law);
  const double F = 1e-3, L = p.box.L;
  const NonlinearResponse nl = nonlinear_response(p, s, F, law, FireParams{});
  ASSERT_TRUE(nl.relax.converged());
  auto virial_zz = [&](const Packing& q) {
    NeighbourList nlist(0.3);
    nlist.build(q);
    std::vector<double> f(q.positions.size());
    return compute_forces(q, nlist, law, f).virial[2];
  };
  const double w0 = virial_zz(p), w1 = virial_zz(nl.final);
  const Packing& q = nl.final;
  const double zs = q.positions[3 * s.centre + 2];
  std::vector<double> heights;  // of the other non-rattlers above s, in (0, L)
  double nbar = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (state.network.rattler[i] || i == s.centre) continue;
    heights.push_back(q.box.wrap(q.positions[3 * i + 2] - zs));
    nbar += 1 - heights.back() / L;
  }
  const double others = static_cast<double>(heights.size());
  double slope_seen = 0;
  // Heights in (0, L) (L = 7.07 here), between the (001) layers, which lie a/2 = 0.71 apart.
  for (double h : {0.37, 1.91, 2.5, 3.3, 5.05, 6.7}) {
    ASSERT_LT(h, L);
    const double n = static_cast<double>(std::count_if(heights.begin(), heights.end(), [&](double x) { return x < h; }));
    const double expected = w1 / L + F * (nbar - n) / others;
    const double t1 = transmitted_force<TypeParam>(q, zs + h), t0 = transmitted_force<TypeParam>(p, zs + h);
    EXPECT_NEAR(t1, expected, 1e-6 * F) << "h = " << h;
    EXPECT_NEAR(t0, w0 / L, 1e-10) << "h = " << h;  // the unloaded sum rule
    slope_seen = std::max(slope_seen, std::abs(t1 - t0 - (w1 - w0) / L));
  }
  EXPECT_GT(slope_seen, 0.3 * F);  // the load's sawtooth is there, of order F
}

}  // namespace gp
