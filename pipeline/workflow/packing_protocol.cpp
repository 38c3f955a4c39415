#include "workflow/packing_protocol.hpp"

#include <algorithm>

#include "kernels/core/format.hpp"
#include "kernels/generation/lattice.hpp"
#include "kernels/generation/random_packing.hpp"

namespace gp {
namespace {

// The keys that only one protocol reads.
constexpr std::string_view fcc_keys[] = {"packing.cells", "packing.remove"};
constexpr std::string_view random_keys[] = {"packing.particles", "packing.dispersity"};

}  // namespace

bool key_applies_to_protocol(const PackingSpec& spec, std::string_view key) {
  const auto& others = spec.random() ? fcc_keys : random_keys;
  return std::find(std::begin(others), std::end(others), key) == std::end(others);
}

double protocol_box_side(const PackingSpec& spec, std::size_t removed) {
  if (spec.random()) return box_side_for(dispersity_diameters(spec.particles, parse_dispersity(spec.dispersity)), spec.phi);
  return box_side_for(spec.sites() - std::min(removed, spec.sites() - 1), spec.phi);
}

double protocol_max_diameter(const PackingSpec& spec) {
  return spec.random() && parse_dispersity(spec.dispersity) == Dispersity::bidisperse ? bidisperse_large_diameter : 1.0;
}

std::optional<ProtocolProblem> protocol_problem(const PackingSpec& spec,
                                                const std::function<bool(std::string_view)>& given,
                                                const std::vector<ConfigSpec>& configs, double inflation) {
  const std::string other = spec.random() ? "fcc-vacancies" : "random";
  for (std::string_view key : spec.random() ? fcc_keys : random_keys)
    if (given(key))
      return ProtocolProblem{key, "applies to the " + other + " protocol only, not to packing.protocol = \"" +
                                      spec.protocol + "\""};
  if (!spec.random()) return std::nullopt;
  if (!configs.empty() && (configs.size() != 1 || configs.front().removed != 0))
    return ProtocolProblem{"packing.configs",
                           "the random protocol makes one configuration per workflow, written name = 0 "
                           "(no sites to remove); run the workflow once per phi (docs/jamming.md)"};
  if (spec.phi > random_packing_max_phi)
    return ProtocolProblem{"packing.phi", "= " + format_number(spec.phi) + " is above " +
                                              format_number(random_packing_max_phi) +
                                              ", the densest the random protocol offers"};
  if (parse_dispersity(spec.dispersity) == Dispersity::bidisperse && spec.particles % 2 != 0)
    return ProtocolProblem{"packing.particles", "= " + std::to_string(spec.particles) +
                                                    " is odd: a bidisperse packing has equal numbers of both sizes"};
  // The neighbour list's minimum image needs L > 2 (d_max + skin), d_max after the inflation.
  const double L = protocol_box_side(spec, 0);
  const double reach = 2 * (protocol_max_diameter(spec) + inflation + spec.fire.skin);
  if (!(L > reach))
    return ProtocolProblem{"packing.particles", "= " + std::to_string(spec.particles) + " gives a box of L = " +
                                                    format_number(L) + " d at phi = " + format_number(spec.phi) +
                                                    ", too small for the minimum image (L > 2 (d_max + skin) = " +
                                                    format_number(reach) + " d); use more particles"};
  return std::nullopt;
}

}  // namespace gp
