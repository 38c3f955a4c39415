#include "results/analysis_settings.hpp"

namespace gp {

std::string to_string(Baseline b) { return b == Baseline::global ? "global" : "none"; }

std::optional<Baseline> parse_baseline(const std::string& word) {
  if (word == "global") return Baseline::global;
  if (word == "none") return Baseline::none;
  return std::nullopt;
}

const std::vector<std::string>& baseline_names() {
  static const std::vector<std::string> names{"global", "none"};
  return names;
}

}  // namespace gp
