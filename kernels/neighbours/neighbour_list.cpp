#include "kernels/neighbours/neighbour_list.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "kernels/core/fast_image.hpp"
#include "kernels/core/parallel.hpp"

namespace gp {
namespace {

// Particles sorted into cubic cells of side >= cutoff, so all partners of a particle lie in
// its own and the 26 adjacent cells. With fewer than 3 cells a side the adjacent cells would
// repeat, so small boxes fall back to checking every particle.
//
// The members of all cells are stored in cell order (x fastest), with their positions copied
// alongside as three coordinate arrays, so that the cells x-1, x, x+1 of one (y, z) row are one
// contiguous run of candidates (two where the row wraps) that a vector loop reads directly.
class CellGrid {
 public:
  CellGrid(const Packing& p, double cutoff) : box_(p.box) {
    const std::size_t n = p.size();
    cells_ = static_cast<int>(std::floor(p.box.L / cutoff));
    members_.resize(n + slice_pad);
    if (cells_ < 3) {  // one run of every particle, in index order
      for (std::size_t i = 0; i < n; ++i) members_[i] = static_cast<std::uint32_t>(i);
    } else {
      const std::size_t total = static_cast<std::size_t>(cells_) * cells_ * cells_;
      std::vector<std::uint32_t> cell_of(n);
      for_each_particle(n, [&](std::size_t i) {
        cell_of[i] = static_cast<std::uint32_t>(cell_index(p.position(i)));
      });
      start_.assign(total + 1, 0);
      for (std::size_t i = 0; i < n; ++i) ++start_[cell_of[i] + 1];
      for (std::size_t c = 0; c < total; ++c) start_[c + 1] += start_[c];
      std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
      for (std::size_t i = 0; i < n; ++i) members_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
    }
    for (std::size_t c = 0; c < 3; ++c) sorted_[c].assign(n + slice_pad, 0.0);
    for_each_particle(n, [&](std::size_t m) {
      const std::size_t i = members_[m];
      for (std::size_t c = 0; c < 3; ++c) sorted_[c][m] = p.positions[3 * i + c];
    });
  }

  // The candidate partners of a particle (the particle itself among them): runs [begin, end)
  // of the cell-ordered arrays, and their total length.
  struct Runs {
    std::uint32_t begin[18], end[18];
    std::size_t count = 0, candidates = 0;
    void add(std::size_t b, std::size_t e) {
      begin[count] = static_cast<std::uint32_t>(b);
      end[count++] = static_cast<std::uint32_t>(e);
      candidates += e - b;
    }
  };
  Runs runs(const Vec3& r) const {
    Runs out;
    if (cells_ < 3) {
      out.add(0, members_.size() - slice_pad);
      return out;
    }
    const int x = coord(r.x);
    int ys[3], zs[3];
    wrap3(coord(r.y), ys);
    wrap3(coord(r.z), zs);
    for (int z : zs)
      for (int y : ys) {
        const std::size_t row = flat(0, y, z);
        if (x == 0) {  // cells side-1 | 0, 1
          out.add(start_[row], start_[row + 2]);
          out.add(start_[row + cells_ - 1], start_[row + cells_]);
        } else if (x == cells_ - 1) {  // cells side-2, side-1 | 0
          out.add(start_[row + x - 1], start_[row + x + 1]);
          out.add(start_[row], start_[row + 1]);
        } else {
          out.add(start_[row + x - 1], start_[row + x + 2]);
        }
      }
    return out;
  }

  // Cell-ordered arrays, readable up to slice_pad entries past the last member.
  const std::uint32_t* members() const { return members_.data(); }
  const double* sorted(std::size_t c) const { return sorted_[c].data(); }
  static constexpr std::size_t slice_pad = lane_count;

 private:
  void wrap3(int c, int (&out)[3]) const {  // c - 1, c, c + 1 wrapped, without a `%`
    for (int d = -1; d <= 1; ++d) {
      const int w = c + d;
      out[d + 1] = w < 0 ? w + cells_ : (w >= cells_ ? w - cells_ : w);
    }
  }
  int coord(double x) const {
    return std::min(cells_ - 1, static_cast<int>(box_.wrap(x) / box_.L * cells_));
  }
  std::size_t flat(int x, int y, int z) const {  // coordinates in [0, cells)
    const auto side = static_cast<std::size_t>(cells_);
    return (static_cast<std::size_t>(z) * side + static_cast<std::size_t>(y)) * side +
           static_cast<std::size_t>(x);
  }
  std::size_t cell_index(const Vec3& r) const { return flat(coord(r.x), coord(r.y), coord(r.z)); }

  PeriodicBox box_;
  int cells_ = 0;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> members_;      // cell order (index order without cells), padded
  std::vector<double> sorted_[3];           // members' x, y, z, padded
};

// Sorts the k indices of row[0, k) ascending into out (distinct values): each value's place
// is the number of smaller ones, counted in integer vectors, with no data-dependent branch
// (a comparison sort mispredicts on about every other step for rows this short). row must
// be padded with INT32_MAX up to a whole number of vectors. Long rows (the all-pairs
// fallback) go through std::sort instead.
using IndexLanes = stdx::native_simd<std::int32_t>;
constexpr std::size_t rank_sort_limit = 64;

std::size_t count_below(const std::int32_t* row, std::size_t vectors, std::int32_t x) {
  int count = 0;
  const IndexLanes xs(x);
  for (std::size_t v = 0; v < vectors; ++v)
    count += stdx::popcount(IndexLanes(row + v * IndexLanes::size(), stdx::element_aligned) < xs);
  return static_cast<std::size_t>(count);
}

// The build's vector steps, lane l of a vector of squared distances giving bit l:
//   below_bits(r2, limit): r2 < limit;  zero_bits(r2): r2 == 0;
//   append_kept(members, keep, out): writes members[0, W) whose bit is set in keep to out, in
//   lane order, and returns how many (up to W entries of out are written whatever keep is).
// With AVX2: compares and movemask, and one byte shuffle from a 16-entry table; otherwise
// lane by lane, with no branch on the bits.
#if defined(__AVX2__) && !defined(__AVX512F__)
static_assert(lane_count == 4, "AVX2: 4 doubles a vector");
inline unsigned below_bits(const Lanes& r2, double limit) {
  const __m256d below = _mm256_cmp_pd(static_cast<__m256d>(r2), _mm256_set1_pd(limit), _CMP_LT_OQ);
  return static_cast<unsigned>(_mm256_movemask_pd(below));
}
inline unsigned zero_bits(const Lanes& r2) {
  const __m256d zero = _mm256_cmp_pd(static_cast<__m256d>(r2), _mm256_setzero_pd(), _CMP_EQ_OQ);
  return static_cast<unsigned>(_mm256_movemask_pd(zero));
}
inline std::size_t append_kept(const std::uint32_t* members, unsigned keep, std::int32_t* out) {
  // table[bits]: the byte shuffle that moves the kept lanes' 4-byte indices to the front.
  static constexpr auto table = [] {
    std::array<std::array<std::uint8_t, 16>, 16> t{};
    for (unsigned bits = 0; bits < 16; ++bits) {
      unsigned k = 0;
      for (unsigned l = 0; l < 4; ++l)
        if (bits >> l & 1u) {
          for (unsigned b = 0; b < 4; ++b) t[bits][4 * k + b] = static_cast<std::uint8_t>(4 * l + b);
          ++k;
        }
      for (unsigned b = 4 * k; b < 16; ++b) t[bits][b] = 0x80;  // a zero byte
    }
    return t;
  }();
  const __m128i indices = _mm_loadu_si128(reinterpret_cast<const __m128i*>(members));
  const __m128i shuffle = _mm_loadu_si128(reinterpret_cast<const __m128i*>(table[keep].data()));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_shuffle_epi8(indices, shuffle));
  return static_cast<std::size_t>(std::popcount(keep));
}
#else
inline unsigned mask_bits(const Lanes::mask_type& mask) {
  unsigned bits = 0;
  for (std::size_t l = 0; l < lane_count; ++l) bits |= static_cast<unsigned>(mask[l]) << l;
  return bits;
}
inline unsigned below_bits(const Lanes& r2, double limit) { return mask_bits(r2 < Lanes(limit)); }
inline unsigned zero_bits(const Lanes& r2) { return mask_bits(r2 == Lanes(0.0)); }
inline std::size_t append_kept(const std::uint32_t* members, unsigned keep, std::int32_t* out) {
  std::size_t k = 0;
  for (std::size_t l = 0; l < lane_count; ++l) {
    out[k] = static_cast<std::int32_t>(members[l]);
    k += keep >> l & 1u;
  }
  return k;
}
#endif

double max_diameter(const Packing& p) {
  return p.diameters.empty() ? 0.0 : *std::max_element(p.diameters.begin(), p.diameters.end());
}

}  // namespace

NeighbourList::NeighbourList(double skin) : skin_(skin) {
  if (!(std::isfinite(skin) && skin > 0))
    throw std::invalid_argument("neighbour-list skin must be finite and positive");
}

void NeighbourList::build(const Packing& p) {
  const std::size_t n = p.size();
  for (double x : p.positions)
    if (!std::isfinite(x)) throw std::invalid_argument("neighbour list: non-finite particle position");
  if (n >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("neighbour list: too many particles for 32-bit indices");
  built_dmax_ = max_diameter(p);
  cutoff_ = built_dmax_ + skin_;
  if (p.box.L <= 2 * cutoff_)
    throw std::invalid_argument("box side L = " + std::to_string(p.box.L) +
                                " is too small for the neighbour cut-off " +
                                std::to_string(cutoff_) + " (need L > 2 (d_max + skin))");
  const CellGrid grid(p, cutoff_);
  const double rc2 = cutoff_ * cutoff_;
  const FastImage image(p.box.L);
  const std::uint32_t* members = grid.members();
  const double* sx = grid.sorted(0);
  const double* sy = grid.sorted(1);
  const double* sz = grid.sorted(2);
  constexpr std::size_t W = lane_count;
  constexpr std::size_t IW = IndexLanes::size();
  upper_begin_.assign(n, 0);
  // Appends the partners of i (r < cut-off, j != i) to rows, sorted, and returns their count;
  // records where its partners j > i begin in upper_begin_[i]. The candidates' squared
  // distances come lane_count at a time (per lane the scalar operations, so the same partners
  // to the bit), and each vector's candidates within the cut-off are appended at once
  // (append_kept), with no branch on the distance, which is unpredictable (most candidates
  // are not partners). i itself (r = 0) is among them; the sort drops it.
  auto append_partners = [&](std::size_t i, std::vector<std::uint32_t>& rows,
                             std::vector<std::int32_t>& found) {
    const Vec3 ri = p.position(i);
    const auto runs = grid.runs(ri);
    found.resize(runs.candidates + std::max(W, IW));
    const Lanes xi(ri.x), yi(ri.y), zi(ri.z);
    std::int32_t* out = found.data();
    std::size_t k = 0, zeros = 0;
    for (std::size_t r = 0; r < runs.count; ++r) {
      const std::size_t begin = runs.begin[r], end = runs.end[r];
      for (std::size_t m = begin; m < end; m += W) {
        const Lanes dx = image(Lanes(sx + m, stdx::element_aligned) - xi);
        const Lanes dy = image(Lanes(sy + m, stdx::element_aligned) - yi);
        const Lanes dz = image(Lanes(sz + m, stdx::element_aligned) - zi);
        const Lanes r2 = dx * dx + dy * dy + dz * dz;
        const unsigned in_run = end - m >= W ? (1u << W) - 1 : (1u << (end - m)) - 1;
        k += append_kept(members + m, below_bits(r2, rc2) & in_run, out + k);
        zeros += static_cast<std::size_t>(std::popcount(zero_bits(r2) & in_run));
      }
    }
    if (zeros != 1 || k == 0) {
      // Coincident centres have no line of centres: the force direction is undefined.
      for (std::size_t e = 0; e < k; ++e) {
        const auto j = static_cast<std::size_t>(out[e]);
        const Vec3 d = image.separation(ri, p.position(j));
        if (j != i && dot(d, d) == 0)
          throw std::invalid_argument("particles " + std::to_string(std::min(i, j)) + " and " +
                                      std::to_string(std::max(i, j)) + " sit at the same position");
      }
      throw std::logic_error("neighbour list: particle " + std::to_string(i) + " is not its own candidate");
    }
    // out[0, k) holds the partners and i: sorted, i at position upper_begin (the count of
    // smaller indices), and every later entry one place down.
    const std::size_t begin = rows.size();
    rows.resize(begin + k);  // one spare slot, where i lands, dropped below
    std::uint32_t* row = rows.data() + begin;
    const auto self = static_cast<std::int32_t>(i);
    if (k <= rank_sort_limit) {
      const std::size_t vectors = (k + IW - 1) / IW;
      std::fill(out + k, out + vectors * IW, std::numeric_limits<std::int32_t>::max());
      const std::size_t below = count_below(out, vectors, self);
      for (std::size_t e = 0; e < k; ++e) {
        const std::size_t rank = count_below(out, vectors, out[e]);
        const std::size_t place = out[e] == self ? k - 1 : rank - static_cast<std::size_t>(rank > below);
        row[place] = static_cast<std::uint32_t>(out[e]);
      }
      upper_begin_[i] = static_cast<std::uint32_t>(below);
    } else {
      std::copy_if(out, out + k, row, [&](std::int32_t j) { return j != self; });
      std::sort(row, row + k - 1);
      const auto* first_above = std::upper_bound(row, row + k - 1, static_cast<std::uint32_t>(i));
      upper_begin_[i] = static_cast<std::uint32_t>(first_above - row);
    }
    rows.resize(begin + k - 1);
    return k - 1;
  };

  // One sweep over the candidates: each block of particle_grain particles collects its rows
  // in a scratch vector of its own; the rows are then copied into place once the offsets are
  // known. Blocks are fixed by n alone, so the list does not depend on the threads.
  const std::size_t blocks = (n + particle_grain - 1) / particle_grain;
  block_rows_.resize(blocks);
  offsets_.assign(n + 1, 0);
  for_each_block(blocks, [&](std::size_t b) {
    std::vector<std::uint32_t>& rows = block_rows_[b];
    std::vector<std::int32_t> found;
    rows.clear();
    for (std::size_t i = b * particle_grain; i < std::min(n, (b + 1) * particle_grain); ++i)
      offsets_[i + 1] = static_cast<std::uint32_t>(append_partners(i, rows, found));
  });
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  indices_.resize(offsets_[n]);
  for_each_block(blocks, [&](std::size_t b) {
    const std::vector<std::uint32_t>& rows = block_rows_[b];
    std::copy(rows.begin(), rows.end(), indices_.begin() + offsets_[b * particle_grain]);
  });
  build_sliced_view();
  reference_ = p.positions;
  image_ = FastImage(p.box.L);
  ++builds_;
}

// From the rows and upper_begin_: the sliced view.
void NeighbourList::build_sliced_view() {
  const std::size_t n = particles();
  // Rows are symmetric when as many entries lie below the diagonal as above it (the cell
  // search finds each pair from both ends; a mismatch would be a bug in the search).
  std::size_t lower = 0;
  for (std::size_t i = 0; i < n; ++i) lower += upper_begin_[i];
  if (2 * lower != indices_.size()) throw std::logic_error("neighbour list: rows are not symmetric");

  // Slices: as many rows as the slice's longest row, then the neighbours lane by lane.
  constexpr std::size_t W = slice_width;
  auto length = [&](std::size_t i) { return offsets_[i + 1] - offsets_[i]; };
  slice_columns_ = slice_columns(n, W, length);
  const std::size_t slices = slice_columns_.size() - 1;
  slice_neighbours_.resize(W * slice_columns_[slices]);
  for_each_particle(slices, [&](std::size_t s) {
    std::uint32_t* js = slice_neighbours_.data() + W * slice_columns_[s];
    const std::size_t rows = slice_rows(s);
    for (std::size_t l = 0; l < W; ++l) {
      const std::size_t i = s * W + l;
      if (i >= n) {
        for (std::size_t m = 0; m < rows; ++m) js[m * W + l] = static_cast<std::uint32_t>(n - 1);
        continue;
      }
      const auto row = neighbours(i);
      const std::size_t below = upper_begin(i), owned = row.size() - below;
      for (std::size_t m = 0; m < owned; ++m) js[m * W + l] = row[below + m];
      for (std::size_t m = 0; m < below; ++m) js[(owned + m) * W + l] = row[m];
      for (std::size_t m = row.size(); m < rows; ++m) js[m * W + l] = static_cast<std::uint32_t>(i);
    }
  });
}

double NeighbourList::max_displacement_squared(const Packing& p) const {
  return reduce_particles(
      p.size(), 0.0,
      [&](std::size_t i, double& m) { m = std::max(m, displacement_squared(i, p.position(i))); },
      [](double& a, double b) { a = std::max(a, b); });
}

bool NeighbourList::update(const Packing& p) {
  const bool same_shape = reference_.size() == p.positions.size() && p.box.L == image_.L;
  return update(p, same_shape ? max_displacement_squared(p) : 0.0);
}

bool NeighbourList::update(const Packing& p, double max_displacement_squared) {
  const bool stale = reference_.size() != p.positions.size() || p.box.L != image_.L ||
                     max_diameter(p) != built_dmax_ ||
                     !(max_displacement_squared <= 0.25 * skin_ * skin_);
  if (stale) build(p);
  return stale;
}

}  // namespace gp
