#include "kernels/interaction/contact_law.hpp"

#include <stdexcept>

namespace gp {
namespace {

template <class... L>
std::vector<std::string> names_of(const std::variant<L...>*) {
  return {std::string(L::name)...};
}

template <class... L>
ContactLaw law_named(std::string_view name, double k, const std::variant<L...>*) {
  ContactLaw out;
  const bool found = ((name == L::name ? (out = L{k}, true) : false) || ...);
  if (!found) {
    std::string list;
    for (const std::string& n : contact_law_names()) list += (list.empty() ? "\"" : ", \"") + n + "\"";
    throw std::invalid_argument("contact law \"" + std::string(name) + "\" must be one of " + list);
  }
  return out;
}

}  // namespace

ContactLaw make_contact_law(std::string_view name, double k) {
  return law_named(name, k, static_cast<const ContactLaw*>(nullptr));
}

std::string_view law_name(const ContactLaw& law) {
  return with_law(law, [](const auto& l) { return std::string_view(l.name); });
}

double law_stiffness(const ContactLaw& law) {
  return with_law(law, [](const auto& l) { return l.k; });
}

std::vector<std::string> contact_law_names() { return names_of(static_cast<const ContactLaw*>(nullptr)); }

}  // namespace gp
