#pragma once
// Verlet neighbour list built from a cell list, with a skin.
//
// Full list: every pair appears in both particles' rows, so a kernel can write particle i's
// results from row i alone (no atomics, no write conflicts, thread-count independent).
// Rows are sorted by neighbour index.
//
// Half-list view of the same pairs, for kernels that evaluate each pair once: pair ids
// 0 .. pairs()-1 number the pairs (i, j), i < j, in the order of i and then j, so particle i
// owns the contiguous ids owned_pairs_begin(i) .. owned_pairs_begin(i + 1) - 1, and these are
// the entries of row i with j > i (the tail of the sorted row, from upper_begin(i)).
// The list covers all pairs with r < d_max + skin at build time; it stays valid while no
// particle moved more than skin/2 (then no pair can have closed the gap from beyond the
// cut-off to contact), and while the largest diameter is unchanged.
//
// Sliced view of the same entries, for a vector kernel that sums each particle's pairs in
// lanes: slice s holds the slice_width consecutive particles s W .. s W + W - 1 (W =
// slice_width, the SIMD lane count), and slice_ids(s) its entries' pair ids column-major,
// slice_rows(s) rows of W ids, lane k = particle s W + k: down lane k, first the particle's
// owned pairs (i, j > i), then its pairs (j < i, i), each in row order (the row's upper
// entries, then its lower ones), then padding with zero_pair(), a slot just past the padded
// pair ids that a kernel keeps at +0. slice_owned(s)[k] is the number of owned pairs of lane
// k (as a double, to compare with a row number in a vector). Lanes of particles >= N are
// all padding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fast_image.hpp"
#include "lanes.hpp"
#include "packing.hpp"

namespace gp {

class NeighbourList {
 public:
  // skin in d, > 0.
  explicit NeighbourList(double skin = 0.3);

  // Rebuilds from scratch. Throws std::invalid_argument if the box is too small for the
  // cut-off (L <= 2 (d_max + skin): the minimum image would be ambiguous), a position is not
  // finite, or two particles coincide exactly (no line of centres, no force direction).
  void build(const Packing& p);
  // Rebuilds only if some particle moved more than skin/2 since the last build, the particle
  // count changed or the largest diameter changed. Returns whether it rebuilt.
  bool update(const Packing& p);
  // For callers that move the particles in a pass of their own (the minimiser's update): the
  // squared distance from particle i's position at the last build to r (minimum image), and
  // update() given the largest such value, which skips update()'s pass over the particles.
  double displacement_squared(std::size_t i, const Vec3& r) const {
    const Vec3 d = image_(r - load3(reference_, i));
    return dot(d, d);
  }
  bool update(const Packing& p, double max_displacement_squared);

  std::span<const std::uint32_t> neighbours(std::size_t i) const {
    return {indices_.data() + offsets_[i], indices_.data() + offsets_[i + 1]};
  }
  std::size_t particles() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::size_t pair_entries() const { return indices_.size(); }  // 2 x number of pairs
  std::size_t pairs() const { return indices_.size() / 2; }

  // Half-list view (see above).
  std::size_t owned_pairs_begin(std::size_t i) const { return pair_offsets_[i]; }
  // The two particles (i < j) of every pair id, for kernels that run over pairs rather than
  // particles. Both spans are padded to a multiple of pair_padding with copies of the last
  // pair (empty if there are none), so a vector kernel needs no remainder loop; entries
  // from pairs() on are padding.
  static constexpr std::size_t pair_padding = 8;
  std::span<const std::uint32_t> pair_first() const { return pair_first_; }
  std::span<const std::uint32_t> pair_second() const { return pair_second_; }
  // Position within row i of its first entry with j > i (= row length if none).
  std::size_t upper_begin(std::size_t i) const {
    return (offsets_[i + 1] - offsets_[i]) - (pair_offsets_[i + 1] - pair_offsets_[i]);
  }

  // Sliced view (see above).
  static constexpr std::size_t slice_width = lane_count;
  std::size_t slices() const { return slice_rows_.size(); }
  std::size_t slice_rows(std::size_t s) const { return slice_rows_[s]; }
  // slice_rows(s) x slice_width ids.
  std::span<const std::uint32_t> slice_ids(std::size_t s) const {
    return {slice_ids_.data() + slice_begin_[s], slice_ids_.data() + slice_begin_[s + 1]};
  }
  std::span<const double> slice_owned(std::size_t s) const {
    return {slice_owned_.data() + s * slice_width, slice_width};
  }
  std::size_t zero_pair() const { return pair_first_.size(); }

  double skin() const { return skin_; }
  double cutoff() const { return cutoff_; }
  std::size_t builds() const { return builds_; }

 private:
  double max_displacement_squared(const Packing& p) const;
  void build_half_view();

  double skin_;
  double cutoff_ = 0;
  double built_dmax_ = 0;
  std::size_t builds_ = 0;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> indices_;
  std::vector<std::uint32_t> pair_offsets_;  // N + 1: first pair id owned by each particle
  std::vector<std::uint32_t> slice_rows_;  // per slice: its longest row
  std::vector<std::size_t> slice_begin_;   // slices + 1: offsets into slice_ids_
  std::vector<std::uint32_t> slice_ids_;
  std::vector<double> slice_owned_;        // per slice lane: its owned pairs
  std::vector<std::uint32_t> pair_first_, pair_second_;  // per pair id (padded): i < j
  std::vector<double> reference_;  // positions at the last build
  std::vector<std::vector<std::uint32_t>> block_rows_;  // build scratch, kept for its capacity
  FastImage image_{1.0};           // the box at the last build
};

}  // namespace gp
