// Generation protocols (kernels/generation/generation.hpp), each against an independent truth: the
// displacement bound, the equipartition value 3/2 N T, momentum conservation, energy
// conservation of undamped velocity Verlet, the target volume fraction, and bit-identity for
// 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/interaction/forces.hpp"
#include "kernels/generation/generation.hpp"
#include "kernels/generation/lattice.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

double momentum_component(const std::vector<double>& v, int a) {
  double s = 0;
  for (std::size_t i = 0; i < v.size() / 3; ++i) s += v[3 * i + a];
  return s;
}

TEST(Generation, JitterMovesEveryCoordinateByAtMostTheAmplitude) {
  const Packing lattice = make_fcc({4, 0.742});
  const double amplitude = 0.2;
  Packing p = lattice;
  jitter_positions(p, amplitude, 11);
  double largest = 0;
  bool all_moved = true;
  for (std::size_t c = 0; c < p.positions.size(); ++c) {
    const double d = std::abs(p.box.minimum_image(p.positions[c] - lattice.positions[c]));
    largest = std::max(largest, d);
    all_moved &= d > 0;
    EXPECT_GE(p.positions[c], 0.0);
    EXPECT_LT(p.positions[c], p.box.L);
  }
  EXPECT_LE(largest, amplitude * (1 + 1e-12));
  EXPECT_GT(largest, 0.9 * amplitude);  // 768 uniform draws: the largest is near the bound
  EXPECT_TRUE(all_moved);
  Packing q = lattice;
  jitter_positions(q, amplitude, 11);
  EXPECT_EQ(p.positions, q.positions);
  Packing r = lattice;
  jitter_positions(r, amplitude, 12);
  EXPECT_NE(p.positions, r.positions);
}

TEST(Generation, ThermalVelocitiesHaveZeroMomentumAndEquipartition) {
  const std::size_t n = 20000;
  const double T = 2.5e-3;
  const std::vector<double> v = thermal_velocities(n, T, 5);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(momentum_component(v, a), 0.0, 1e-12);
  // K = (1/2) sum v^2 has mean (3N - 3) T / 2 and standard deviation T sqrt(3N / 2)
  // (a chi-square with 3N - 3 degrees of freedom); allow 4 standard deviations.
  const double expected = 1.5 * static_cast<double>(n - 1) * T;
  const double sigma = T * std::sqrt(1.5 * static_cast<double>(n));
  EXPECT_NEAR(kinetic_energy(v), expected, 4 * sigma);
  // Each component is normal: the fraction within one standard deviation is 0.6827.
  std::size_t inside = 0;
  for (double x : v) inside += std::abs(x) < std::sqrt(T);
  EXPECT_NEAR(static_cast<double>(inside) / static_cast<double>(v.size()), 0.6827, 0.01);
  EXPECT_EQ(v, thermal_velocities(n, T, 5));
}

// Undamped velocity Verlet conserves K + U to O(dt^2). Documented tolerance: on a jittered
// N = 256 crystal with T = 1e-4 (K0 = 0.037, U0 = 0.167 k d^2), over 20 time units (~5 contact
// periods) the largest |K + U - E0| must stay below 2e-5 E0. Measured: 1.1e-5 E0 at dt = 0.005,
// 4.3e-5 E0 at dt = 0.01 (x4: second order), 1.1e-3 E0 at dt = 0.05, so the test fails for a
// first-order or inconsistent integrator, or a time step twice as large.
template <class Law>
class GenerationUnderEachLaw : public ::testing::Test {};
TYPED_TEST_SUITE(GenerationUnderEachLaw, test::AllLaws, test::LawName);

TYPED_TEST(GenerationUnderEachLaw, UndampedVerletConservesEnergy) {
  Packing p = test::jittered_fcc(4, 0.742, 0.05, 3);
  std::vector<double> v = thermal_velocities(p.size(), 1e-4, 9);
  MdParams md;
  md.dt = 0.005;
  md.steps = 4000;
  md.track_energy = true;
  const MdResult r = damped_md(p, v, TypeParam{1.0}, md);
  EXPECT_EQ(r.steps, 4000u);
  EXPECT_GT(r.kinetic_start, 0);
  EXPECT_GT(r.potential_start, 0);
  const double e0 = r.kinetic_start + r.potential_start;
  EXPECT_LT(r.max_energy_deviation, 2e-5 * e0)
      << "K0 = " << r.kinetic_start << " U0 = " << r.potential_start;
  EXPECT_NEAR(r.kinetic_end + r.potential_end, e0, 2e-5 * e0);
  // Total momentum stays zero (forces are pairwise antisymmetric).
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(momentum_component(v, a), 0.0, 1e-10);
}

TYPED_TEST(GenerationUnderEachLaw, DampingRemovesEnergy) {
  Packing p = test::jittered_fcc(4, 0.742, 0.05, 3);
  std::vector<double> v = thermal_velocities(p.size(), 1e-4, 9);
  MdParams md;
  md.dt = 0.02;
  md.steps = 2000;
  md.damping = 0.5;
  const MdResult r = damped_md(p, v, TypeParam{1.0}, md);
  EXPECT_LT(r.kinetic_end + r.potential_end, 0.01 * (r.kinetic_start + r.potential_start));
}

TYPED_TEST(GenerationUnderEachLaw, StepwiseEndsExactlyAtPhi) {
  Packing p = remove_sites(make_fcc({4, 0.742}), 20, 4, 0.62);
  jitter_positions(p, 0.1, 2);
  FireParams loose;
  loose.f_tol = 1e-6;
  const CompressionResult r = compress_stepwise(p, 0.742, 0.02, TypeParam{1.0}, loose);
  EXPECT_NEAR(p.packing_fraction(), 0.742, 1e-14);
  EXPECT_EQ(r.increments, 7u);  // 0.62 -> 0.64, ..., 0.74, 0.742
  validate(p);
  EXPECT_THROW(compress_stepwise(p, 0.70, 0.01, TypeParam{1.0}, loose), std::invalid_argument);
}

TEST(Generation, PlainReproducesRemoveSites) {
  const Packing lattice = make_fcc({4, 0.742});
  GenerationProtocol g;
  const Packing a = prepare_defected(lattice, 30, 8, 0.742, g, HookeanContact{1.0}, FireParams{});
  const Packing b = remove_sites(lattice, 30, 8, 0.742);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.box.L, b.box.L);
}

TEST(Generation, ValidateNamesTheField) {
  GenerationProtocol g;
  g.kind = GenerationProtocol::Kind::jitter;
  EXPECT_NE(test::invalid_argument_message([&] { g.validate(); }).find("jitter"), std::string::npos);
  g.jitter = -1;
  EXPECT_NE(test::invalid_argument_message([&] { g.validate(); }).find("jitter = -1"), std::string::npos);
  g = GenerationProtocol{};
  g.kind = GenerationProtocol::Kind::stepwise;
  EXPECT_NE(test::invalid_argument_message([&] { g.validate(); }).find("phi_start"), std::string::npos);
  g.phi_start = 0.8;
  EXPECT_NE(test::invalid_argument_message([&] {
              prepare_defected(make_fcc({4, 0.742}), 10, 1, 0.742, g, HookeanContact{1.0}, FireParams{});
            }).find("phi_start"),
            std::string::npos);
  EXPECT_THROW(parse_generation_kind("melt"), std::invalid_argument);
  EXPECT_EQ(parse_generation_kind("anneal"), GenerationProtocol::Kind::anneal);
}

TYPED_TEST(GenerationUnderEachLaw, EveryProtocolIsBitIdenticalForOneAndTwoThreads) {
  // N = 2048 sites (cells 8) so that loops and reductions split into several chunks.
  const Packing lattice = make_fcc({8, 0.742});
  std::vector<GenerationProtocol> protocols(4);
  protocols[1].kind = GenerationProtocol::Kind::jitter;
  protocols[1].jitter = 0.2;
  protocols[2].kind = GenerationProtocol::Kind::anneal;
  protocols[2].jitter = 0.05;
  protocols[2].temperature = 1e-3;
  protocols[2].anneal_time = 10;
  protocols[2].damping = 0.1;
  protocols[3].kind = GenerationProtocol::Kind::stepwise;
  protocols[3].phi_start = 0.70;
  protocols[3].phi_step = 0.01;
  protocols[3].jitter = 0.1;
  protocols[3].temperature = 1e-3;
  protocols[3].anneal_time = 5;
  protocols[3].damping = 0.1;
  for (const auto& g : protocols) {
    auto run = [&] {
      FireParams fire;
      fire.f_tol = 1e-10;
      Packing p = prepare_defected(lattice, 120, 6, 0.742, g, TypeParam{1.0}, fire);
      const FireResult r = minimise_fire(p, TypeParam{1.0}, fire);
      EXPECT_TRUE(r.converged()) << g.label();
      return p;
    };
    const Packing one = test::with_threads(1, run);
    const Packing two = test::with_threads(2, run);
    EXPECT_EQ(one.positions, two.positions) << g.label();
    EXPECT_EQ(one.box.L, two.box.L) << g.label();
  }
  const std::vector<double> v1 = test::with_threads(1, [] { return thermal_velocities(5000, 1e-3, 3); });
  const std::vector<double> v2 = test::with_threads(2, [] { return thermal_velocities(5000, 1e-3, 3); });
  EXPECT_EQ(v1, v2);
}

}  // namespace
}  // namespace gp
