#include <gtest/gtest.h>

#include <numbers>
#include <set>

#include "kernels/interaction/contacts.hpp"
#include "kernels/interaction/forces.hpp"
#include "kernels/generation/lattice.hpp"
#include "law_truth.hpp"

namespace gp {

TEST(Fcc, SizeBoxAndOverlapAsProtocolSays) {
  const Packing p = make_fcc({16, 0.742});
  EXPECT_EQ(p.size(), 16384u);
  EXPECT_NEAR(p.box.L, 22.6, 0.05);
  EXPECT_NEAR(p.packing_fraction(), 0.742, 1e-12);
  const double a = p.box.L / 16;
  EXPECT_NEAR(1.0 - a / std::numbers::sqrt2, 6.8e-4, 0.05e-4);  // nearest-neighbour overlap
  // A site sits exactly at the box centre.
  bool centre = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 r = p.position(i);
    centre |= std::abs(r.x - p.box.L / 2) < 1e-12 && std::abs(r.y - p.box.L / 2) < 1e-12 &&
              std::abs(r.z - p.box.L / 2) < 1e-12;
  }
  EXPECT_TRUE(centre);
}

template <class Law>
class FccUnderEachLaw : public ::testing::Test {};
TYPED_TEST_SUITE(FccUnderEachLaw, test::AllLaws, test::LawName);

TYPED_TEST(FccUnderEachLaw, PerfectCrystalHasTwelveContactsAndNoNetForce) {
  const Packing p = make_fcc({6, 0.742});
  NeighbourList nlist(0.3);
  nlist.build(p);
  std::vector<double> f(p.positions.size());
  const ForceSummary s = compute_forces(p, nlist, TypeParam{1.0}, f);
  EXPECT_LT(s.max_force, 1e-14);  // by symmetry, up to round-off
  const ContactStats st = contact_statistics(p, nlist, TypeParam{1.0});
  EXPECT_DOUBLE_EQ(st.z, 12.0);
  EXPECT_EQ(st.rattlers, 0u);
  EXPECT_DOUBLE_EQ(st.z_nr, 12.0);
  const double overlap = 1.0 - p.box.L / 6 / std::numbers::sqrt2;
  EXPECT_NEAR(st.mean_overlap, overlap, 1e-12);
  const double h = 1e-6 * overlap;  // every contact has the same overlap: f_av = f(overlap) = U'
  const double force =
      (test::Truth<TypeParam>::energy(1.0, overlap + h) - test::Truth<TypeParam>::energy(1.0, overlap - h)) / (2 * h);
  EXPECT_NEAR(st.f_av, force, 1e-8 * force);
  EXPECT_NEAR(s.energy, 6.0 * static_cast<double>(p.size()) * test::Truth<TypeParam>::energy(1.0, overlap), 1e-12);
}

TEST(Defects, RemovesDistinctSitesAndKeepsPhi) {
  const Packing lattice = make_fcc({6, 0.742});
  const Packing d = remove_sites(lattice, 100, 7, 0.742);
  EXPECT_EQ(d.size(), lattice.size() - 100);
  EXPECT_NEAR(d.packing_fraction(), 0.742, 1e-12);
  EXPECT_NEAR(d.box.L, box_side_for(d.size(), 0.742), 1e-12);
  // Scaled back, every remaining particle is a distinct lattice site.
  const double s = lattice.box.L / d.box.L;
  std::set<std::array<long, 3>> sites;
  const double a = lattice.box.L / 6;
  for (std::size_t i = 0; i < d.size(); ++i) {
    std::array<long, 3> key{};
    for (int c = 0; c < 3; ++c) {
      const double u = d.positions[3 * i + c] * s / (a / 2);
      key[c] = std::lround(u);
      EXPECT_NEAR(u, static_cast<double>(key[c]), 1e-9);
    }
    sites.insert(key);
  }
  EXPECT_EQ(sites.size(), d.size());
}

TEST(Defects, SeedDeterminesTheChoice) {
  const Packing lattice = make_fcc({4, 0.742});
  EXPECT_EQ(remove_sites(lattice, 20, 3, 0.742).positions, remove_sites(lattice, 20, 3, 0.742).positions);
  EXPECT_NE(remove_sites(lattice, 20, 3, 0.742).positions, remove_sites(lattice, 20, 4, 0.742).positions);
}

TEST(Defects, BadInputIsRejected) {
  const Packing lattice = make_fcc({2, 0.742});
  EXPECT_THROW(remove_sites(lattice, lattice.size(), 1, 0.742), std::invalid_argument);
  EXPECT_THROW(remove_sites(lattice, 1, 1, 1.5), std::invalid_argument);
  EXPECT_THROW(make_fcc({0, 0.742}), std::invalid_argument);
  EXPECT_THROW(make_fcc({4, 0.0}), std::invalid_argument);
}

}  // namespace gp
