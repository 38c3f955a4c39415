#include "kernels/response/perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contact_loop.hpp"

namespace gp {

namespace {

// Pairs in contact in `a` (found through a's neighbour list) that are not in contact in `b`,
// the same particles in another state.
template <ContactEvaluator Law>
std::size_t contacts_lost(const Packing& a, const NeighbourList& a_nlist, const Packing& b) {
  const FastImage image_a(a.box.L), image_b(b.box.L);
  return reduce_particles(
      a.size(), std::size_t{0},
      [&](std::size_t i, std::size_t& lost) {
        Contact after;
        for_each_contact<Law>(a, a_nlist, image_a, i, Partners::owned,
                              [&](const Contact& c) { lost += !touching<Law>(b, image_b, i, c.j, after); });
      },
      [](std::size_t& x, std::size_t y) { x += y; });
}

}  // namespace

ContactChanges contact_changes(const Packing& before, const NeighbourList& before_nlist, const Packing& after,
                               const NeighbourList& after_nlist, const ContactLaw& law) {
  return with_law(law, [&](const auto& l) {
    using Law = std::decay_t<decltype(l)>;
    return ContactChanges{contacts_lost<Law>(before, before_nlist, after), contacts_lost<Law>(after, after_nlist, before)};
  });
}

namespace {

// linear_contact_changes for one law. Every pair of the list counts, near misses included, so
// the loop is over the rows with the one pair set-up (contact_loop.hpp), not over contacts.
template <ContactEvaluator Law>
ContactChanges linear_contact_changes_for(const Packing& p, const NeighbourList& nlist, std::span<const double> u,
                                          std::span<const double> diameter_rate, const std::vector<bool>& active,
                                          double delta_d) {
  ContactChanges out;
  const FastImage image(p.box.L);
  const double* x = p.positions.data();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j : nlist.neighbours(i)) {
      if (j <= i || !active[i] || !active[j]) continue;
      const PairSetup<double> s = pair_setup<Law>(image, x[3 * i], x[3 * i + 1], x[3 * i + 2], p.diameters[i],
                                                  x[3 * j], x[3 * j + 1], x[3 * j + 2], p.diameters[j]);
      const Vec3 rij{s.x, s.y, s.z};
      const double r = std::sqrt(s.r2);
      const double overlap = s.dij - r;
      // d(overlap) = d d_ij - n . (u_j - u_i), per unit amplitude.
      const double rate =
          Law::contact_distance(diameter_rate[i], diameter_rate[j]) - dot(rij, load3(u, j) - load3(u, i)) / r;
      const double after = overlap + delta_d * rate;
      out.broken += overlap > 0 && !(after > 0);
      out.made += !(overlap > 0) && after > 0;
    }
  return out;
}

}  // namespace

ContactChanges linear_contact_changes(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                      std::span<const double> u, std::span<const double> diameter_rate,
                                      const std::vector<bool>& active, double delta_d) {
  return with_law(law, [&](const auto& l) {
    using Law = std::decay_t<decltype(l)>;
    return linear_contact_changes_for<Law>(p, nlist, u, diameter_rate, active, delta_d);
  });
}

NonlinearResponse nonlinear_response(const Packing& relaxed, const ResponseState& state, const Source& source,
                                     double amplitude, const ContactLaw& law, const FireParams& fire) {
  if (!(amplitude > 0 && std::isfinite(amplitude))) throw std::invalid_argument("source amplitude must be positive");
  NonlinearResponse out;
  out.final = relaxed;
  for (std::size_t i = 0; i < relaxed.size(); ++i) out.final.diameters[i] += amplitude * source.diameter_rate[i];
  std::vector<double> external;
  if (source.has_load()) {
    external.resize(source.load.size());
    for (std::size_t c = 0; c < external.size(); ++c) external[c] = amplitude * source.load[c];
  }
  out.relax = minimise_fire(out.final, law, fire, external);
  const double volume = volume_per_particle(relaxed);
  NeighbourList after(contact_list_skin);  // contacts only, as the state's
  after.build(out.final);
  const auto s0 = per_particle_stress(relaxed, state.nlist, law, volume);
  const auto s1 = per_particle_stress(out.final, after, law, volume);
  out.stress_change.resize(relaxed.size());
  out.displacement.resize(3 * relaxed.size());
  for (std::size_t i = 0; i < relaxed.size(); ++i) {
    for (int c = 0; c < 6; ++c) out.stress_change[i][c] = s1[i][c] - s0[i][c];
    const Vec3 d = relaxed.box.separation(relaxed.position(i), out.final.position(i));
    store3(out.displacement, i, d);
    out.max_displacement = std::max(out.max_displacement, norm(d));
  }
  out.changes = contact_changes(relaxed, state.nlist, out.final, after, law);
  return out;
}

NonlinearResponse nonlinear_response(const Packing& relaxed, const Source& source, double amplitude,
                                     const ContactLaw& law, const FireParams& fire) {
  return nonlinear_response(relaxed, response_state(relaxed, law), source, amplitude, law, fire);
}

}  // namespace gp
