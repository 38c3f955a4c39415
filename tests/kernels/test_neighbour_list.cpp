#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <utility>

#include "kernels/neighbour_list.hpp"
#include "test_support.hpp"

namespace gp {

TEST(NeighbourList, HoldsExactlyThePairsWithinTheCutoff) {
  for (int cells : {2, 5}) {  // 2: the all-pairs fallback; 5: the cell grid
    const Packing p = test::jittered_fcc(cells, 0.742, 0.3, 9);
    NeighbourList nlist(0.4);
    nlist.build(p);
    const double rc = nlist.cutoff();
    for (std::size_t i = 0; i < p.size(); ++i) {
      std::set<std::uint32_t> expected;
      for (std::size_t j = 0; j < p.size(); ++j)
        if (j != i && norm(p.box.separation(p.position(i), p.position(j))) < rc) expected.insert(j);
      const auto row = nlist.neighbours(i);
      EXPECT_EQ(std::set<std::uint32_t>(row.begin(), row.end()), expected) << "cells " << cells << " i " << i;
      EXPECT_TRUE(std::is_sorted(row.begin(), row.end()));
    }
  }
}

TEST(NeighbourList, RebuildsOnlyPastHalfTheSkin) {
  Packing p = make_fcc({5, 0.742});
  NeighbourList nlist(0.2);
  nlist.build(p);
  p.positions[0] += 0.099;  // below skin / 2
  EXPECT_FALSE(nlist.update(p));
  p.positions[0] += 0.002;  // now 0.101 > skin / 2
  EXPECT_TRUE(nlist.update(p));
  EXPECT_EQ(nlist.builds(), 2u);
  p.diameters[3] = 1.01;  // a larger particle needs a larger cut-off
  EXPECT_TRUE(nlist.update(p));
}

TEST(NeighbourList, TheCallersDisplacementDecidesTheRebuild) {
  Packing p = make_fcc({5, 0.742});
  NeighbourList nlist(0.2);
  nlist.build(p);
  // Across the periodic boundary: x = 0 moved to L - 0.05 is a displacement of 0.05.
  const std::size_t i = 0;
  ASSERT_EQ(p.positions[0], 0.0);
  p.positions[0] = p.box.L - 0.05;
  EXPECT_NEAR(nlist.displacement_squared(i, p.position(i)), 0.05 * 0.05, 1e-12);
  EXPECT_FALSE(nlist.update(p, 0.05 * 0.05));
  EXPECT_TRUE(nlist.update(p, 0.101 * 0.101));  // past skin / 2
  EXPECT_EQ(nlist.displacement_squared(i, p.position(i)), 0.0);  // the new reference
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(nlist.update(p, nan));  // an unknown displacement never keeps a stale list
  EXPECT_EQ(nlist.builds(), 3u);
}

TEST(NeighbourList, PairIdsNameBothParticlesAndArePadded) {
  const Packing p = test::jittered_fcc(4, 0.742, 0.1, 2);
  NeighbourList nlist(0.3);
  nlist.build(p);
  const auto first = nlist.pair_first(), second = nlist.pair_second();
  ASSERT_EQ(first.size() % NeighbourList::pair_padding, 0u);
  ASSERT_GE(first.size(), nlist.pairs());
  ASSERT_LT(first.size(), nlist.pairs() + NeighbourList::pair_padding);
  std::set<std::pair<std::uint32_t, std::uint32_t>> from_rows, from_ids;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j : nlist.neighbours(i))
      if (j > i) from_rows.insert({static_cast<std::uint32_t>(i), j});
  for (std::size_t id = 0; id < nlist.pairs(); ++id) {
    EXPECT_LT(first[id], second[id]);
    from_ids.insert({first[id], second[id]});
  }
  EXPECT_EQ(from_ids, from_rows);
  EXPECT_EQ(from_ids.size(), nlist.pairs());
}

TEST(NeighbourList, RejectsABoxTooSmallForTheCutoff) {
  const Packing p = make_fcc({1, 0.742});  // L = 1.41 < 2 (d + skin)
  NeighbourList nlist(0.3);
  EXPECT_THROW(nlist.build(p), std::invalid_argument);
  EXPECT_THROW(NeighbourList(-1.0), std::invalid_argument);
}

}  // namespace gp
