#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernels/minimise/fire.hpp"
#include "kernels/response/linear_response.hpp"
#include "kernels/stress/plane_sum_rule.hpp"
#include "kernels/stress/profiles.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

const HookeanContact contact{1.0};

// A tight solve, so that the sum rule holds to ~1e-10 of F.
CgParams tight() {
  CgParams cg;
  cg.rel_tol = 1e-12;
  return cg;
}

struct LinearSumRule {
  PlaneForces rate;                 // dT / d(delta_d) per plane
  std::array<double, 3> w_rate{};   // dW_ee / d(delta_d) / L
  double force_rate = 0.5;          // dF / d(delta_d) = k / 2
};

LinearSumRule linear_sum_rule(const Packing& p, std::size_t source) {
  const ResponseState state = response_state(p, contact);
  const Source inflation = inflation_source(p, source, {source});
  const LinearResponse lr = linear_response(p, state, inflation, contact, tight());
  EXPECT_TRUE(lr.solve.converged());
  LinearSumRule out;
  out.rate = plane_force_rates(p, state.nlist, contact, lr.displacement_rate, inflation.diameter_rate, state.active(),
                               p.position(source), sum_rule_offsets(p.box.L));
  const PlaneSumRule rule = plane_sum_rule(out.rate, lr.stress_rate, p.box.L, out.force_rate);
  out.w_rate = rule.delta_W_over_L;
  EXPECT_LT(rule.max_relative_residual, 1e-9);
  return out;
}

// The re-relaxation's plane sum rule: the bond forces of the final state (a list built on its
// own positions) against those of the initial one, through the planes at the source's offsets.
PlaneSumRule nonlinear_sum_rule(const Packing& p, const ResponseState& state, std::size_t source, double dd,
                                const FireParams& fire) {
  const NonlinearResponse nl = nonlinear_response(p, state, inflation_source(p, source, {source}), dd, contact, fire);
  EXPECT_TRUE(nl.relax.converged());
  NeighbourList after(contact_list_skin);
  after.build(nl.final);
  const PlaneForces t =
      plane_force_change(p, state.nlist, nl.final, after, contact, p.position(source), sum_rule_offsets(p.box.L));
  return plane_sum_rule(t, nl.stress_change, p.box.L, dd / 2);
}

// Perfect FCC, n cells: every bond of the source adds k/2 per unit delta_d along it, and an
// affine strain moves no site of a Bravais lattice, so dW_ee/d(delta_d) is the direct term
// sum over the 12 source bonds of (k/2) r (n^e)^2 = 2 k r with r = a / sqrt 2: Delta T =
// Delta W / L = sqrt 2 k a delta_d / (n a) = 2 sqrt 2 F / n (docs/analysis.md).
TEST(PlaneSumRule, PerfectCrystalCarriesTwoRootTwoFOverNThroughEveryPlane) {
  for (int n : {4, 6}) {
    const Packing p = make_fcc({n, 0.742});
    const LinearSumRule s = linear_sum_rule(p, central_particle(p));
    const double expected = 2 * std::numbers::sqrt2 * s.force_rate / n;
    for (std::size_t e = 0; e < 3; ++e) {
      ASSERT_EQ(s.rate.through[e].size(), 3u);
      for (double t : s.rate.through[e]) EXPECT_NEAR(t, expected, 1e-9 * expected) << "n " << n << " axis " << e;
      EXPECT_NEAR(s.w_rate[e], expected, 1e-9 * expected);
    }
  }
}

// The re-relaxed perfect crystal: the plane at x_s + L/2 runs through a layer of sites at
// x = 0 that the response moves by 1e-16 d; each site's side of the plane comes from its own
// coordinate, so it still carries Delta W / L (deciding it from x_i + r_ij, rounded near L,
// put that layer's bonds on both sides: 50 F off).
TEST(PlaneSumRule, PlaneThroughALayerOfSitesCountsEachSiteOnOneSide) {
  const Packing p = make_fcc({6, 0.742});
  const ResponseState state = response_state(p, contact);
  const std::size_t source = central_particle(p);
  const double dd = 1e-3;
  FireParams fire;
  fire.f_tol = 1e-12;
  EXPECT_LT(nonlinear_sum_rule(p, state, source, dd, fire).max_relative_residual, 1e-6);
}

// A relaxed defected packing: Delta T differs between axes and from the crystal's value, but
// is the same through every plane and equals Delta W / L, for the linear response and for the
// nonlinear re-relaxation (T of each state computed from its own bond forces).
TEST(PlaneSumRule, DefectedPackingSatisfiesItForBothMethods) {
  Packing p = remove_sites(make_fcc({5, 0.742}), 60, 4, 0.742);
  FireParams fire;
  ASSERT_TRUE(minimise_fire(p, contact, fire).converged());
  const ResponseState state = response_state(p, contact);
  const std::size_t source = central_particle(p, state.network.rattler);
  const LinearSumRule lin = linear_sum_rule(p, source);
  const double crystal = 2 * std::numbers::sqrt2 * 0.5 / 5;
  double spread = 0;
  for (std::size_t e = 0; e < 3; ++e) spread = std::max(spread, std::abs(lin.w_rate[e] - crystal));
  EXPECT_GT(spread, 1e-3 * crystal);  // not the crystal's number: the check is not trivially met

  const double dd = 1e-4;
  const PlaneSumRule rule = nonlinear_sum_rule(p, state, source, dd, fire);
  // FIRE stops at max|F| < 1e-13: the net force between two planes is below N 1e-13.
  EXPECT_LT(rule.max_relative_residual, 1e-6);
  for (std::size_t e = 0; e < 3; ++e) EXPECT_NEAR(rule.delta_T[e] / dd, lin.w_rate[e], 1e-2 * crystal);
}

// The static sum rule of one state, T_e = W_ee / L, with W from the per-particle stress: it
// holds at equilibrium and fails visibly away from it (what the check guards).
TEST(PlaneSumRule, HoldsAtEquilibriumAndFailsAwayFromIt) {
  Packing p = remove_sites(make_fcc({4, 0.742}), 30, 8, 0.742);
  const Packing start = p;
  ASSERT_TRUE(minimise_fire(p, contact, FireParams{}).converged());
  auto residual = [&](const Packing& q) {
    NeighbourList nlist(0.3);
    nlist.build(q);
    const PlaneForces t = plane_forces(q, nlist, contact, q.position(0), sum_rule_offsets(q.box.L));
    return plane_sum_rule(t, per_particle_stress(q, nlist, contact, volume_per_particle(q)), q.box.L, 1.0)
        .max_relative_residual;
  };
  EXPECT_LT(residual(p), 1e-10);
  EXPECT_GT(residual(start), 1e-4);  // the unrelaxed start: net forces between the planes
}

// The map's background. Summing sigma_i V over one (001) layer of a perfect crystal counts each
// bond to the layers above and below as (a/4) dt_b + (1/2) t_b d|r_b^e| (t_b = f |r^e| / r):
// the first terms give (a/2) Delta T, a layer mean of exactly Delta T / L^2 = Delta W_ee / L^3;
// the second, the prestressed bonds' change of length along e, sums to zero over the box
// (Delta W = L Delta T) but not per layer: the layers next to the source are pushed apart and
// every other gap closes alike. So away from the source every layer has the same mean, below
// the background by a relative amount of order f / (k d) (here the overlap 6.8e-4 times the
// bonds' share: 1.4e-3), and slab_background is Delta W_ee / L^3.
TEST(PlaneSumRule, CrystalLayerMeansAwayFromTheSourceSitAtTheBackground) {
  const int n = 6;
  const Packing p = make_fcc({n, 0.742});
  const std::size_t source = central_particle(p);
  const LinearResponse lr = linear_response(p, inflation_source(p, source, {source}), contact, tight());
  ASSERT_TRUE(lr.solve.converged());
  const double a = p.box.L / n;
  const StressSample sample{p.box, p.positions, volume_weights(p.diameters), lr.stress_rate, p.position(source)};
  const double background = slab_background(sample, 2 * a, a / 2);
  const double expected = 2 * std::numbers::sqrt2 * 0.5 / n / (p.box.L * p.box.L);  // Delta T / L^2
  EXPECT_NEAR(background, expected, 1e-9 * expected);
  double far = NAN;
  for (Face face : all_faces)
    for (double h : {a, 1.5 * a, 2 * a, 3 * a}) {
      double sum = 0, w = 0;
      for (const SlabParticle& q : face_slab(sample, face, h, a / 2)) {
        sum += q.weight * q.sigma;
        w += q.weight;
      }
      if (std::isnan(far)) far = sum / w;
      EXPECT_NEAR(sum / w, far, 1e-9 * expected) << "h = " << h;
    }
  EXPECT_LT(far, expected);
  EXPECT_NEAR(far, expected, 2e-3 * expected);
}

TEST(PlaneSumRule, LinearContactChangesCountGapsThatCloseAndOverlapsThatOpen) {
  // Two particles on the x axis (d = 1), gap 1e-3; a third overlapping the second by 1e-3.
  Packing p;
  p.box.L = 10;
  p.positions = {1.0, 5, 5, 2.001, 5, 5, 2.999, 5, 5};
  p.diameters = {1, 1, 1};
  NeighbourList nlist(0.01);
  nlist.build(p);
  // Particle 0 moves right by 2 per unit delta_d: at delta_d = 1e-3 it closes the 1e-3 gap by
  // 2e-3; particle 2 moves right by 3: the 1e-3 overlap opens by 3e-3.
  const std::vector<double> u = {2, 0, 0, 0, 0, 0, 3, 0, 0};
  const std::vector<double> no_growth(3, 0.0);
  const std::vector<bool> all(3, true);
  const ContactChanges at_1e3 = linear_contact_changes(p, nlist, contact, u, no_growth, all, 1e-3);
  EXPECT_EQ(at_1e3.made, 1u);
  EXPECT_EQ(at_1e3.broken, 1u);
  const ContactChanges at_1e4 = linear_contact_changes(p, nlist, contact, u, no_growth, all, 1e-4);
  EXPECT_EQ(at_1e4.made, 0u);
  EXPECT_EQ(at_1e4.broken, 0u);
  // Growing particle 1's diameter by 8 per unit delta_d (its contact distances by 4) keeps the
  // second contact: 4e-3 more contact distance against 3e-3 more separation.
  const ContactChanges grown = linear_contact_changes(p, nlist, contact, u, std::vector<double>{0, 8, 0}, all, 1e-3);
  EXPECT_EQ(grown.broken, 0u);
  EXPECT_EQ(grown.made, 1u);
  // A rattler's pairs are not the linear model's to predict: it is held still there.
  const ContactChanges rattler = linear_contact_changes(p, nlist, contact, u, no_growth, {true, false, true}, 1e-3);
  EXPECT_EQ(rattler.made + rattler.broken, 0u);
}

}  // namespace

// The force sources (kernels/response/source.hpp) through the plane sum rule, once per law.
// Under a load the planes differ by the load between them; the expected offsets are checked
// against numbers derived here from the source's own particles, and the rule with them holds
// to the solver's tolerance while the rule without them fails by about F/4 (a point force).
template <class Law>
class PlaneSumRuleUnderLoad : public ::testing::Test {};
TYPED_TEST_SUITE(PlaneSumRuleUnderLoad, test::AllLaws, test::LawName);

namespace {

struct LoadedResponse {
  Source source;
  PlaneForces rate;    // dT / dF
  PlaneForces offset;  // plane_load_offsets per unit F
  LinearResponse lr;
};

template <class Law>
LoadedResponse loaded_response(const Packing& p, SourceKind kind, int axis) {
  const Law law{1.0};
  const ResponseState state = response_state(p, law);
  LoadedResponse out{make_source(p, state, law, SourceSpec{kind, 0.0, axis}), {}, {}, {}};
  out.lr = linear_response(p, state, out.source, law, tight());
  EXPECT_TRUE(out.lr.solve.converged());
  const Vec3 planes = p.position(out.source.centre);
  const std::vector<double> offsets = sum_rule_offsets(p.box.L);
  out.rate = plane_force_rates(p, state.nlist, law, out.lr.displacement_rate, out.source.diameter_rate,
                               state.active(), planes, offsets);
  out.offset = plane_load_offsets(p, out.source.load, planes, offsets);
  return out;
}

}  // namespace

TYPED_TEST(PlaneSumRuleUnderLoad, PointForceFollowsTheSawtoothOfItsBalancingLoad) {
  const Packing& p = test::relaxed_defected<TypeParam>();
  for (int axis : {0, 2}) {
    const LoadedResponse r = loaded_response<TypeParam>(p, SourceKind::point, axis);
    // Along the axis the balancing load -F/(N_nr - 1) spreads evenly: F (1/2 - o/L) at the
    // planes o = L/4, L/2, 3L/4, to the packing's layering (a plane's slab holds a quarter of
    // the particles, give or take a layer's share). Across the axis no load: no offset.
    const double expected[3] = {0.25, 0.0, -0.25};
    for (std::size_t e = 0; e < 3; ++e)
      for (std::size_t k = 0; k < 3; ++k) {
        if (static_cast<int>(e) == axis) {
          EXPECT_NEAR(r.offset.through[e][k], expected[k], 0.06) << "axis " << axis << " plane " << k;
        } else {
          EXPECT_EQ(r.offset.through[e][k], 0.0);
        }
      }
    const PlaneSumRule with = plane_sum_rule(r.rate, r.lr.stress_rate, p.box.L, 1.0, r.offset);
    EXPECT_LT(with.max_relative_residual, 1e-8) << "axis " << axis;
    const PlaneSumRule without = plane_sum_rule(r.rate, r.lr.stress_rate, p.box.L, 1.0);
    EXPECT_GT(without.max_relative_residual, 0.15) << "axis " << axis;
  }
}

TYPED_TEST(PlaneSumRuleUnderLoad, PointForceReRelaxationMatchesToo) {
  const Packing& p = test::relaxed_defected<TypeParam>();
  const TypeParam law{1.0};
  const ResponseState state = response_state(p, law);
  const Source source = make_source(p, state, law, SourceSpec{SourceKind::point, 0.0, 2});
  const double F = 1e-3;
  const NonlinearResponse nl = nonlinear_response(p, state, source, F, law, FireParams{});
  ASSERT_TRUE(nl.relax.converged());
  NeighbourList after(contact_list_skin);
  after.build(nl.final);
  const Vec3 planes = p.position(source.centre);
  const std::vector<double> offsets = sum_rule_offsets(p.box.L);
  const PlaneForces t = plane_force_change(p, state.nlist, nl.final, after, law, planes, offsets);
  // The offsets of the final state, whose particles' sides T(final) was taken with; those of
  // the initial positions differ by the load's moment over the displacement, F^2 u / L.
  auto load_at = [&](const Packing& q) {
    PlaneForces load = plane_load_offsets(q, source.load, planes, offsets);
    for (auto& axis : load.through)
      for (double& v : axis) v *= F;
    return load;
  };
  // FIRE stops at max|F_i| < 1e-13: the net force between two planes is below N 1e-13.
  EXPECT_LT(plane_sum_rule(t, nl.stress_change, p.box.L, F, load_at(nl.final)).max_relative_residual, 1e-6);
  EXPECT_GT(plane_sum_rule(t, nl.stress_change, p.box.L, F, load_at(p)).max_relative_residual, 1e-5);
  EXPECT_GT(plane_sum_rule(t, nl.stress_change, p.box.L, F).max_relative_residual, 0.15);
}

TYPED_TEST(PlaneSumRuleUnderLoad, DipoleShiftsEveryPlaneByItsMomentOverL) {
  const Packing& p = test::relaxed_defected<TypeParam>();
  const LoadedResponse r = loaded_response<TypeParam>(p, SourceKind::dipole, 2);
  // -F n on s, +F n on its partner q, both within a bond of the source plane: no load between
  // the planes, and the offset is the moment F n_e r_e / L, r = r_q - r_s.
  const std::size_t s = r.source.particles.at(0), q = r.source.particles.at(1);
  const Vec3 rsq = p.box.separation(p.position(s), p.position(q));
  const Vec3 n = (1.0 / norm(rsq)) * rsq;
  for (std::size_t e = 0; e < 3; ++e)
    for (double v : r.offset.through[e]) EXPECT_NEAR(v, n[e] * rsq[e] / p.box.L, 1e-14);
  EXPECT_LT(plane_sum_rule(r.rate, r.lr.stress_rate, p.box.L, 1.0, r.offset).max_relative_residual, 1e-8);
  EXPECT_GT(plane_sum_rule(r.rate, r.lr.stress_rate, p.box.L, 1.0).max_relative_residual, 1e-2);
}

}  // namespace gp
