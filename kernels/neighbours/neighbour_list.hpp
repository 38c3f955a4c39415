#pragma once
// Verlet neighbour list built from a cell list, with a skin.
//
// Full list: every pair appears in both particles' rows, so a kernel can write particle i's
// results from row i alone (no atomics, no write conflicts, thread-count independent).
// Rows are sorted by neighbour index.
//
// Each row is split at upper_begin(i): the entries j < i, then the entries j > i (particle i's
// owned pairs, for kernels that visit each pair once).
// The list covers all pairs with r < d_max + skin at build time; it stays valid while no
// particle moved more than skin/2 (then no pair can have closed the gap from beyond the
// cut-off to contact), and while the largest diameter is unchanged.
//
// Sliced view of the same entries, for a vector kernel that sums each particle's pairs in
// lanes: slice s holds the slice_width consecutive particles s W .. s W + W - 1 (W =
// slice_width, the SIMD lane count), and slice_neighbours(s) their neighbours column-major,
// slice_rows(s) rows of W, lane k = particle s W + k: down lane k, first the particle's
// owned neighbours (j > i), then its others (j < i), each in row order, then padding with the
// particle itself (r_ij = 0, which a force kernel must make contribute +0). Lanes of particles
// >= N are all padding, with particle N - 1, the particle such a lane's kernel loads as its own.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "kernels/core/fast_image.hpp"
#include "kernels/core/lanes.hpp"
#include "kernels/core/packing.hpp"
#include "kernels/core/sliced_layout.hpp"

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
  // The largest displacement_squared over the particles (a pass over them).
  double max_displacement_squared(const Packing& p) const;

  std::span<const std::uint32_t> neighbours(std::size_t i) const {
    return {indices_.data() + offsets_[i], indices_.data() + offsets_[i + 1]};
  }
  std::size_t particles() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::size_t pair_entries() const { return indices_.size(); }  // 2 x number of pairs
  std::size_t pairs() const { return indices_.size() / 2; }

  // Position within row i of its first entry with j > i (= row length if none).
  std::size_t upper_begin(std::size_t i) const { return upper_begin_[i]; }

  // Sliced view (see above).
  static constexpr std::size_t slice_width = lane_count;
  std::size_t slices() const { return slice_columns_.size() - 1; }
  std::size_t slice_rows(std::size_t s) const { return slice_columns_[s + 1] - slice_columns_[s]; }
  // slice_rows(s) x slice_width neighbour indices.
  std::span<const std::uint32_t> slice_neighbours(std::size_t s) const {
    return {slice_neighbours_.data() + slice_width * slice_columns_[s],
            slice_neighbours_.data() + slice_width * slice_columns_[s + 1]};
  }

  double skin() const { return skin_; }
  double cutoff() const { return cutoff_; }
  std::size_t builds() const { return builds_; }

 private:
  void build_sliced_view();

  double skin_;
  double cutoff_ = 0;
  double built_dmax_ = 0;
  std::size_t builds_ = 0;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> indices_;
  std::vector<std::uint32_t> upper_begin_;  // N: see upper_begin
  std::vector<std::size_t> slice_columns_{0};  // slices + 1 (sliced_layout.hpp)
  std::vector<std::uint32_t> slice_neighbours_;
  std::vector<double> reference_;  // positions at the last build
  std::vector<std::vector<std::uint32_t>> block_rows_;  // build scratch, kept for its capacity
  FastImage image_{1.0};           // the box at the last build
};

}  // namespace gp
