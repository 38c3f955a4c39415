#pragma once
// Packing generation and defects, exactly as docs/protocol.md "Packings" 1-2 says.
#include <cstdint>

#include "kernels/core/packing.hpp"

namespace gp {

struct FccParams {
  int cells = 16;       // n cubic cells a side, N = 4 n^3 sites
  double phi = 0.742;   // volume fraction of unit-diameter spheres
};

// FCC sites a*(cell + basis), basis (0,0,0), (1/2,1/2,0), (1/2,0,1/2), (0,1/2,1/2), with
// L = (N pi / (6 phi))^(1/3) and a = L / n, all diameters 1. Site order: cells in x-fastest
// order, four basis sites per cell. Throws std::invalid_argument for cells < 1 or phi not in (0, 1).
Packing make_fcc(const FccParams& params);

// Box side of N unit spheres at volume fraction phi.
double box_side_for(std::size_t n, double phi);

// Removes `remove` distinct sites chosen uniformly (partial Fisher-Yates on a seeded
// std::mt19937_64), keeps the others in their original order, and rescales the box and all
// positions affinely so that the volume fraction is phi again. Throws for remove >= N.
Packing remove_sites(const Packing& lattice, std::size_t remove, std::uint64_t seed, double phi);

}  // namespace gp
