#include "kernels/stress/stress.hpp"

#include "kernels/core/fast_image.hpp"
#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contact_loop.hpp"

namespace gp {

double volume_per_particle(const Packing& p) { return p.box.volume() / static_cast<double>(p.size()); }

namespace {

template <ContactEvaluator Law>
std::vector<SymTensor> stress_of(const Packing& p, const NeighbourList& nlist, const Law& law, double volume) {
  std::vector<SymTensor> sigma(p.size());
  const double scale = 1.0 / (2.0 * volume);
  const FastImage image(p.box.L);  // list pairs are in reach: the box's bits (fast_image.hpp)
  for_each_particle(p.size(), [&](std::size_t i) {
    SymTensor s{};
    for_each_contact<Law>(p, nlist, image, i, Partners::all, [&](const Contact& c) {
      const double r = c.distance();
      add_outer(s, scale * law.force(c.dij - r) / r, c.rij);  // r^a f^b = (f/r) r^a r^b
    });
    sigma[i] = s;
  });
  return sigma;
}

template <ContactEvaluator Law>
std::vector<SymTensor> rate_of(const Packing& p, const NeighbourList& nlist, const Law& law, std::span<const double> u,
                               std::span<const double> diameter_rate, const std::vector<bool>& active, double volume) {
  std::vector<SymTensor> rate(p.size());
  const double scale = 1.0 / (2.0 * volume);
  const FastImage image(p.box.L);
  for_each_particle(p.size(), [&](std::size_t i) {
    SymTensor s{};
    if (active[i]) {
      const Vec3 ui = load3(u, i);
      for_each_contact<Law>(p, nlist, image, i, Partners::all, [&](std::uint32_t j) { return !active[j]; },
                            [&](const Contact& c) {
        const Vec3& rij = c.rij;
        const double r2 = c.r2;
        const double r = c.distance();
        const double delta = c.dij - r;
        const double f = law.force(delta);
        // T = (f/r) r r^T; dT = d(f/r) r r^T + (f/r)(dr r^T + r dr^T), with dr = u_j - u_i,
        // d|r| = n.dr, df = k_n (d d_ij - d|r|), d(f/r) = df/r - f d|r|/r^2.
        const Vec3 dr = load3(u, c.j) - ui;
        const double dlen = dot(rij, dr) / r;
        const double ddij = Law::contact_distance(diameter_rate[i], diameter_rate[c.j]);
        const double df = law.stiffness(delta) * (ddij - dlen);
        const double a = scale * (df / r - f * dlen / r2), b = scale * f / r;
        s[0] += a * rij.x * rij.x + 2 * b * dr.x * rij.x;
        s[1] += a * rij.y * rij.y + 2 * b * dr.y * rij.y;
        s[2] += a * rij.z * rij.z + 2 * b * dr.z * rij.z;
        s[3] += a * rij.x * rij.y + b * (dr.x * rij.y + rij.x * dr.y);
        s[4] += a * rij.x * rij.z + b * (dr.x * rij.z + rij.x * dr.z);
        s[5] += a * rij.y * rij.z + b * (dr.y * rij.z + rij.y * dr.z);
      });
    }
    rate[i] = s;
  });
  return rate;
}

}  // namespace

std::vector<SymTensor> per_particle_stress(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                           double volume) {
  return with_law(law, [&](const auto& l) { return stress_of(p, nlist, l, volume); });
}

std::vector<SymTensor> stress_rate(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                   std::span<const double> u, std::span<const double> diameter_rate,
                                   const std::vector<bool>& active, double volume) {
  return with_law(law, [&](const auto& l) { return rate_of(p, nlist, l, u, diameter_rate, active, volume); });
}

}  // namespace gp
