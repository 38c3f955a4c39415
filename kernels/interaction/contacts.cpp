#include "kernels/interaction/contacts.hpp"

#include <algorithm>
#include <cmath>

#include "kernels/core/parallel.hpp"

namespace gp {

std::vector<bool> ContactNetwork::non_rattlers() const {
  std::vector<bool> out(rattler.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = !rattler[i];
  return out;
}

ContactNetwork contact_network(const Packing& p, const NeighbourList& nlist) {
  const std::size_t n = p.size();
  ContactNetwork net;
  net.degree.assign(n, 0);
  for_each_particle(n, [&](std::size_t i) {
    for (std::uint32_t j : nlist.neighbours(i)) net.degree[i] += in_contact(p, i, j);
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
    for (std::uint32_t j : nlist.neighbours(i)) {
      if (net.rattler[j] || !in_contact(p, i, j)) continue;
      if (--live[j] < 4) { net.rattler[j] = true; queue.push_back(j); }
    }
  }
  return net;
}

ContactStats contact_statistics(const Packing& p, const NeighbourList& nlist, const HookeanContact& contact) {
  const ContactNetwork net = contact_network(p, nlist);
  struct Sums {
    std::size_t contacts = 0, non_rattler = 0;
    double overlap = 0, max_overlap = 0;
  };
  const Sums s = reduce_particles(
      p.size(), Sums{},
      [&](std::size_t i, Sums& acc) {
        for (std::uint32_t j : nlist.neighbours(i)) {
          double overlap;
          if (j <= i || !in_contact(p, i, j, &overlap)) continue;  // each pair once
          ++acc.contacts;
          acc.non_rattler += !net.rattler[i] && !net.rattler[j];
          acc.overlap += overlap;
          acc.max_overlap = std::max(acc.max_overlap, overlap);
        }
      },
      [](Sums& a, const Sums& b) {
        a.contacts += b.contacts;
        a.non_rattler += b.non_rattler;
        a.overlap += b.overlap;
        a.max_overlap = std::max(a.max_overlap, b.max_overlap);
      });
  ContactStats st;
  st.particles = p.size();
  st.contacts = s.contacts;
  st.z = 2.0 * static_cast<double>(s.contacts) / static_cast<double>(p.size());
  st.rattlers = static_cast<std::size_t>(std::count(net.rattler.begin(), net.rattler.end(), true));
  st.contacts_non_rattler = s.non_rattler;
  const std::size_t stable = p.size() - st.rattlers;
  st.z_nr = stable ? 2.0 * static_cast<double>(s.non_rattler) / static_cast<double>(stable) : 0.0;
  st.mean_overlap = s.contacts ? s.overlap / static_cast<double>(s.contacts) : 0.0;
  st.f_av = contact.force(st.mean_overlap);  // Hookean: mean force = k * mean overlap
  st.max_overlap = s.max_overlap;
  return st;
}

}  // namespace gp
