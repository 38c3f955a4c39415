#include "workflow/accuracy.hpp"

#include <array>
#include <utility>

namespace gp {
namespace {

// From bench/accuracy_study on C2 and C12 at delta_d = 1e-4 (docs/performance.md): each
// tolerance is the loosest whose error at the largest default depth h = 5 sqrt2 (six-face mean
// map and its central cut, relative L2 against the method's converged reference) stays below
//   fast       1e-2 of the signal, for previews;
//   default    1e-3 of the signal;
//   reference  the tightest the perturb stage accepts: CG to 1e-12, FIRE to the packing's
//              PROTOCOL tolerance 1e-13 (below ~1.5e-14 the forces are round-off).
// CG's 1e-4 (1.1e-2 on C12) and FIRE's 1e-9 (1.3e-2 on C12) fail even the fast threshold, so
// fast and default are the same settings (rel_tol 1e-5, f_tol 1e-10) until a looser one passes.
// Block Jacobi takes fewer iterations than plain CG and is faster on C12; the skin changes only
// the time (the same results at 0.1 .. 0.5), and 0.3 is fastest for the relax stage on both
// packings, which outweighs its effect on the response (under 0.1 s either way).
const std::array<std::pair<const char*, AccuracyPreset>, 3> presets{{
    {"fast", {1e-5, true, 1e-10, 0.3}},
    {"default", {1e-5, true, 1e-10, 0.3}},
    {"reference", {1e-12, true, 1e-13, 0.3}},
}};

}  // namespace

std::optional<AccuracyPreset> accuracy_preset(std::string_view name) {
  for (const auto& [n, p] : presets)
    if (name == n) return p;
  return std::nullopt;
}

std::vector<std::string> accuracy_names() {
  std::vector<std::string> out;
  for (const auto& [n, p] : presets) out.emplace_back(n);
  return out;
}

}  // namespace gp
