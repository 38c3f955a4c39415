#include "kernels/stress/plane_sum_rule.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "kernels/core/fast_image.hpp"
#include "kernels/core/format.hpp"
#include "kernels/interaction/contact_loop.hpp"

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

// Which side of the plane at X a coordinate lies on: above (true) when its periodic offset from
// X is in [0, L/2). The one rule of crossing().
bool above(double x, double X, const PeriodicBox& box) { return box.minimum_image(x - X) >= 0; }

// +1 when the bond from coordinate xi to xj crosses the plane at X upwards (i below, j above),
// -1 downwards, 0 when it does not. Each particle's side comes from its own coordinate alone
// (above: periodic offset from X in [0, L/2)), never from x_i + r_ij: a site exactly on the
// plane moved by 1e-16 d lies below the rounding of x_i + r_ij near L, and deciding its side
// once per particle keeps the two particle sets a partition, whose mutual force is the same
// for every plane at equilibrium. Endpoints on opposite sides far from X (near X + L/2) meet
// at the opposite plane: bonds are shorter than L/4, so only |offset| < L/4 counts.
int crossing(double xi, double xj, double X, const PeriodicBox& box) {
  const bool ai = above(xi, X, box), aj = above(xj, X, box);
  if (ai == aj || !(std::abs(box.minimum_image(xi - X)) < box.L / 4)) return 0;
  return aj ? 1 : -1;
}

// Calls bond(i, c) for every contact of p (each pair once, i < c.j) through the one pair loop.
template <ContactEvaluator Law, class Bond>
void for_each_bond(const Packing& p, const NeighbourList& nlist, Bond&& bond) {
  const FastImage image(p.box.L);
  for (std::size_t i = 0; i < p.size(); ++i)
    for_each_contact<Law>(p, nlist, image, i, Partners::owned, [&](const Contact& c) { bond(i, c); });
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

PlaneForces plane_forces(const Packing& p, const NeighbourList& nlist, const ContactLaw& law, const Vec3& source,
                         std::span<const double> offsets) {
  const auto X = plane_positions(p.box, source, offsets);
  PlaneForces out = zeros(offsets.size());
  with_law(law, [&](const auto& l) {
    using Law = std::decay_t<decltype(l)>;
    for_each_bond<Law>(p, nlist, [&](std::size_t i, const Contact& c) {
      add_crossings(out, X, p.position(i), p.position(c.j), (l.force(c.overlap()) / c.distance()) * c.rij, p.box);
    });
  });
  return out;
}

PlaneForces plane_force_change(const Packing& before, const NeighbourList& before_nlist, const Packing& after,
                               const NeighbourList& after_nlist, const ContactLaw& law, const Vec3& source,
                               std::span<const double> offsets) {
  PlaneForces t = plane_forces(after, after_nlist, law, source, offsets);
  const PlaneForces t0 = plane_forces(before, before_nlist, law, source, offsets);
  for (std::size_t e = 0; e < 3; ++e)
    for (std::size_t k = 0; k < offsets.size(); ++k) t.through[e][k] -= t0.through[e][k];
  return t;
}

PlaneForces plane_force_rates(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                              std::span<const double> u, std::span<const double> diameter_rate,
                              const std::vector<bool>& active, const Vec3& source, std::span<const double> offsets) {
  const auto X = plane_positions(p.box, source, offsets);
  PlaneForces out = zeros(offsets.size());
  with_law(law, [&](const auto& l) {
    using Law = std::decay_t<decltype(l)>;
    for_each_bond<Law>(p, nlist, [&](std::size_t i, const Contact& c) {
      const std::size_t j = c.j;
      if (!active[i] || !active[j]) return;
      // t = (f/r) r; dt = d(f/r) r + (f/r) dr with dr = u_j - u_i, d|r| = n.dr,
      // df = k_n (d d_ij - d|r|), d(f/r) = df / r - f d|r| / r^2 (as stress_rate).
      const double r = c.distance(), delta = c.dij - r;
      const Vec3 dr = load3(u, j) - load3(u, i);
      const double f = l.force(delta);
      const double dlen = dot(c.rij, dr) / r;
      const double ddij = Law::contact_distance(diameter_rate[i], diameter_rate[j]);
      const double df = l.stiffness(delta) * (ddij - dlen);
      add_crossings(out, X, p.position(i), p.position(j), (df / r - f * dlen / (r * r)) * c.rij + (f / r) * dr, p.box);
    });
  });
  return out;
}

PlaneForces plane_load_offsets(const Packing& p, std::span<const double> load, const Vec3& source,
                               std::span<const double> offsets) {
  PlaneForces out = zeros(offsets.size());
  if (load.empty()) return out;
  for (std::size_t k = 1; k < offsets.size(); ++k)
    if (!(offsets[k] > offsets[k - 1] && offsets[k] - offsets[k - 1] < p.box.L / 2))
      throw std::invalid_argument("sum rule: plane offsets must ascend in steps below L/2");
  if (load.size() != p.positions.size())
    throw std::invalid_argument("sum rule: the load has " + std::to_string(load.size()) + " components for " +
                                std::to_string(p.size()) + " particles");
  const auto X = plane_positions(p.box, source, offsets);
  const double L = p.box.L;
  for (std::size_t e = 0; e < 3; ++e) {
    const std::vector<double>& Xe = X[e];
    // Phi(X_k): the load between the first plane and plane k, summed slab by slab between
    // neighbouring planes (each narrower than L/2, so "above X_m and below X_m+1" is the slab).
    // <Phi> = sum_i F_i (1 - q_i / L), q_i the offset above the first plane in [0, L).
    std::vector<double> phi(Xe.size(), 0.0);
    double mean = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double F = load[3 * i + e];
      if (F == 0) continue;
      const double x = p.positions[3 * i + e];
      for (std::size_t k = 1; k < Xe.size(); ++k)
        for (std::size_t m = 0; m < k; ++m)
          if (above(x, Xe[m], p.box) && !above(x, Xe[m + 1], p.box)) phi[k] += F;
      double q = x - Xe.front();
      q -= L * std::floor(q / L);
      mean += F * (1 - q / L);
    }
    for (std::size_t k = 0; k < Xe.size(); ++k) out.through[e][k] = phi[k] - mean;
  }
  return out;
}

PlaneSumRule plane_sum_rule(const PlaneForces& delta, const std::vector<SymTensor>& stress_change, double L,
                            double force, const PlaneForces& load_offsets) {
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
    const std::vector<double>& offset = load_offsets.through[e];
    if (!offset.empty() && offset.size() != t.size()) throw std::invalid_argument("sum rule: load offsets for other planes");
    double sum = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      sum += t[k];
      const double expected = offset.empty() ? out.delta_W_over_L[e] : out.delta_W_over_L[e] + offset[k];
      out.max_relative_residual = std::max(out.max_relative_residual, std::abs(t[k] - expected) / force);
    }
    out.delta_T[e] = sum / static_cast<double>(t.size());
  }
  return out;
}

}  // namespace gp
