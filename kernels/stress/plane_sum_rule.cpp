#include "kernels/stress/plane_sum_rule.hpp"

#include <cmath>
#include <stdexcept>

#include "kernels/core/fast_image.hpp"
#include "kernels/core/format.hpp"

namespace gp {
namespace {

// The plane coordinates X = source_e + offset in [0, L), per axis.
std::array<std::vector<double>, 3> plane_positions(const PeriodicBox& box, const Vec3& source,
                                                   std::span<const double> offsets) {
  std::array<std::vector<double>, 3> X;
  for (int e = 0; e < 3; ++e)
    for (double o : offsets) X[static_cast<std::size_t>(e)].push_back(box.wrap(source[static_cast<std::size_t>(e)] + o));
  return X;
}

// +1 when the bond from coordinate xi to xj crosses the plane at X upwards (i below, j above),
// -1 downwards, 0 when it does not. Each particle's side comes from its own coordinate alone
// (above: periodic offset from X in [0, L/2)), never from x_i + r_ij: a site exactly on the
// plane moved by 1e-16 d lies below the rounding of x_i + r_ij near L, and deciding its side
// once per particle keeps the two particle sets a partition, whose mutual force is the same
// for every plane at equilibrium. Endpoints on opposite sides far from X (near X + L/2) meet
// at the opposite plane: bonds are shorter than L/4, so only |offset| < L/4 counts.
int crossing(double xi, double xj, double X, const PeriodicBox& box) {
  const double di = box.minimum_image(xi - X), dj = box.minimum_image(xj - X);
  if ((di >= 0) == (dj >= 0) || !(std::abs(di) < box.L / 4)) return 0;
  return dj >= 0 ? 1 : -1;
}

// Calls bond(i, j, rij, r, dij) for every pair i < j of the list in contact (r < d_ij).
template <class Bond>
void for_each_bond(const Packing& p, const NeighbourList& nlist, Bond&& bond) {
  const FastImage image(p.box.L);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 ri = p.position(i);
    for (std::uint32_t j : nlist.neighbours(i)) {
      if (j <= i) continue;
      const Vec3 rij = image.separation(ri, p.position(j));
      const double r2 = dot(rij, rij);
      const double dij = HookeanContact::contact_distance(p.diameters[i], p.diameters[j]);
      if (r2 >= dij * dij) continue;
      bond(i, j, rij, std::sqrt(r2), dij);
    }
  }
}

// Adds the force t (the bond's f r_ij / r on j, or its rate) to every plane the bond crosses,
// signed so that compression pushing across the plane counts positive.
void add_crossings(PlaneForces& out, const std::array<std::vector<double>, 3>& X, const Vec3& ri, const Vec3& rj,
                   const Vec3& t, const PeriodicBox& box) {
  for (std::size_t e = 0; e < 3; ++e)
    for (std::size_t k = 0; k < X[e].size(); ++k)
      if (const int c = crossing(ri[e], rj[e], X[e][k], box)) out.through[e][k] += c * t[e];
}

PlaneForces zeros(std::size_t planes) {
  PlaneForces out;
  for (auto& v : out.through) v.assign(planes, 0.0);
  return out;
}

}  // namespace

std::vector<double> sum_rule_offsets(double L) { return {L / 4, L / 2, 3 * L / 4}; }

PlaneForces plane_forces(const Packing& p, const NeighbourList& nlist, const HookeanContact& contact,
                         const Vec3& source, std::span<const double> offsets) {
  const auto X = plane_positions(p.box, source, offsets);
  PlaneForces out = zeros(offsets.size());
  for_each_bond(p, nlist, [&](std::size_t i, std::size_t j, const Vec3& rij, double r, double dij) {
    add_crossings(out, X, p.position(i), p.position(j), (contact.force(dij - r) / r) * rij, p.box);
  });
  return out;
}

PlaneForces plane_force_change(const Packing& before, const NeighbourList& before_nlist, const Packing& after,
                               const NeighbourList& after_nlist, const HookeanContact& contact, const Vec3& source,
                               std::span<const double> offsets) {
  PlaneForces t = plane_forces(after, after_nlist, contact, source, offsets);
  const PlaneForces t0 = plane_forces(before, before_nlist, contact, source, offsets);
  for (std::size_t e = 0; e < 3; ++e)
    for (std::size_t k = 0; k < offsets.size(); ++k) t.through[e][k] -= t0.through[e][k];
  return t;
}

PlaneForces plane_force_rates(const Packing& p, const NeighbourList& nlist, const HookeanContact& contact,
                              std::span<const double> u, std::span<const double> diameter_rate,
                              const std::vector<bool>& active, const Vec3& source, std::span<const double> offsets) {
  const auto X = plane_positions(p.box, source, offsets);
  PlaneForces out = zeros(offsets.size());
  for_each_bond(p, nlist, [&](std::size_t i, std::size_t j, const Vec3& rij, double r, double dij) {
    if (!active[i] || !active[j]) return;
    // t = (f/r) r; dt = d(f/r) r + (f/r) dr with dr = u_j - u_i, d|r| = n.dr,
    // df = k (d d_ij - d|r|), d(f/r) = df / r - f d|r| / r^2 (as stress_rate).
    const Vec3 dr = load3(u, j) - load3(u, i);
    const double f = contact.force(dij - r);
    const double dlen = dot(rij, dr) / r;
    const double ddij = HookeanContact::contact_distance(diameter_rate[i], diameter_rate[j]);
    const double df = contact.normal_stiffness() * (ddij - dlen);
    add_crossings(out, X, p.position(i), p.position(j), (df / r - f * dlen / (r * r)) * rij + (f / r) * dr, p.box);
  });
  return out;
}

PlaneSumRule plane_sum_rule(const PlaneForces& delta, const std::vector<SymTensor>& stress_change, double L,
                            double force) {
  if (stress_change.empty()) throw std::invalid_argument("sum rule: no per-particle stress");
  if (!(force > 0)) throw std::invalid_argument("sum rule: source force " + format_number(force) + " must be positive");
  PlaneSumRule out;
  for (std::size_t e = 0; e < 3; ++e) {
    double mean_sigma = 0;
    for (const SymTensor& s : stress_change) mean_sigma += s[e];
    mean_sigma /= static_cast<double>(stress_change.size());
    out.delta_W_over_L[e] = mean_sigma * L * L;  // Delta W_ee / L = L^2 Delta W_ee / L^3
    const std::vector<double>& t = delta.through[e];
    if (t.empty()) throw std::invalid_argument("sum rule: no plane");
    double sum = 0;
    for (double v : t) {
      sum += v;
      out.max_relative_residual = std::max(out.max_relative_residual, std::abs(v - out.delta_W_over_L[e]) / force);
    }
    out.delta_T[e] = sum / static_cast<double>(t.size());
  }
  return out;
}

}  // namespace gp
