#pragma once
// The contact laws the typed kernel tests run for, and each law's truth, written out here
// from its formula rather than through the law's struct: every registered law
// (kernels/interaction/contact_law.hpp) runs through every typed test, and a registered law
// without a Truth below does not compile in the tests.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include "kernels/interaction/contact_law.hpp"

namespace gp::test {

template <class Registry>
struct LawTypes;
template <class... L>
struct LawTypes<std::variant<L...>> {
  using type = ::testing::Types<L...>;
};
using AllLaws = LawTypes<ContactLaw>::type;

// Test names say the law: Forces/hooke.EnergyMatchesBruteForce.
struct LawName {
  template <class Law>
  static std::string GetName(int) { return std::string(Law::name); }
};

// U(delta) for prefactor k, delta > 0 the overlap (docs/protocol.md "Interaction"; Hertz:
// f = k delta^(3/2)).
template <class Law>
struct Truth;
template <>
struct Truth<HookeanContact> {
  static double energy(double k, double delta) { return 0.5 * k * delta * delta; }
};
template <>
struct Truth<HertzianContact> {
  static double energy(double k, double delta) { return 0.4 * k * std::pow(delta, 2.5); }
};

}  // namespace gp::test
