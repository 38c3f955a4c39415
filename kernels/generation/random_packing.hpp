#pragma once
// The random packing protocol: N spheres at uniform random positions in a periodic cube sized
// for the target volume fraction, to be relaxed by the same FIRE 2.0 + Newton minimisation as
// the FCC packings (minimise_fire). This is the quench from infinite temperature of O'Hern,
// Silbert, Liu and Nagel, Phys. Rev. E 68, 011306 (2003); its jamming point phi_J is measured
// for this code in docs/jamming.md.
//
// Size distributions: "mono" (every diameter 1, for comparison with the paper's C12) and
// "bidisperse" (diameters 1 and 1.4 in equal numbers, the jamming literature's convention,
// which does not crystallise). Particles [0, N/2) are small, [N/2, N) large, so the order of
// the sizes carries no randomness; the positions carry it all.
//
// Units: lengths in the small diameter d = 1. Determinism: the positions are 3N draws of
// uniform_unit from one gp::Rng seeded with `seed`, in particle order x, y, z, scaled by L, so
// the start (and, through the deterministic minimiser, the relaxed packing) is bit-identical
// for any thread count, compiler and standard library. The same seed at another phi gives the
// same start in box units (positions / L): an ensemble over phi with common seeds.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kernels/core/packing.hpp"
#include "kernels/interaction/contacts.hpp"

namespace gp {

enum class Dispersity { mono, bidisperse };

inline constexpr double bidisperse_large_diameter = 1.4;  // small diameter 1

// "mono", "bidisperse"; parse_dispersity throws std::invalid_argument for any other word.
const char* to_string(Dispersity dispersity);
Dispersity parse_dispersity(const std::string& word);

// The diameters of n particles: all 1, or 1 for [0, n/2) and 1.4 for [n/2, n). Bidisperse
// needs an even n (equal numbers); throws std::invalid_argument otherwise, or for n = 0.
std::vector<double> dispersity_diameters(std::size_t n, Dispersity dispersity);

// Box side of a cube holding spheres of these diameters at volume fraction phi:
// L = (pi sum_i d_i^3 / (6 phi))^(1/3).
double box_side_for(const std::vector<double>& diameters, double phi);

// Volume fractions up to which the protocol is offered: the densest known packing of each
// size distribution is above this (FCC, 0.7405, for mono), and the random quench far above
// phi_J (0.64-0.65) leaves overlaps of ~0.1 d, where the Hookean law stops meaning contact.
inline constexpr double random_packing_max_phi = 0.80;

// The unrelaxed start: diameters as above, box side box_side_for(diameters, phi), positions
// uniform in [0, L)^3 from Rng(seed). Throws std::invalid_argument for phi not in
// (0, random_packing_max_phi], or a box too small for the minimum image (L <= 2 d_max).
Packing make_random_packing(std::size_t particles, double phi, Dispersity dispersity, std::uint64_t seed);

// Jamming of a relaxed packing, from its contact statistics (contacts.hpp: rattlers are the
// particles left with fewer than 4 contacts by the iterative removal). Jammed: the
// non-rattlers are at least min_non_rattler_fraction of the particles, and their network is
// at or above isostaticity, z_nr >= z_iso = 6 (a frictionless sphere in 3D needs 3
// constraints, and each contact constrains two spheres). Below phi_J the
// relaxed packing has no contacts (every particle a rattler), so it fails the first test; a
// packing just at phi_J may be marginal (z_nr = 6 - O(1/N)) and is reported unjammed too.
inline constexpr double z_isostatic = 6.0;
inline constexpr double min_non_rattler_fraction = 0.5;
bool is_jammed(const ContactStats& stats);


}  // namespace gp
