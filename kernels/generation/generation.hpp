#pragma once
// Generation protocols for defected FCC packings: how the state handed to the final FIRE
// relaxation is prepared after sites are removed (docs/protocol.md "Packings" 2, and the paragraph
// after Table 1: the plain protocol leaves the vacancies in place, z ~ 12 (1 - M/N)).
// Measured against the paper's Table 1 in docs/protocols.md (bench/protocol_study.cpp).
//
// Units: lengths d, energies and temperatures k d^2 (k_B = 1), times sqrt(m/k), m = 1.
// Determinism: every random number comes from a seeded gp::Rng drawn in particle order on
// one thread, and every per-particle loop and sum goes through kernels/core/parallel.hpp, so the
// result is bit-identical for any thread count.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "kernels/minimise/fire.hpp"
#include "kernels/interaction/contact_law.hpp"
#include "kernels/core/packing.hpp"
#include "kernels/core/random.hpp"

namespace gp {

struct GenerationProtocol {
  enum class Kind {
    plain,     // remove at phi, rescale affinely (remove_sites): the docs/protocol.md reading
    jitter,    // plain, then displace every coordinate uniformly in [-jitter, jitter)
    anneal,    // plain (+ jitter if > 0), then damped MD from Maxwell-Boltzmann velocities at T
    stepwise,  // remove at phi_start (+ jitter, + anneal if set), compress in steps of phi_step
  };
  Kind kind = Kind::plain;
  double jitter = 0;          // amplitude, d (half the side of the displacement cube)
  double temperature = 0;     // initial MD temperature, k d^2 (k_B = 1)
  double anneal_time = 0;     // MD time, sqrt(m/k)
  double damping = 0;         // viscous damping gamma: force -gamma m v, units sqrt(k/m)
  double md_dt = 0.02;        // MD time step, sqrt(m/k) (contact period 2 pi / sqrt(2 k/m) ~ 4.4)
  double phi_start = 0;       // stepwise: volume fraction at which the sites are removed
  bool fixed_box = false;     // stepwise: remove at the lattice's box instead (phi_start =
                              //   phi N'/N, the remaining sites unmoved); phi_start ignored
  double phi_step = 0.005;    // stepwise: compression increment of phi
  double step_f_tol = 1e-6;   // stepwise: FIRE tolerance after each increment, k d

  // Throws std::invalid_argument naming the field, e.g. "generation jitter = -1 must be ...".
  void validate() const;
  // A short label such as "anneal T=0.001 t=200 gamma=0.05", for tables and logs.
  std::string label() const;
};

// Parses "plain", "jitter", "anneal", "stepwise"; throws std::invalid_argument otherwise.
GenerationProtocol::Kind parse_generation_kind(const std::string& name);
const char* to_string(GenerationProtocol::Kind kind);

// Independent random stream number `stream` derived from a realisation seed (splitmix64), so
// that the removal (which uses `seed` itself), the jitter and the velocities never share draws.
std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream);

// Adds to every coordinate an independent uniform displacement in [-amplitude, amplitude)
// (a cube of side 2 amplitude), then wraps into [0, L). amplitude >= 0.
void jitter_positions(Packing& p, double amplitude, std::uint64_t seed);

// Maxwell-Boltzmann velocities (3N, flat): each component normal with variance T / m (Box-
// Muller from uniform_unit, drawn in particle order), then the mean subtracted so that the
// total momentum is zero. Not rescaled: the kinetic energy is 3/2 N T up to sampling error
// (and the factor (N - 1)/N from the momentum removal).
std::vector<double> thermal_velocities(std::size_t n, double temperature, std::uint64_t seed);

// Sum of v^2 / 2 over components (m = 1), deterministic.
double kinetic_energy(std::span<const double> velocities);

struct MdParams {
  double dt = 0.02;            // sqrt(m/k), scaled by 1/sqrt(k) like FireParams
  std::size_t steps = 0;
  double damping = 0;          // gamma, sqrt(k/m)
  double skin = 0.3;           // neighbour-list skin, d
  bool track_energy = false;   // evaluate U every step and record the largest |E - E0|
};

struct MdResult {
  std::size_t steps = 0;
  double kinetic_start = 0, potential_start = 0;  // k d^2
  double kinetic_end = 0, potential_end = 0;
  double max_energy_deviation = 0;  // max over steps of |K + U - (K0 + U0)|, if tracked
  std::size_t neighbour_builds = 0;
};

// Velocity Verlet with viscous damping, m = 1:
//   v(t + dt/2) = v + dt/2 (F(x) - gamma v);  x += dt v(t + dt/2);
//   v(t + dt)   = (v(t + dt/2) + dt/2 F(x(t + dt))) / (1 + gamma dt / 2).
// With gamma = 0 this is plain velocity Verlet (symplectic: K + U conserved to O(dt^2)).
// Positions stay in [0, L); `velocities` (3N) is updated in place. Throws std::runtime_error
// on a non-finite state.
MdResult damped_md(Packing& p, std::span<double> velocities, const ContactLaw& law,
                   const MdParams& params);

// thermal_velocities(T, seed) then damped_md for round(time / dt) steps; velocities dropped.
MdResult anneal(Packing& p, const ContactLaw& law, double temperature, double time,
                double damping, double dt, std::uint64_t seed, double skin = 0.3);

struct CompressionResult {
  std::size_t increments = 0;        // affine steps taken
  std::size_t fire_iterations = 0;   // summed over the intermediate relaxations
  std::size_t unconverged = 0;       // intermediate relaxations that stopped on max_steps/stall
  double seconds = 0;
};

// Compresses affinely (box and positions scaled together) from the packing's volume fraction
// to `phi` in increments of at most phi_step, relaxing with FIRE (`fire`, typically a loose
// f_tol) after every increment. The last box side is computed from the particle volume and
// phi directly, so the result's packing_fraction() is phi to round-off. phi must be >= the
// current volume fraction. Throws std::runtime_error if an intermediate relaxation diverges.
CompressionResult compress_stepwise(Packing& p, double phi, double phi_step,
                                    const ContactLaw& law, const FireParams& fire);

// The whole protocol: the defected, prepared but not yet finally relaxed packing at phi.
// The caller relaxes it with minimise_fire(p, contact, fire) to fire.f_tol (as the relax
// stage does). `fire` supplies the skin and, with f_tol replaced by protocol.step_f_tol, the
// intermediate relaxations of the stepwise protocol. The removal uses `seed` exactly as
// remove_sites does (so plain reproduces the existing defect stage bit for bit); the jitter
// and the velocities use derived_seed(seed, 1) and derived_seed(seed, 2).
Packing prepare_defected(const Packing& lattice, std::size_t remove, std::uint64_t seed,
                         double phi, const GenerationProtocol& protocol,
                         const ContactLaw& law, const FireParams& fire);

}  // namespace gp
