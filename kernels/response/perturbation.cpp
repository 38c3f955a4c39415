#include "kernels/response/perturbation.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contact_loop.hpp"

namespace gp {

std::size_t central_particle(const Packing& p, const std::vector<bool>& excluded) {
  if (p.size() == 0) throw std::invalid_argument("central_particle: empty packing");
  const Vec3 centre{p.box.L / 2, p.box.L / 2, p.box.L / 2};
  std::size_t best = 0;
  double best_d2 = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!excluded.empty() && excluded[i]) continue;
    const Vec3 d = p.box.separation(centre, p.position(i));
    const double d2 = dot(d, d);
    if (d2 < best_d2) {  // strict: the lowest index wins a tie
      best = i;
      best_d2 = d2;
    }
  }
  if (best_d2 == INFINITY) throw std::invalid_argument("central_particle: every particle is excluded (all rattlers)");
  return best;
}

std::vector<std::size_t> source_particles(const Packing& p, double radius, const std::vector<bool>& excluded) {
  if (!(radius >= 0)) throw std::invalid_argument("source radius must be >= 0");
  if (radius >= p.box.L / 2) throw std::invalid_argument("source radius must be below L/2");
  const std::size_t c = central_particle(p, excluded);
  if (radius == 0) return {c};
  std::vector<std::size_t> out;
  const Vec3 rc = p.position(c);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (i == c || ((excluded.empty() || !excluded[i]) && norm(p.box.separation(rc, p.position(i))) < radius))
      out.push_back(i);
  return out;
}

std::vector<double> inflation_rate(std::size_t n, const std::vector<std::size_t>& sources) {
  std::vector<double> rate(n, 0.0);
  for (std::size_t s : sources) rate.at(s) = 1.0;
  return rate;
}

namespace {

template <ContactEvaluator Law>
std::vector<double> source_force_of(const Packing& p, const NeighbourList& nlist, const Law& law,
                                    std::span<const double> rate, const std::vector<bool>& active) {
  std::vector<double> g(3 * p.size(), 0.0);
  const FastImage image(p.box.L);
  for_each_particle(p.size(), [&](std::size_t i) {
    if (!active[i]) return;
    Vec3 gi;
    auto unchanged = [&](std::uint32_t j) { return Law::contact_distance(rate[i], rate[j]) == 0 || !active[j]; };
    for_each_contact<Law>(p, nlist, image, i, Partners::all, unchanged, [&](const Contact& c) {
      const double growth = Law::contact_distance(rate[i], rate[c.j]);
      gi -= (law.stiffness(c.overlap()) * growth / c.distance()) * c.rij;  // pushes i away from j
    });
    store3(g, i, gi);
  });
  return g;
}

}  // namespace

std::vector<double> source_force(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                 std::span<const double> rate, const std::vector<bool>& active) {
  return with_law(law, [&](const auto& l) { return source_force_of(p, nlist, l, rate, active); });
}

double inflation_force_scale(const Packing& p, const NeighbourList& nlist, const ContactLaw& law, std::size_t source) {
  return with_law(law, [&](const auto& l) {
    using Law = std::decay_t<decltype(l)>;
    double overlap = 0;
    std::size_t contacts = 0;
    for_each_contact<Law>(p, nlist, FastImage(p.box.L), source, Partners::all, [&](const Contact& c) {
      overlap += c.overlap();
      ++contacts;
    });
    if (contacts == 0)
      throw std::invalid_argument("source particle " + std::to_string(source) + " has no contact: no force scale");
    return 0.5 * l.stiffness(overlap / static_cast<double>(contacts));
  });
}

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

NonlinearResponse nonlinear_response(const Packing& relaxed, const ResponseState& state, std::span<const double> rate,
                                     double delta_d, const ContactLaw& law, const FireParams& fire) {
  if (!(delta_d > 0 && std::isfinite(delta_d))) throw std::invalid_argument("delta_d must be positive");
  NonlinearResponse out;
  out.final = relaxed;
  for (std::size_t i = 0; i < relaxed.size(); ++i) out.final.diameters[i] += delta_d * rate[i];
  out.relax = minimise_fire(out.final, law, fire);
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

NonlinearResponse nonlinear_response(const Packing& relaxed, std::span<const double> rate, double delta_d,
                                     const ContactLaw& law, const FireParams& fire) {
  return nonlinear_response(relaxed, response_state(relaxed, law), rate, delta_d, law, fire);
}

}  // namespace gp
