#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <set>
#include <utility>

#include "kernels/fast_image.hpp"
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

namespace {

// A jittered FCC packing, optionally polydisperse and with its last `drop` particles removed
// (a particle count that is not a multiple of the slice width).
Packing varied_packing(int cells, double amplitude, std::uint64_t seed, bool polydisperse, std::size_t drop) {
  Packing p = test::jittered_fcc(cells, 0.742, amplitude, seed);
  if (polydisperse) {
    Rng rng(seed + 1);
    for (double& d : p.diameters) d = 0.9 + 0.2 * uniform_unit(rng);
  }
  p.positions.resize(3 * (p.size() - drop));
  p.diameters.resize(p.size() - drop);
  return p;
}

}  // namespace

TEST(NeighbourList, RowsArePairIdsAndSlicesOfTheBruteForceList) {
  struct Case {
    int cells;
    double amplitude, skin;
    bool polydisperse;
    std::size_t drop;
  };
  // cells 2: the all-pairs fallback; 3: a grid of 3 cells a side, where every row of cells
  // wraps; 4, 5 (skin 0.5) and 7: larger grids.
  for (const Case c : {Case{2, 0.3, 0.4, false, 1}, Case{3, 0.2, 0.3, true, 3}, Case{4, 0.3, 0.3, false, 0},
                       Case{5, 0.1, 0.5, true, 5}, Case{7, 0.4, 0.3, true, 2}}) {
    const Packing p = varied_packing(c.cells, c.amplitude, 21, c.polydisperse, c.drop);
    NeighbourList nlist(c.skin);
    nlist.build(p);
    const std::size_t n = p.size();
    ASSERT_EQ(nlist.particles(), n);
    // The truth: every j != i within the cut-off, by the list's own distance test, in index order.
    const FastImage image(p.box.L);
    const double rc2 = nlist.cutoff() * nlist.cutoff();
    std::vector<std::vector<std::uint32_t>> rows_of(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const Vec3 d = image.separation(p.position(i), p.position(j));
        if (j != i && dot(d, d) < rc2) rows_of[i].push_back(static_cast<std::uint32_t>(j));
      }
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> id_of;  // pair ids in (i, j) order
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t j : rows_of[i])
        if (j > i) id_of.emplace(std::pair{static_cast<std::uint32_t>(i), j}, id_of.size());
    ASSERT_EQ(nlist.pairs(), id_of.size()) << "cells " << c.cells;
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = nlist.neighbours(i);
      ASSERT_EQ(std::vector<std::uint32_t>(row.begin(), row.end()), rows_of[i]) << "cells " << c.cells << " i " << i;
      const std::size_t lower = static_cast<std::size_t>(
          std::count_if(rows_of[i].begin(), rows_of[i].end(), [&](std::uint32_t j) { return j < i; }));
      EXPECT_EQ(nlist.upper_begin(i), lower);
      if (lower < rows_of[i].size()) {
        EXPECT_EQ(nlist.owned_pairs_begin(i), (id_of.at({static_cast<std::uint32_t>(i), rows_of[i][lower]})));
      }
    }
    for (const auto& [ij, id] : id_of) {
      EXPECT_EQ(nlist.pair_first()[id], ij.first);
      EXPECT_EQ(nlist.pair_second()[id], ij.second);
    }
    // The sliced view: lane k of slice s is particle s W + k; its owned pair ids, then the ids
    // of its pairs (j < i, i), in row order, padded with the zero pair.
    const std::size_t W = NeighbourList::slice_width;
    ASSERT_EQ(nlist.slices(), (n + W - 1) / W);
    EXPECT_GE(nlist.zero_pair(), nlist.pairs());
    for (std::size_t s = 0; s < nlist.slices(); ++s) {
      const auto ids = nlist.slice_ids(s);
      const std::size_t rows = nlist.slice_rows(s);
      ASSERT_EQ(ids.size(), rows * W);
      std::size_t longest = 0;
      for (std::size_t k = 0; k < W; ++k) {
        const std::size_t i = s * W + k;
        std::vector<std::size_t> owned, expected;
        for (std::size_t m = 0; i < n && m < rows_of[i].size(); ++m)
          if (const std::uint32_t j = rows_of[i][m]; j > i) owned.push_back(id_of.at({static_cast<std::uint32_t>(i), j}));
        expected = owned;
        for (std::size_t m = 0; i < n && m < rows_of[i].size(); ++m)
          if (const std::uint32_t j = rows_of[i][m]; j < i) expected.push_back(id_of.at({j, static_cast<std::uint32_t>(i)}));
        longest = std::max(longest, expected.size());
        EXPECT_EQ(nlist.slice_owned(s)[k], static_cast<double>(owned.size()));
        for (std::size_t m = 0; m < rows; ++m)
          EXPECT_EQ(ids[m * W + k], m < expected.size() ? expected[m] : nlist.zero_pair()) << "i " << i << " m " << m;
      }
      EXPECT_EQ(rows, longest);
    }
  }
}

TEST(NeighbourList, TheSameListForOneAndTwoThreads) {
  const Packing p = varied_packing(9, 0.3, 4, true, 7);
  auto rows = [&] {
    NeighbourList nlist(0.3);
    nlist.build(p);
    std::vector<std::uint32_t> all;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto row = nlist.neighbours(i);
      all.push_back(static_cast<std::uint32_t>(row.size()));
      all.insert(all.end(), row.begin(), row.end());
    }
    for (std::size_t s = 0; s < nlist.slices(); ++s)
      all.insert(all.end(), nlist.slice_ids(s).begin(), nlist.slice_ids(s).end());
    return all;
  };
  EXPECT_EQ(test::with_threads(1, rows), test::with_threads(2, rows));
}

TEST(NeighbourList, RejectsCoincidentParticles) {
  for (int cells : {2, 5}) {  // the all-pairs fallback and the cell grid
    Packing p = make_fcc({cells, 0.742});
    for (int c = 0; c < 3; ++c) p.positions[3 * 7 + c] = p.positions[3 * 3 + c];
    NeighbourList nlist(0.3);
    EXPECT_EQ(test::invalid_argument_message([&] { nlist.build(p); }), "particles 3 and 7 sit at the same position");
  }
}

TEST(NeighbourList, RejectsABoxTooSmallForTheCutoff) {
  const Packing p = make_fcc({1, 0.742});  // L = 1.41 < 2 (d + skin)
  NeighbourList nlist(0.3);
  EXPECT_THROW(nlist.build(p), std::invalid_argument);
  EXPECT_THROW(NeighbourList(-1.0), std::invalid_argument);
}

}  // namespace gp
