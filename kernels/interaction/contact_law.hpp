#pragma once
// The contact-law seam. A contact law is a small evaluator type (as HOOMD-blue's pair
// evaluators) that says everything the kernels need about one contact:
//
//   Law::name                      its name in files, workflows and on the command line
//   law.k                          stiffness prefactor, k (also sets FIRE's time unit sqrt(m/k))
//   Law::contact_distance(di, dj)  d_ij; the pair touches when r < d_ij
//   law.force(delta)               f(delta) >= 0, repulsive magnitude at overlap delta = d_ij - r
//   law.energy(delta)              U(delta) with dU/d(delta) = f
//   law.stiffness(delta)           k_n = df/d(delta)
//
// contact_distance and force are templated on the number type, so that the vector force
// kernel evaluates them in SIMD lanes (kernels/core/lanes.hpp) with the scalar kernels' bits.
// The kernels are templates on the law, written once over for_each_contact
// (contact_loop.hpp); their public entry points take a ContactLaw, the runtime choice, and
// dispatch once per call to the instantiation for that law (no virtual call in a loop).
//
// Adding a law: one header beside hookean.hpp with a struct that satisfies ContactEvaluator,
// and its type in ContactLaw below (docs/ARCHITECTURE.md, "Adding a contact law").
#include <concepts>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "kernels/core/lanes.hpp"
#include "kernels/interaction/hertzian.hpp"
#include "kernels/interaction/hookean.hpp"

namespace gp {

template <class L>
concept ContactEvaluator = requires(const L& law, double x, Lanes lanes) {
  { L::name } -> std::convertible_to<std::string_view>;
  { law.k } -> std::convertible_to<double>;
  { L::contact_distance(x, x) } -> std::same_as<double>;
  { L::contact_distance(lanes, lanes) } -> std::same_as<Lanes>;
  { law.force(x) } -> std::same_as<double>;
  { law.force(lanes) } -> std::same_as<Lanes>;
  { law.energy(x) } -> std::same_as<double>;
  { law.stiffness(x) } -> std::same_as<double>;
};

// The registry: the laws the kernels are instantiated for, the first being the default
// (files without a law attribute are Hookean).
using ContactLaw = std::variant<HookeanContact, HertzianContact>;

namespace detail {
template <class... L>
constexpr bool all_evaluators(const std::variant<L...>*) { return (ContactEvaluator<L> && ...); }
}  // namespace detail
static_assert(detail::all_evaluators(static_cast<const ContactLaw*>(nullptr)),
              "every registered contact law must satisfy ContactEvaluator");

// body(law) with the law as its concrete type: the kernels' one dispatch per call.
template <class Body>
decltype(auto) with_law(const ContactLaw& law, Body&& body) {
  return std::visit(std::forward<Body>(body), law);
}

// The law registered under `name` with stiffness prefactor k; throws std::invalid_argument
// naming the known laws for any other name.
ContactLaw make_contact_law(std::string_view name, double k);
std::string_view law_name(const ContactLaw& law);
double law_stiffness(const ContactLaw& law);  // the prefactor k
// The registered names, in registry order ("hooke", ...).
std::vector<std::string> contact_law_names();

}  // namespace gp
