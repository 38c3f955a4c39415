#include "kernels/interaction/hessian.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <atomic>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "kernels/core/fast_image.hpp"
#include "kernels/core/lanes.hpp"
#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contact_loop.hpp"

namespace gp {

namespace {

constexpr std::size_t C = lane_count;  // rows per slice
// apply() hands whole grain blocks of slices to the tasks.
static_assert(particle_grain % C == 0, "a grain block must hold whole slices");

std::atomic<HessianStorage> process_storage{HessianStorage::automatic};  // default_hessian_storage()

}  // namespace

void set_default_hessian_storage(HessianStorage storage) { process_storage.store(storage); }
HessianStorage default_hessian_storage() { return process_storage.load(); }

std::size_t automatic_stored_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return std::size_t{1} << 28;
  return static_cast<std::size_t>(pages) / 4 * static_cast<std::size_t>(page);
}

std::string_view hessian_storage_name(HessianStorage storage) {
  switch (storage) {
    case HessianStorage::stored: return "stored";
    case HessianStorage::matrix_free: return "matrix-free";
    case HessianStorage::automatic: return "auto";
  }
  return "?";
}

HessianStorage parse_hessian_storage(std::string_view name) {
  for (HessianStorage s : {HessianStorage::stored, HessianStorage::matrix_free, HessianStorage::automatic})
    if (name == hessian_storage_name(s)) return s;
  throw std::invalid_argument("unknown Hessian storage '" + std::string(name) +
                              "' (known: stored, matrix-free, auto)");
}

HessianOperator::HessianOperator(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                 const std::vector<bool>& active, HessianStorage storage)
    : packing_(p), nlist_(nlist), law_(law), n_(p.size()), active_(active) {
  if (active.size() != n_) throw std::invalid_argument("Hessian: active mask has the wrong size");
  if (nlist.particles() != n_) throw std::invalid_argument("Hessian: the neighbour list is not the packing's");
  if (storage == HessianStorage::automatic) storage = default_hessian_storage();
  with_law(law, [&](const auto& l) { assemble(p, nlist, l, storage); });
}

template <ContactEvaluator Law>
void HessianOperator::assemble(const Packing& p, const NeighbourList& nlist, const Law& law,
                               HessianStorage storage) {
  const std::size_t n = n_;
  const std::vector<bool>& active = active_;
  const FastImage image(p.box.L);  // list pairs are in reach: the box's bits (fast_image.hpp)
  auto inactive = [&](std::uint32_t j) { return !active[j]; };
  // Row i keeps the contacts of an active i with active partners. A bond is stored as
  // m = sqrt(k_n + f/r) n and b = f/r, K_ij = m m^T - b I (Bond); its block for the diagonal.
  auto bond = [&](const Contact& c, Bond& stored, Block3& out) {
    const double r = c.distance();
    const double delta = c.dij - r;
    const double f_over_r = law.force(delta) / r;
    const Vec3 u = (1.0 / r) * c.rij;
    const double nn = law.stiffness(delta) + f_over_r;  // coefficient of n n^T
    out = {nn * u.x * u.x - f_over_r, nn * u.y * u.y - f_over_r, nn * u.z * u.z - f_over_r,
           nn * u.x * u.y,            nn * u.x * u.z,            nn * u.y * u.z};
    const Vec3 m = (std::sqrt(nn) / r) * c.rij;  // odd in r_ij: row j stores -m, the same block
    stored = {m.x, m.y, m.z, f_over_r};
  };
  const std::size_t slices = (n + C - 1) / C;
  length_.assign(slices * C, 0);  // rows past the last particle stay empty
  for_each_particle(n, [&](std::size_t i) {
    std::uint32_t count = 0;
    if (active[i]) for_each_contact<Law>(p, nlist, image, i, Partners::all, inactive, [&](const Contact&) { ++count; });
    length_[i] = count;
  });
  column_ = slice_columns(n, C, [&](std::size_t i) { return length_[i]; });
  for (std::size_t i = 0; i < n; ++i) entries_ += length_[i];
  const std::size_t stored_bytes = (sizeof(std::uint32_t) + sizeof(Bond)) * C * column_[slices];
  matrix_free_ = storage == HessianStorage::matrix_free ||
                 (storage == HessianStorage::automatic && stored_bytes > automatic_stored_bytes());
  if (matrix_free_) {  // only the diagonal blocks, summed as the stored pass below sums them
    length_ = {};
    column_ = {};
    diagonal_.assign(n, Block3{});
    for_each_particle(n, [&](std::size_t i) {
      if (!active[i]) return;
      for_each_contact<Law>(p, nlist, image, i, Partners::all, inactive, [&](const Contact& c) {
        Bond stored;
        Block3 b;
        bond(c, stored, b);
        for (std::size_t q = 0; q < 6; ++q) diagonal_[i][q] += b[q];
      });
    });
    return;
  }
  // Every slot is written below, in parallel: the contacts, then the padding (zero bond,
  // partner = the row itself; for rows past the end, the last particle).
  partner_.resize(C * column_[slices]);
  value_.resize(bond_components * C * column_[slices]);
  diagonal_.assign(n, Block3{});
  for_each_particle(slices * C, [&](std::size_t i) {
    const std::size_t s = i / C, k = i % C, width = column_[s + 1] - column_[s];
    std::uint32_t* partner = &partner_[C * column_[s] + k];
    double* value = &value_[bond_components * C * column_[s] + k];
    std::size_t e = 0;
    if (i < n && active[i])
      for_each_contact<Law>(p, nlist, image, i, Partners::all, inactive, [&](const Contact& c) {
        Bond stored;
        Block3 b;
        bond(c, stored, b);
        partner[C * e] = c.j;
        for (std::size_t q = 0; q < bond_components; ++q) value[bond_components * C * e + C * q] = stored[q];
        for (std::size_t q = 0; q < 6; ++q) diagonal_[i][q] += b[q];
        ++e;
      });
    for (; e < width; ++e) {
      partner[C * e] = static_cast<std::uint32_t>(std::min(i, n - 1));
      for (std::size_t q = 0; q < bond_components; ++q) value[bond_components * C * e + C * q] = 0.0;
    }
  });
}

void HessianOperator::slice_product(const double* u, std::size_t s, double* hu) const {
  const std::size_t first = C * s;
  // u_i of the slice's rows (rows past the end read the last particle; they are all padding).
  auto own = [&](std::size_t a) { return Lanes([&](auto k) { return u[3 * std::min(first + k, n_ - 1) + a]; }); };
  const Lanes ux = own(0), uy = own(1), uz = own(2);
  const std::uint32_t* length = &length_[first];
  const Lanes lanes_length([&](auto k) { return static_cast<double>(length[k]); });
  const std::size_t full = *std::min_element(length, length + C);  // columns without padding
  const std::size_t width = column_[s + 1] - column_[s];
  const std::uint32_t* partner = &partner_[C * column_[s]];
  const double* value = &value_[bond_components * C * column_[s]];
  Lanes ax = 0.0, ay = 0.0, az = 0.0;
  // acc += (m . v) m - b v with v = u_i - u_j, per lane, in the scalar expression's order.
  auto column = [&](std::size_t e, auto add) {
    const std::uint32_t* j = partner + C * e;
    const double* kv = value + bond_components * C * e;
    Lanes ujx, ujy, ujz;
    gather_xyz(u, j, ujx, ujy, ujz);
    const Lanes vx = ux - ujx, vy = uy - ujy, vz = uz - ujz;
    const Lanes mx(kv, stdx::element_aligned), my(kv + C, stdx::element_aligned),
        mz(kv + 2 * C, stdx::element_aligned), b(kv + 3 * C, stdx::element_aligned);
    const Lanes mv = mx * vx + my * vy + mz * vz;
    add(ax, mv * mx - b * vx);
    add(ay, mv * my - b * vy);
    add(az, mv * mz - b * vz);
  };
  std::size_t e = 0;
  for (; e < full; ++e) column(e, [](Lanes& acc, const Lanes& t) { acc += t; });
  // Columns with padding: lanes whose row has ended add nothing (not even 0 * (u_i - u_i),
  // which a non-finite u_i would turn into NaN).
  for (; e < width; ++e) {
    const auto live = Lanes(static_cast<double>(e)) < lanes_length;
    column(e, [&](Lanes& acc, const Lanes& t) { where(live, acc) += t; });
  }
  for (std::size_t k = 0; k < C; ++k) {
    hu[3 * k] = ax[k];
    hu[3 * k + 1] = ay[k];
    hu[3 * k + 2] = az[k];
  }
}

template <ContactEvaluator Law>
void HessianOperator::free_slice_product(const Law& law, const double* u, std::size_t s, double* hu) const {
  const std::size_t first = C * s;
  const double* x = packing_.positions.data();
  const double* d = packing_.diameters.data();
  const FastImage image(packing_.box.L);
  // Lane k walks row first + k of the list (empty for an inactive particle or past the end;
  // such lanes load the last particle as their own and add nothing).
  std::uint32_t self[C];
  const std::uint32_t* row[C];
  std::size_t length[C];
  double row_length[C];
  std::size_t width = 0;
  for (std::size_t k = 0; k < C; ++k) {
    const std::size_t i = std::min(first + k, n_ - 1);
    self[k] = static_cast<std::uint32_t>(i);
    const auto neighbours = nlist_.neighbours(i);
    row[k] = neighbours.data();
    length[k] = first + k < n_ && active_[i] ? neighbours.size() : 0;
    row_length[k] = static_cast<double>(length[k]);
    width = std::max(width, length[k]);
  }
  Lanes xi, yi, zi, ux, uy, uz;
  gather_xyz(x, self, xi, yi, zi);
  gather_xyz(u, self, ux, uy, uz);
  const Lanes di = gather(d, self, 1, 0);
  const Lanes lanes_length(row_length, stdx::element_aligned);
  Lanes ax = 0.0, ay = 0.0, az = 0.0;
  // Columns in blocks, as the force rows (forces.cpp): first each column's bond (m, b) and
  // whether it counts, with no dependence from column to column, so that many columns'
  // square roots and divisions run at once; then the sums in column order.
  constexpr std::size_t block = 16;
  alignas(64) double buffer[5][block][C];  // m_x, m_y, m_z, b, live (1 or 0)
  alignas(64) std::uint32_t partner[block][C];
  for (std::size_t e0 = 0; e0 < width; e0 += block) {
    const std::size_t count = std::min(block, width - e0);
    for (std::size_t m = 0; m < count; ++m) {
      const std::size_t e = e0 + m;
      std::uint32_t* j = partner[m];
      for (std::size_t k = 0; k < C; ++k) j[k] = e < length[k] ? row[k][e] : self[k];
      Lanes xj, yj, zj;
      gather_xyz(x, j, xj, yj, zj);
      const PairSetup<Lanes> pair = pair_setup<Law>(image, xi, yi, zi, di, xj, yj, zj, gather(d, j, 1, 0));
      // The contact test of touching() (contact_loop.hpp), the partner's activity, the row's end.
      const auto live = (Lanes(static_cast<double>(e)) < lanes_length) && (pair.r2 < pair.dij * pair.dij) &&
                        Lanes([&](auto k) { return active_[j[k]] ? 1.0 : 0.0; }) > Lanes(0.0);
      // The stored bond's expressions (assemble): r, delta, f / r, k_n + f / r, sqrt(.) / r.
      const Lanes r = sqrt_each(pair.r2);
      const Lanes delta = pair.dij - r;
      const Lanes f_over_r = law.force(delta) / r;
      const Lanes nn = Lanes([&](auto k) { return law.stiffness(delta[k]); }) + f_over_r;
      const Lanes scale = sqrt_each(nn) / r;
      (scale * pair.x).copy_to(buffer[0][m], stdx::vector_aligned);
      (scale * pair.y).copy_to(buffer[1][m], stdx::vector_aligned);
      (scale * pair.z).copy_to(buffer[2][m], stdx::vector_aligned);
      f_over_r.copy_to(buffer[3][m], stdx::vector_aligned);
      Lanes flag = 0.0;
      where(live, flag) = 1.0;
      flag.copy_to(buffer[4][m], stdx::vector_aligned);
    }
    // acc += (m . v) m - b v with v = u_i - u_j, in lanes whose entry is a live contact only
    // (a skipped entry adds nothing, not even +0), as slice_product.
    for (std::size_t m = 0; m < count; ++m) {
      Lanes ujx, ujy, ujz;
      gather_xyz(u, partner[m], ujx, ujy, ujz);
      const Lanes vx = ux - ujx, vy = uy - ujy, vz = uz - ujz;
      const Lanes mx(buffer[0][m], stdx::vector_aligned), my(buffer[1][m], stdx::vector_aligned),
          mz(buffer[2][m], stdx::vector_aligned), b(buffer[3][m], stdx::vector_aligned);
      const auto live = Lanes(buffer[4][m], stdx::vector_aligned) > Lanes(0.0);
      const Lanes mv = mx * vx + my * vy + mz * vz;
      where(live, ax) += mv * mx - b * vx;
      where(live, ay) += mv * my - b * vy;
      where(live, az) += mv * mz - b * vz;
    }
  }
  for (std::size_t k = 0; k < C; ++k) {
    hu[3 * k] = ax[k];
    hu[3 * k + 1] = ay[k];
    hu[3 * k + 2] = az[k];
  }
}

void HessianOperator::rows_product(const double* u, std::size_t s, double* hu) const {
  if (matrix_free_) with_law(law_, [&](const auto& l) { free_slice_product(l, u, s, hu); });
  else slice_product(u, s, hu);
}

void HessianOperator::apply(std::span<const double> u, std::span<double> out) const {
  const std::size_t slices = (n_ + C - 1) / C, per_block = particle_grain / C;
  for_each_block((slices + per_block - 1) / per_block, [&](std::size_t b) {
    for (std::size_t s = b * per_block; s < std::min(slices, (b + 1) * per_block); ++s) {
      if (C * (s + 1) <= n_) {
        rows_product(u.data(), s, out.data() + 3 * C * s);
      } else {  // the last, partial slice
        std::array<double, 3 * C> hu;
        rows_product(u.data(), s, hu.data());
        std::copy(hu.begin(), hu.begin() + static_cast<std::ptrdiff_t>(3 * (n_ - C * s)), out.begin() + 3 * C * s);
      }
    }
  });
}

double HessianOperator::apply_and_dot(std::span<const double> u, std::span<double> out) const {
  // Over reduce_particles' chunks and tree, each chunk adding u_i . (H u)_i in index order, as
  // a separate particle-wise dot product would. A slice split between two chunks is computed
  // by both (same bits), and each stores only its own rows.
  return reduce_particle_ranges(
      n_, 0.0,
      [&](std::size_t begin, std::size_t end, double& sum) {
        std::array<double, 3 * C> hu;
        for (std::size_t s = begin / C; s * C < end; ++s) {
          rows_product(u.data(), s, hu.data());
          for (std::size_t k = 0; k < C; ++k) {
            const std::size_t i = s * C + k;
            if (i < begin || i >= end) continue;
            const Vec3 hui{hu[3 * k], hu[3 * k + 1], hu[3 * k + 2]};
            store3(out, i, hui);
            sum += dot(load3(u, i), hui);
          }
        }
      },
      [](double& a, double b) { a += b; });
}

}  // namespace gp
