#include "run/outcome.hpp"

#include <array>
#include <utility>

namespace gp {
namespace {

constexpr std::array<std::pair<Outcome, std::string_view>, 5> outcome_names = {{
    {Outcome::computed, "computed"},
    {Outcome::cached, "cached"},
    {Outcome::skipped, "skipped"},
    {Outcome::failed, "failed"},
    {Outcome::deferred, "deferred"},
}};

}  // namespace

std::string_view to_string(Outcome o) {
  for (const auto& [value, name] : outcome_names)
    if (value == o) return name;
  return "unknown";
}

std::optional<Outcome> parse_outcome(std::string_view name) {
  for (const auto& [value, n] : outcome_names)
    if (n == name) return value;
  return std::nullopt;
}

}  // namespace gp
