#include "kernels/stress/stress.hpp"

#include "kernels/core/fast_image.hpp"
#include "kernels/core/parallel.hpp"

namespace gp {

double volume_per_particle(const Packing& p) { return p.box.volume() / static_cast<double>(p.size()); }

std::vector<SymTensor> per_particle_stress(const Packing& p, const NeighbourList& nlist,
                                           const HookeanContact& contact, double volume) {
  std::vector<SymTensor> sigma(p.size());
  const double scale = 1.0 / (2.0 * volume);
  const FastImage image(p.box.L);  // list pairs are in reach: the box's bits (fast_image.hpp)
  for_each_particle(p.size(), [&](std::size_t i) {
    const Vec3 ri = p.position(i);
    SymTensor s{};
    for (std::uint32_t j : nlist.neighbours(i)) {
      const Vec3 rij = image.separation(ri, p.position(j));
      const double r2 = dot(rij, rij);
      const double dij = HookeanContact::contact_distance(p.diameters[i], p.diameters[j]);
      if (r2 >= dij * dij) continue;
      const double r = std::sqrt(r2);
      add_outer(s, scale * contact.force(dij - r) / r, rij);  // r^a f^b = (f/r) r^a r^b
    }
    sigma[i] = s;
  });
  return sigma;
}

std::vector<SymTensor> stress_rate(const Packing& p, const NeighbourList& nlist,
                                   const HookeanContact& contact, std::span<const double> u,
                                   std::span<const double> diameter_rate,
                                   const std::vector<bool>& active, double volume) {
  std::vector<SymTensor> rate(p.size());
  const double scale = 1.0 / (2.0 * volume);
  const FastImage image(p.box.L);
  for_each_particle(p.size(), [&](std::size_t i) {
    SymTensor s{};
    if (active[i]) {
      const Vec3 ri = p.position(i), ui = load3(u, i);
      for (std::uint32_t j : nlist.neighbours(i)) {
        if (!active[j]) continue;
        const Vec3 rij = image.separation(ri, p.position(j));
        const double r2 = dot(rij, rij);
        const double dij = HookeanContact::contact_distance(p.diameters[i], p.diameters[j]);
        if (r2 >= dij * dij) continue;
        const double r = std::sqrt(r2);
        const double f = contact.force(dij - r);
        // T = (f/r) r r^T; dT = d(f/r) r r^T + (f/r)(dr r^T + r dr^T), with
        // dr = u_j - u_i, d|r| = n.dr, df = k (d d_ij - d|r|), d(f/r) = df/r - f d|r|/r^2.
        const Vec3 dr = load3(u, j) - ui;
        const double dlen = dot(rij, dr) / r;
        const double ddij = HookeanContact::contact_distance(diameter_rate[i], diameter_rate[j]);
        const double df = contact.normal_stiffness() * (ddij - dlen);
        const double a = scale * (df / r - f * dlen / r2), b = scale * f / r;
        s[0] += a * rij.x * rij.x + 2 * b * dr.x * rij.x;
        s[1] += a * rij.y * rij.y + 2 * b * dr.y * rij.y;
        s[2] += a * rij.z * rij.z + 2 * b * dr.z * rij.z;
        s[3] += a * rij.x * rij.y + b * (dr.x * rij.y + rij.x * dr.y);
        s[4] += a * rij.x * rij.z + b * (dr.x * rij.z + rij.x * dr.z);
        s[5] += a * rij.y * rij.z + b * (dr.y * rij.z + rij.y * dr.z);
      }
    }
    rate[i] = s;
  });
  return rate;
}

}  // namespace gp
