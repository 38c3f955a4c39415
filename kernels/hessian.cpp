#include "hessian.hpp"

#include <cmath>
#include <stdexcept>

#include "parallel.hpp"

namespace gp {

HessianOperator::HessianOperator(const Packing& p, const NeighbourList& nlist,
                                 const HookeanContact& contact, const std::vector<bool>& active)
    : active_(active) {
  const std::size_t n = p.size();
  if (active.size() != n) throw std::invalid_argument("Hessian: active mask has the wrong size");
  // Row i keeps the contacts of an active i with active partners.
  auto bond = [&](std::size_t i, std::uint32_t j, Block3* out) {
    if (!active[i] || !active[j]) return false;
    const Vec3 rij = p.box.separation(p.position(i), p.position(j));
    const double dij = HookeanContact::contact_distance(p.diameters[i], p.diameters[j]);
    const double r2 = dot(rij, rij);
    if (r2 >= dij * dij) return false;
    if (out) {
      const double r = std::sqrt(r2);
      const double f_over_r = contact.force(dij - r) / r;
      const Vec3 u = (1.0 / r) * rij;
      const double nn = contact.normal_stiffness() + f_over_r;  // coefficient of n n^T
      *out = {nn * u.x * u.x - f_over_r, nn * u.y * u.y - f_over_r, nn * u.z * u.z - f_over_r,
              nn * u.x * u.y,            nn * u.x * u.z,            nn * u.y * u.z};
    }
    return true;
  };
  offsets_.assign(n + 1, 0);
  for_each_particle(n, [&](std::size_t i) {
    std::size_t count = 0;
    for (std::uint32_t j : nlist.neighbours(i)) count += bond(i, j, nullptr);
    offsets_[i + 1] = count;
  });
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  partner_.resize(offsets_[n]);
  block_.resize(offsets_[n]);
  diagonal_.assign(n, Block3{});
  for_each_particle(n, [&](std::size_t i) {
    std::size_t e = offsets_[i];
    for (std::uint32_t j : nlist.neighbours(i)) {
      if (!bond(i, j, &block_[e])) continue;
      partner_[e] = j;
      for (int c = 0; c < 6; ++c) diagonal_[i][c] += block_[e][c];
      ++e;
    }
  });
}

Vec3 HessianOperator::row_product(std::span<const double> u, std::size_t i) const {
  const Vec3 ui = load3(u, i);
  Vec3 acc;
  for (std::size_t e = offsets_[i]; e < offsets_[i + 1]; ++e)
    acc += apply_block(block_[e], ui - load3(u, partner_[e]));
  return acc;
}

void HessianOperator::apply(std::span<const double> u, std::span<double> out) const {
  for_each_particle(offsets_.size() - 1, [&](std::size_t i) { store3(out, i, row_product(u, i)); });
}

double HessianOperator::apply_and_dot(std::span<const double> u, std::span<double> out) const {
  return reduce_particles(
      offsets_.size() - 1, 0.0,
      [&](std::size_t i, double& s) {
        const Vec3 hu = row_product(u, i);
        store3(out, i, hu);
        s += dot(load3(u, i), hu);
      },
      [](double& s, double t) { s += t; });
}

}  // namespace gp
