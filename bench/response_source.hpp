#pragma once
// The source of the response benchmarks (docs/response-benchmarks.md), chosen as the response
// stage chooses it (pipeline/stages/response_stage.cpp): the particle nearest the box centre
// that is not a rattler. Shared by bench_response and write_start (which writes the source as
// LAMMPS atom type 2), so that both sides inflate the same particle.
#include <cstddef>

#include "kernels/response/perturbation.hpp"

namespace gp::bench {

inline std::size_t response_source(const Packing& relaxed, const ContactLaw& law) {
  return central_particle(relaxed, response_state(relaxed, law).network.rattler);
}

}  // namespace gp::bench
