// The random packing protocol (kernels/generation/random_packing.hpp): the start's sizes, box
// and seeding, and relaxed packings checked against an O(N^2) force sum that uses neither the
// neighbour list nor the law's struct.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "kernels/generation/random_packing.hpp"
#include "kernels/interaction/contacts.hpp"
#include "kernels/minimise/fire.hpp"
#include "test_support.hpp"

namespace gp {
namespace {

// Hookean forces on every particle by brute force over all pairs (test_support.hpp's minimum image).
std::vector<double> brute_force_forces(const Packing& p, double k) {
  const std::size_t n = p.size();
  std::vector<double> f(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double d[3];
      const double r2 = test::brute_force_offset(p, i, j, d);
      const double r = std::sqrt(r2), dij = 0.5 * (p.diameters[i] + p.diameters[j]);
      if (!(r < dij)) continue;
      const double magnitude = k * (dij - r);  // repulsive, along the line of centres
      for (int a = 0; a < 3; ++a) {
        f[3 * i + a] -= magnitude * d[a] / r;
        f[3 * j + a] += magnitude * d[a] / r;
      }
    }
  return f;
}

double max_norm(const std::vector<double>& f) {
  double m = 0;
  for (std::size_t i = 0; i < f.size(); i += 3) m = std::max(m, std::hypot(f[i], f[i + 1], f[i + 2]));
  return m;
}

// Pairs in contact by brute force, and how many of them join two large particles.
struct PairCount {
  std::size_t contacts = 0, large_large = 0;
};
PairCount brute_force_contacts(const Packing& p) {
  PairCount c;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double d[3];
      const double r2 = test::brute_force_offset(p, i, j, d);
      const double dij = 0.5 * (p.diameters[i] + p.diameters[j]);
      if (r2 < dij * dij) {
        ++c.contacts;
        c.large_large += p.diameters[i] > 1 && p.diameters[j] > 1;
      }
    }
  return c;
}

Packing relaxed(std::size_t n, double phi, Dispersity dispersity, std::uint64_t seed) {
  Packing p = make_random_packing(n, phi, dispersity, seed);
  const FireResult r = minimise_fire(p, HookeanContact{1.0}, FireParams{});
  EXPECT_TRUE(r.converged()) << r.describe(FireParams{});
  return p;
}

TEST(RandomPacking, SizesBoxAndVolumeFraction) {
  const Packing mono = make_random_packing(100, 0.7, Dispersity::mono, 1);
  EXPECT_TRUE(std::all_of(mono.diameters.begin(), mono.diameters.end(), [](double d) { return d == 1.0; }));
  EXPECT_NEAR(mono.packing_fraction(), 0.7, 1e-14);
  EXPECT_NEAR(mono.box.L, std::cbrt(100 * std::numbers::pi / (6 * 0.7)), 1e-13);
  const Packing bi = make_random_packing(100, 0.7, Dispersity::bidisperse, 1);
  EXPECT_EQ(std::count(bi.diameters.begin(), bi.diameters.end(), 1.0), 50);
  EXPECT_EQ(std::count(bi.diameters.begin(), bi.diameters.end(), 1.4), 50);
  EXPECT_NEAR(bi.packing_fraction(), 0.7, 1e-14);
  EXPECT_NO_THROW(validate(bi));
  EXPECT_TRUE(std::all_of(bi.positions.begin(), bi.positions.end(), [&](double x) { return x >= 0 && x < bi.box.L; }));
}

TEST(RandomPacking, BadInputIsRefusedWithTheReason) {
  EXPECT_NE(test::invalid_argument_message([] { parse_dispersity("tridisperse"); }).find("mono, bidisperse"),
            std::string::npos);
  EXPECT_EQ(parse_dispersity("bidisperse"), Dispersity::bidisperse);
  EXPECT_EQ(std::string(to_string(Dispersity::mono)), "mono");
  EXPECT_NE(test::invalid_argument_message([] { make_random_packing(101, 0.7, Dispersity::bidisperse, 1); }).find("odd"),
            std::string::npos);
  EXPECT_NE(test::invalid_argument_message([] { make_random_packing(100, 0.81, Dispersity::mono, 1); }).find("phi"),
            std::string::npos);
  EXPECT_NE(test::invalid_argument_message([] { make_random_packing(8, 0.7, Dispersity::mono, 1); }).find("minimum image"),
            std::string::npos);
  EXPECT_THROW(make_random_packing(0, 0.7, Dispersity::mono, 1), std::invalid_argument);
}

TEST(RandomPacking, SeedDeterminesTheStartAndPhiOnlyScalesIt) {
  const Packing a = make_random_packing(64, 0.7, Dispersity::mono, 5);
  EXPECT_EQ(a.positions, make_random_packing(64, 0.7, Dispersity::mono, 5).positions);
  EXPECT_NE(a.positions, make_random_packing(64, 0.7, Dispersity::mono, 6).positions);
  // Common random numbers across phi: the same seed gives the same start in box units.
  const Packing b = make_random_packing(64, 0.65, Dispersity::mono, 5);
  for (std::size_t c = 0; c < a.positions.size(); ++c)
    EXPECT_NEAR(a.positions[c] / a.box.L, b.positions[c] / b.box.L, 1e-15);
}

class RelaxedRandom : public ::testing::TestWithParam<Dispersity> {};

TEST_P(RelaxedRandom, BruteForceForcesVanishAndContactsAgree) {
  const Packing p = relaxed(256, 0.70, GetParam(), 11);
  const std::vector<double> f = brute_force_forces(p, 1.0);
  EXPECT_LT(max_norm(f), 1e-12);
  // Jammed (phi 0.70 is above phi_J of both distributions): a rigid network carries force,
  // so the vanishing sum is one of balanced contacts, not of no contacts at all.
  const PairCount truth = brute_force_contacts(p);
  EXPECT_GT(truth.contacts, 3 * p.size());
  NeighbourList nlist(0.3);
  nlist.build(p);
  const ContactStats st = contact_statistics(p, nlist, HookeanContact{1.0});
  EXPECT_EQ(st.contacts, truth.contacts);
  if (GetParam() == Dispersity::bidisperse) {
    EXPECT_GT(truth.large_large, p.size() / 4);
  }
}

TEST_P(RelaxedRandom, OneAndTwoThreadsGiveTheSameBits) {
  auto run = [&] { return relaxed(128, 0.72, GetParam(), 3).positions; };
  EXPECT_EQ(test::with_threads(1, run), test::with_threads(2, run));
}

// Energy of the packing scaled affinely by s (box and positions), by brute force.
double scaled_energy(const Packing& p, double s) {
  Packing q = p;
  q.box.L *= s;
  for (double& x : q.positions) x *= s;
  return test::brute_force_energy<HookeanContact>(q, 1.0);
}

TEST_P(RelaxedRandom, PressureIsMinusTheEnergysVolumeDerivative) {
  const Packing p = relaxed(256, 0.70, GetParam(), 12);
  NeighbourList nlist(0.3);
  nlist.build(p);
  const ContactStats st = contact_statistics(p, nlist, HookeanContact{1.0});
  // p = -dU/dV, V = L^3 s^3: central difference in s at s = 1, dV/ds = 3 V.
  const double h = 1e-6;
  const double dU_ds = (scaled_energy(p, 1 + h) - scaled_energy(p, 1 - h)) / (2 * h);
  const double volume = p.box.L * p.box.L * p.box.L;
  EXPECT_GT(st.pressure, 1e-3);
  EXPECT_NEAR(st.pressure, -dU_ds / (3 * volume), 1e-6 * st.pressure);
}

TEST_P(RelaxedRandom, JammedAboveAndUnjammedBelowTheJammingPoint) {
  // Above phi_J (0.64 mono, 0.65 bidisperse) the network is rigid: z_nr >= 6, and Maxwell's
  // count for a rigid periodic network, N_c' >= 3 (N' - 1), holds with margin.
  for (double phi : {0.68, 0.75}) {
    const Packing p = relaxed(256, phi, GetParam(), 21);
    NeighbourList nlist(0.3);
    nlist.build(p);
    const ContactStats st = contact_statistics(p, nlist, HookeanContact{1.0});
    EXPECT_TRUE(is_jammed(st)) << "phi " << phi << " z_nr " << st.z_nr << " rattlers " << st.rattlers;
    EXPECT_GE(st.z_nr, z_isostatic) << "phi " << phi;
    EXPECT_GE(st.contacts_non_rattler, 3 * (st.particles - st.rattlers - 1)) << "phi " << phi;
    EXPECT_GT(st.pressure, 0) << "phi " << phi;
  }
  // Well below phi_J the quench ends with every overlap gone.
  const Packing dilute = relaxed(256, 0.50, GetParam(), 21);
  NeighbourList nlist(0.3);
  nlist.build(dilute);
  const ContactStats st = contact_statistics(dilute, nlist, HookeanContact{1.0});
  EXPECT_FALSE(is_jammed(st));
  EXPECT_EQ(st.pressure, 0.0);
}

TEST(RandomPacking, JammingNeedsIsostaticityAndEnoughNonRattlers) {
  ContactStats st;
  st.particles = 100;
  st.rattlers = 4;
  st.z_nr = 6.2;
  EXPECT_TRUE(is_jammed(st));
  st.z_nr = 5.99;
  EXPECT_FALSE(is_jammed(st));
  st.z_nr = 7;
  st.rattlers = 51;
  EXPECT_FALSE(is_jammed(st));
  EXPECT_FALSE(is_jammed(ContactStats{}));
}

INSTANTIATE_TEST_SUITE_P(Dispersities, RelaxedRandom, ::testing::Values(Dispersity::mono, Dispersity::bidisperse),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace gp
