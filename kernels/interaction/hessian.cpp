#include "kernels/interaction/hessian.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "kernels/core/fast_image.hpp"
#include "kernels/core/lanes.hpp"
#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contact_loop.hpp"

namespace gp {

namespace {

constexpr std::size_t C = lane_count;  // rows per slice
// apply() hands whole grain blocks of slices to the tasks.
static_assert(particle_grain % C == 0, "a grain block must hold whole slices");

}  // namespace

HessianOperator::HessianOperator(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                 const std::vector<bool>& active)
    : n_(p.size()), active_(active) {
  if (active.size() != n_) throw std::invalid_argument("Hessian: active mask has the wrong size");
  with_law(law, [&](const auto& l) { assemble(p, nlist, l); });
}

template <ContactEvaluator Law>
void HessianOperator::assemble(const Packing& p, const NeighbourList& nlist, const Law& law) {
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

void HessianOperator::apply(std::span<const double> u, std::span<double> out) const {
  const std::size_t slices = column_.size() - 1, per_block = particle_grain / C;
  for_each_block((slices + per_block - 1) / per_block, [&](std::size_t b) {
    for (std::size_t s = b * per_block; s < std::min(slices, (b + 1) * per_block); ++s) {
      if (C * (s + 1) <= n_) {
        slice_product(u.data(), s, out.data() + 3 * C * s);
      } else {  // the last, partial slice
        std::array<double, 3 * C> hu;
        slice_product(u.data(), s, hu.data());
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
          slice_product(u.data(), s, hu.data());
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
