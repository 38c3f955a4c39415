#pragma once
// The checks that join several packing keys, by protocol (docs/jamming.md): which keys apply
// to which protocol, the random protocol's phi, parity and box size, and its one
// configuration per workflow. The single-key ranges are the parameter table's.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "workflow/workflow.hpp"

namespace gp {

// The box side of the packing made from `spec` with `removed` sites taken out (FCC) or of
// the random protocol's start (removed unused), d.
double protocol_box_side(const PackingSpec& spec, std::size_t removed);
// The largest diameter of the packing before any inflation, d.
double protocol_max_diameter(const PackingSpec& spec);

// Whether the protocol of `spec` reads `key` (the parameter table's name): false for the keys
// of the other protocol (packing.cells and packing.remove, or packing.particles and
// packing.dispersity), which then do not key its packing either (run/stage_keys.hpp).
bool key_applies_to_protocol(const PackingSpec& spec, std::string_view key);

struct ProtocolProblem {
  std::string_view key;  // the parameter table's name, e.g. "packing.particles"
  std::string problem;   // e.g. "= 9 is odd: a bidisperse packing has equal numbers of both sizes"
};

// The first problem of `spec` under its protocol, or nullopt. `given(name)` says whether a
// key was given (a key of the other protocol is a mistake even at its default value);
// `configs` are the workflow's (empty: a single packing from the command line); `inflation`
// the largest delta_d (0 without an inflation), which the box must also hold.
std::optional<ProtocolProblem> protocol_problem(const PackingSpec& spec,
                                                const std::function<bool(std::string_view)>& given,
                                                const std::vector<ConfigSpec>& configs, double inflation);

}  // namespace gp
