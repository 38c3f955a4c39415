#include "neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fast_image.hpp"
#include "parallel.hpp"

namespace gp {
namespace {

// Particles sorted into cubic cells of side >= cutoff, so all partners of a particle lie in
// its own and the 26 adjacent cells. With fewer than 3 cells a side the adjacent cells would
// repeat, so small boxes fall back to checking every particle.
class CellGrid {
 public:
  CellGrid(const Packing& p, double cutoff) : box_(p.box) {
    cells_ = static_cast<int>(std::floor(p.box.L / cutoff));
    if (cells_ < 3) return;
    const std::size_t n = p.size();
    const std::size_t total = static_cast<std::size_t>(cells_) * cells_ * cells_;
    std::vector<std::size_t> cell_of(n);
    start_.assign(total + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of[i] = cell_index(p.position(i));
      ++start_[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < total; ++c) start_[c + 1] += start_[c];
    members_.resize(n);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
    // The members' positions in cell order, so that a cell's candidates are read contiguously
    // rather than gathered from all over the packing.
    sorted_.resize(3 * n);
    for (std::size_t m = 0; m < n; ++m) store3(sorted_, m, p.position(members_[m]));
  }

  // The candidate partners of a particle: the members of its 27 cells, or every particle when
  // the grid has fewer than 3 cells a side. `count` bounds the partners.
  struct Neighbourhood {
    std::size_t cells[27];
    std::size_t count = 0;
  };
  Neighbourhood neighbourhood(const Vec3& r, std::size_t n) const {
    Neighbourhood nb;
    if (cells_ < 3) {
      nb.count = n;
      return nb;
    }
    around(r, nb.cells);
    for (std::size_t c : nb.cells) nb.count += start_[c + 1] - start_[c];
    return nb;
  }

  // Calls visit(j, r_j) for every candidate j of the neighbourhood (j may be the particle).
  template <class Visit>
  void for_candidates(const Packing& p, const Neighbourhood& nb, const Visit& visit) const {
    if (cells_ < 3) {
      for (std::size_t j = 0; j < p.size(); ++j) visit(j, p.position(j));
      return;
    }
    for (std::size_t c : nb.cells)
      for (std::size_t m = start_[c]; m < start_[c + 1]; ++m) visit(members_[m], load3(sorted_, m));
  }

 private:
  // The cell of r and its 26 periodic neighbours, wrapped without an integer division (27
  // cells x 3 axes of `%` per particle were most of the build).
  void around(const Vec3& r, std::size_t (&cells)[27]) const {
    auto wrap3 = [this](int c, std::size_t (&out)[3]) {
      for (int d = -1; d <= 1; ++d) {
        const int w = c + d;
        out[d + 1] = static_cast<std::size_t>(w < 0 ? w + cells_ : (w >= cells_ ? w - cells_ : w));
      }
    };
    std::size_t xs[3], ys[3], zs[3];
    wrap3(coord(r.x), xs);
    wrap3(coord(r.y), ys);
    wrap3(coord(r.z), zs);
    const auto side = static_cast<std::size_t>(cells_);
    std::size_t k = 0;
    for (std::size_t z : zs)
      for (std::size_t y : ys)
        for (std::size_t x : xs) cells[k++] = (z * side + y) * side + x;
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
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> members_;
  std::vector<double> sorted_;  // members' positions, 3 per member
};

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
  built_dmax_ = max_diameter(p);
  cutoff_ = built_dmax_ + skin_;
  if (p.box.L <= 2 * cutoff_)
    throw std::invalid_argument("box side L = " + std::to_string(p.box.L) +
                                " is too small for the neighbour cut-off " +
                                std::to_string(cutoff_) + " (need L > 2 (d_max + skin))");
  const CellGrid grid(p, cutoff_);
  const double rc2 = cutoff_ * cutoff_;
  const FastImage image(p.box.L);
  // Appends the partners of i (r < cut-off, j != i) to rows. Every candidate is written and
  // the count advances only for partners: no branch on the distance, which is unpredictable
  // (about a third of the candidates are partners).
  auto append_partners = [&](std::size_t i, std::vector<std::uint32_t>& rows) {
    const Vec3 ri = p.position(i);
    const auto nb = grid.neighbourhood(ri, n);
    const std::size_t begin = rows.size();
    rows.resize(begin + nb.count);
    std::uint32_t* out = rows.data() + begin;
    std::size_t k = 0;
    grid.for_candidates(p, nb, [&](std::size_t j, const Vec3& rj) {
      const Vec3 d = image(rj - ri);
      const double r2 = dot(d, d);
      // Coincident centres have no line of centres: the force direction is undefined.
      if (r2 == 0 && j != i)
        throw std::invalid_argument("particles " + std::to_string(std::min(i, j)) + " and " +
                                    std::to_string(std::max(i, j)) + " sit at the same position");
      out[k] = static_cast<std::uint32_t>(j);
      k += static_cast<std::size_t>((r2 < rc2) & (j != i));
    });
    rows.resize(begin + k);
    std::sort(rows.begin() + static_cast<std::ptrdiff_t>(begin), rows.end());
    return k;
  };

  // One sweep over the candidates: each block of particle_grain particles collects its rows
  // in a scratch vector of its own; the rows are then copied into place once the offsets are
  // known. Blocks are fixed by n alone, so the list does not depend on the threads.
  const std::size_t blocks = (n + particle_grain - 1) / particle_grain;
  block_rows_.resize(blocks);
  offsets_.assign(n + 1, 0);
  for_each_block(blocks, [&](std::size_t b) {
    std::vector<std::uint32_t>& rows = block_rows_[b];
    rows.clear();
    for (std::size_t i = b * particle_grain; i < std::min(n, (b + 1) * particle_grain); ++i)
      offsets_[i + 1] = static_cast<std::uint32_t>(append_partners(i, rows));
  });
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  indices_.resize(offsets_[n]);
  for_each_block(blocks, [&](std::size_t b) {
    const std::vector<std::uint32_t>& rows = block_rows_[b];
    std::copy(rows.begin(), rows.end(), indices_.begin() + offsets_[b * particle_grain]);
  });
  build_half_view();
  reference_ = p.positions;
  image_ = FastImage(p.box.L);
  ++builds_;
}

void NeighbourList::build_half_view() {
  const std::size_t n = particles();
  auto upper_start = [&](std::size_t i) {
    const auto row = neighbours(i);
    return static_cast<std::size_t>(
        std::upper_bound(row.begin(), row.end(), static_cast<std::uint32_t>(i)) - row.begin());
  };
  pair_offsets_.assign(n + 1, 0);
  for_each_particle(n, [&](std::size_t i) {
    pair_offsets_[i + 1] = static_cast<std::uint32_t>(neighbours(i).size() - upper_start(i));
  });
  for (std::size_t i = 0; i < n; ++i) pair_offsets_[i + 1] += pair_offsets_[i];
  if (2 * static_cast<std::size_t>(pair_offsets_[n]) != indices_.size())
    throw std::logic_error("neighbour list: rows are not symmetric");
  entry_pair_.resize(indices_.size());
  const std::size_t padded = (pair_offsets_[n] + pair_padding - 1) / pair_padding * pair_padding;
  pair_first_.resize(padded);
  pair_second_.resize(padded);
  for_each_particle(n, [&](std::size_t i) {
    const auto row = neighbours(i);
    const std::size_t upper = upper_begin(i);
    std::uint32_t* out = entry_pair_.data() + offsets_[i];
    for (std::size_t m = 0; m < upper; ++m) {  // j < i: the pair is j's, find i in j's row
      const std::size_t j = row[m];
      const auto rj = neighbours(j);
      const auto it = std::lower_bound(rj.begin(), rj.end(), static_cast<std::uint32_t>(i));
      if (it == rj.end() || *it != i) throw std::logic_error("neighbour list: rows are not symmetric");
      out[m] = static_cast<std::uint32_t>(pair_offsets_[j] + (static_cast<std::size_t>(it - rj.begin()) - upper_begin(j)));
    }
    for (std::size_t m = upper; m < row.size(); ++m) {
      const std::size_t id = pair_offsets_[i] + (m - upper);
      out[m] = static_cast<std::uint32_t>(id);
      pair_first_[id] = static_cast<std::uint32_t>(i);
      pair_second_[id] = row[m];
    }
  });
  const std::size_t pairs = pair_offsets_[n];
  for (std::size_t id = pairs; id < pair_first_.size(); ++id) {
    pair_first_[id] = pairs ? pair_first_[pairs - 1] : 0;
    pair_second_[id] = pairs ? pair_second_[pairs - 1] : 0;
  }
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
