#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <utility>

#include "kernels/core/fast_image.hpp"
#include "kernels/neighbours/neighbour_list.hpp"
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

TEST(NeighbourList, RowsAndSlicesAreTheBruteForceList) {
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
    std::size_t entries = 0;
    for (const auto& row : rows_of) entries += row.size();
    ASSERT_EQ(nlist.pairs(), entries / 2) << "cells " << c.cells;
    for (std::size_t i = 0; i < n; ++i) {
      const auto row = nlist.neighbours(i);
      ASSERT_EQ(std::vector<std::uint32_t>(row.begin(), row.end()), rows_of[i]) << "cells " << c.cells << " i " << i;
      const std::size_t lower = static_cast<std::size_t>(
          std::count_if(rows_of[i].begin(), rows_of[i].end(), [&](std::uint32_t j) { return j < i; }));
      EXPECT_EQ(nlist.upper_begin(i), lower);
    }
    // The sliced view: lane k of slice s is particle s W + k; its neighbours j > i, then its
    // neighbours j < i, in row order, padded with the particle itself (lanes past the last
    // particle: with the last particle).
    const std::size_t W = NeighbourList::slice_width;
    ASSERT_EQ(nlist.slices(), (n + W - 1) / W);
    for (std::size_t s = 0; s < nlist.slices(); ++s) {
      const auto js = nlist.slice_neighbours(s);
      const std::size_t rows = nlist.slice_rows(s);
      ASSERT_EQ(js.size(), rows * W);
      std::size_t longest = 0;
      for (std::size_t k = 0; k < W; ++k) {
        const std::size_t i = s * W + k;
        std::vector<std::uint32_t> expected;
        for (std::size_t m = 0; i < n && m < rows_of[i].size(); ++m)
          if (rows_of[i][m] > i) expected.push_back(rows_of[i][m]);
        for (std::size_t m = 0; i < n && m < rows_of[i].size(); ++m)
          if (rows_of[i][m] < i) expected.push_back(rows_of[i][m]);
        longest = std::max(longest, expected.size());
        const std::uint32_t padding = static_cast<std::uint32_t>(std::min(i, n - 1));
        for (std::size_t m = 0; m < rows; ++m)
          EXPECT_EQ(js[m * W + k], m < expected.size() ? expected[m] : padding) << "i " << i << " m " << m;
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
      all.insert(all.end(), nlist.slice_neighbours(s).begin(), nlist.slice_neighbours(s).end());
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
