#include "kernels/interaction/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contact_loop.hpp"

namespace gp {

std::vector<bool> ContactNetwork::non_rattlers() const {
  std::vector<bool> out(rattler.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = !rattler[i];
  return out;
}

namespace {

template <ContactEvaluator Law>
ContactNetwork network_of(const Packing& p, const NeighbourList& nlist) {
  const std::size_t n = p.size();
  const FastImage image(p.box.L);
  ContactNetwork net;
  net.degree.assign(n, 0);
  for_each_particle(n, [&](std::size_t i) {
    for_each_contact<Law>(p, nlist, image, i, Partners::all, [&](const Contact&) { ++net.degree[i]; });
  });
  // Iterative removal, serial: it is cheap next to the force work. The non-rattlers are the
  // 4-core of the contact graph, which is unique, so the result does not depend on the order
  // in which particles are peeled off.
  std::vector<std::uint32_t> live = net.degree;
  net.rattler.assign(n, false);
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < n; ++i)
    if (live[i] < 4) { net.rattler[i] = true; queue.push_back(i); }
  while (!queue.empty()) {
    const std::size_t i = queue.back();
    queue.pop_back();
    for_each_contact<Law>(p, nlist, image, i, Partners::all, [&](std::uint32_t j) { return bool(net.rattler[j]); },
                          [&](const Contact& c) {
                            if (--live[c.j] < 4) { net.rattler[c.j] = true; queue.push_back(c.j); }
                          });
  }
  return net;
}

template <ContactEvaluator Law>
ContactStats statistics_of(const Packing& p, const NeighbourList& nlist, const Law& law) {
  const ContactNetwork net = network_of<Law>(p, nlist);
  const FastImage image(p.box.L);
  struct Sums {
    std::size_t contacts = 0, non_rattler = 0;
    double overlap = 0, max_overlap = 0, force = 0, virial_trace = 0;
  };
  const Sums s = reduce_particles(
      p.size(), Sums{},
      [&](std::size_t i, Sums& acc) {
        for_each_contact<Law>(p, nlist, image, i, Partners::owned, [&](const Contact& c) {  // each pair once
          const double overlap = c.overlap();
          ++acc.contacts;
          acc.non_rattler += !net.rattler[i] && !net.rattler[c.j];
          acc.overlap += overlap;
          acc.max_overlap = std::max(acc.max_overlap, overlap);
          const double force = law.force(overlap);
          acc.force += force;
          acc.virial_trace += c.distance() * force;  // r_ij . f_ij, f along the line of centres
        });
      },
      [](Sums& a, const Sums& b) {
        a.contacts += b.contacts;
        a.non_rattler += b.non_rattler;
        a.overlap += b.overlap;
        a.max_overlap = std::max(a.max_overlap, b.max_overlap);
        a.force += b.force;
        a.virial_trace += b.virial_trace;
      });
  ContactStats st;
  st.particles = p.size();
  st.contacts = s.contacts;
  st.z = 2.0 * static_cast<double>(s.contacts) / static_cast<double>(p.size());
  st.rattlers = static_cast<std::size_t>(std::count(net.rattler.begin(), net.rattler.end(), true));
  st.contacts_non_rattler = s.non_rattler;
  const std::size_t stable = p.size() - st.rattlers;
  st.z_nr = stable ? 2.0 * static_cast<double>(s.non_rattler) / static_cast<double>(stable) : 0.0;
  const double count = static_cast<double>(s.contacts);
  st.mean_overlap = s.contacts ? s.overlap / count : 0.0;
  st.f_av = s.contacts ? s.force / count : 0.0;
  st.max_overlap = s.max_overlap;
  st.pressure = s.virial_trace / (3 * p.box.L * p.box.L * p.box.L);
  return st;
}

}  // namespace

ContactNetwork contact_network(const Packing& p, const NeighbourList& nlist, const ContactLaw& law) {
  return with_law(law, [&](const auto& l) { return network_of<std::decay_t<decltype(l)>>(p, nlist); });
}

ContactStats contact_statistics(const Packing& p, const NeighbourList& nlist, const ContactLaw& law) {
  return with_law(law, [&](const auto& l) { return statistics_of(p, nlist, l); });
}

}  // namespace gp
