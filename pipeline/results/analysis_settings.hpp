#pragma once
// The choices of the ensemble analysis that are not properties of a response (the response
// stage's own choices, the coarse-graining widths, live in ResponseSpec): how the background
// is treated, whether responses outside the linear regime enter the verdicts, and the
// bootstrap. Read from the workflow (workflows/README.md) or the respond flags; recorded in
// the results. docs/analysis.md describes each.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gp {

enum class Baseline {
  global,  // subtract the uniform finite-box background before widths, dips, shapes and fits
  none,    // measure from zero
};
std::string to_string(Baseline b);
std::optional<Baseline> parse_baseline(const std::string& word);  // "global" | "none"
const std::vector<std::string>& baseline_names();

struct AnalysisSettings {
  Baseline baseline = Baseline::global;
  bool include_nonlinear = false;  // false: responses outside the linear regime are left out
  std::size_t bootstrap = 1000;    // resamples of the realisations (0: no intervals)
  std::uint64_t seed = 1;          // of the bootstrap stream (the workflow's ensemble.seed)
};

}  // namespace gp
