#include <gtest/gtest.h>

#include "kernels/interaction/contacts.hpp"
#include "test_support.hpp"

namespace gp {

template <class Law>
class Contacts : public ::testing::Test {};
TYPED_TEST_SUITE(Contacts, test::AllLaws, test::LawName);

TYPED_TEST(Contacts, RattlersAreRemovedIteratively) {
  // A dilute box with a hand-made cluster: particle 0 touches 1..5 (5 contacts), particle 1
  // touches 0 and 6, 7 (3 contacts). Particles 1..7 have < 4 contacts, so they rattle; once
  // they go, 0 has none and rattles too: every particle is a rattler.
  Packing p;
  p.box.L = 12;
  auto add = [&](double x, double y, double z) {
    p.positions.insert(p.positions.end(), {x, y, z});
    p.diameters.push_back(1.0);
  };
  add(6, 6, 6);
  add(6.99, 6, 6);
  add(5.01, 6, 6);
  add(6, 6.99, 6);
  add(6, 5.01, 6);
  add(6, 6, 6.99);
  add(7.5, 6.8, 6);
  add(7.5, 5.2, 6);
  NeighbourList nlist(0.3);
  nlist.build(p);
  const ContactNetwork net = contact_network(p, nlist, TypeParam{1.0});
  EXPECT_EQ(net.degree[0], 5u);
  EXPECT_EQ(net.degree[1], 3u);
  const ContactStats st = contact_statistics(p, nlist, TypeParam{1.0});
  EXPECT_EQ(st.contacts, 7u);
  EXPECT_DOUBLE_EQ(st.z, 2.0 * 7 / 8);
  EXPECT_EQ(st.rattlers, 8u);
  EXPECT_EQ(st.z_nr, 0.0);
  // f_av is the mean force over the contacts, f = dU/d(delta) of the law's truth (central
  // difference), not the force at the mean overlap (they differ for a nonlinear law).
  double mean_overlap = 0, mean_force = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double delta = 1.0 - norm(p.box.separation(p.position(i), p.position(j)));
      if (delta <= 0) continue;
      const double h = 1e-6 * delta;
      mean_overlap += delta / 7;
      mean_force += (test::Truth<TypeParam>::energy(1.0, delta + h) - test::Truth<TypeParam>::energy(1.0, delta - h)) / (2 * h) / 7;
    }
  EXPECT_NEAR(st.mean_overlap, mean_overlap, 1e-15);
  EXPECT_NEAR(st.f_av, mean_force, 1e-9 * mean_force);
}

TYPED_TEST(Contacts, OneVacancyLeavesTwelveNeighboursWithElevenContacts) {
  // Remove one site from a perfect crystal, without relaxing: its 12 neighbours keep 11
  // contacts each, nobody rattles, z = 12 (N - 13) / N + 11 * 12 / N = 12 - 24 / N.
  Packing p = make_fcc({4, 0.742});
  p.positions.erase(p.positions.begin(), p.positions.begin() + 3);
  p.diameters.erase(p.diameters.begin());
  NeighbourList nlist(0.3);
  nlist.build(p);
  const ContactStats st = contact_statistics(p, nlist, TypeParam{1.0});
  const double n = static_cast<double>(p.size());
  EXPECT_NEAR(st.z, (12.0 * n - 12.0) / n, 1e-12);
  EXPECT_EQ(st.rattlers, 0u);
}

}  // namespace gp
