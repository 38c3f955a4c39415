#pragma once
// A sample's own stress as the one field of a single-field call: the single-field functions of
// stress_maps.hpp and profiles.hpp are the multi-field ones (StressFields) with this field.
#include <array>
#include <span>

#include "kernels/stress/stress_maps.hpp"

namespace gp {

inline std::array<std::span<const SymTensor>, 1> own_field(const StressSample& s) {
  return {std::span<const SymTensor>(s.stress)};
}

}  // namespace gp
