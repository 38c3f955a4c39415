// Uses the installed kernels as a C++ user would: a perfect FCC crystal of unit spheres, whose
// every site has 12 contacts at the lattice's nearest-neighbour distance r = a / sqrt 2, so the
// forces cancel on every site and the energy is 6 N U(1 - r) for each registered law, written
// out here from the laws' formulas (Hooke U = k delta^2 / 2, Hertz U = (2/5) k delta^(5/2)).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "kernels/generation/lattice.hpp"
#include "kernels/interaction/contact_law.hpp"
#include "kernels/interaction/forces.hpp"
#include "kernels/neighbours/neighbour_list.hpp"

int main() {
  using namespace gp;
  const Packing p = make_fcc({3, 0.742});
  NeighbourList nlist(0.3);
  nlist.build(p);
  const double delta = 1.0 - p.box.L / 3 / std::sqrt(2.0);
  int failures = 0;
  for (const std::string& name : contact_law_names()) {
    const double k = 2.0;
    const double U = name == "hooke" ? 0.5 * k * delta * delta : name == "hertz" ? 0.4 * k * std::pow(delta, 2.5) : NAN;
    std::vector<double> f(p.positions.size());
    const ForceSummary s = compute_forces(p, nlist, make_contact_law(name, k), f);
    const double expected = 6.0 * static_cast<double>(p.size()) * U;
    const bool ok = s.contacts == 6 * p.size() && s.max_force < 1e-12 && std::abs(s.energy - expected) < 1e-12 * expected;
    std::printf("%s: contacts %zu, energy %.17g (expected %.17g), max|F| %.3g: %s\n", name.c_str(), s.contacts,
                s.energy, expected, s.max_force, ok ? "ok" : "WRONG");
    failures += !ok;
  }
  return failures == 0 ? 0 : 1;
}
