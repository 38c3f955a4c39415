#pragma once
// Shared fixtures for kernel tests: small packings and an independent O(N^2) reference.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/generation/generation.hpp"
#include "kernels/generation/lattice.hpp"
#include "kernels/minimise/fire.hpp"
#include "kernels/core/random.hpp"
#include "law_truth.hpp"

namespace gp::test {

// FCC lattice with every coordinate displaced by up to +-amplitude/2 (seeded).
inline Packing jittered_fcc(int cells, double phi, double amplitude, std::uint64_t seed) {
  Packing p = make_fcc({cells, phi});
  jitter_positions(p, amplitude / 2, seed);
  return p;
}

// A relaxed defected packing (n = 5, 10% vacancies): the state responses are taken at.
template <class Law>
const Packing& relaxed_defected() {
  static const Packing p = [] {
    Packing q = remove_sites(make_fcc({5, 0.742}), 50, 3, 0.742);
    EXPECT_TRUE(minimise_fire(q, Law{1.0}, FireParams{}).converged());
    return q;
  }();
  return p;
}

// |a - b| / |b| in the Euclidean norm.
inline double rel_l2(const std::vector<double>& a, const std::vector<double>& b) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    num += (a[i] - b[i]) * (a[i] - b[i]);
    den += b[i] * b[i];
  }
  return std::sqrt(num / den);
}

// Per-particle tensors as one vector, six components each.
inline std::vector<double> flatten(const std::vector<SymTensor>& t) {
  std::vector<double> out;
  for (const auto& s : t) out.insert(out.end(), s.begin(), s.end());
  return out;
}

// r_j - r_i by the minimum image into d, written out without the library's box; returns |d|^2.
inline double brute_force_offset(const Packing& p, std::size_t i, std::size_t j, double d[3]) {
  double r2 = 0;
  for (int a = 0; a < 3; ++a) {
    d[a] = p.positions[3 * j + a] - p.positions[3 * i + a];
    d[a] -= p.box.L * std::round(d[a] / p.box.L);
    r2 += d[a] * d[a];
  }
  return r2;
}

// Energy by brute force over all pairs with the minimum image: the truth the kernels are
// compared with. Written without the neighbour list or the law's struct (law_truth.hpp).
template <class Law>
double brute_force_energy(const Packing& p, double k) {
  double u = 0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double d[3];
      const double r2 = brute_force_offset(p, i, j, d);
      const double dij = 0.5 * (p.diameters[i] + p.diameters[j]);
      const double r = std::sqrt(r2);
      if (r < dij) u += Truth<Law>::energy(k, dij - r);
    }
  return u;
}

// Empty if p is a minimum of the law's energy with prefactor k: the brute-force energy is
// `energy` (to 1e-12) and each of 20 random displacements of up to 5e-6 d per coordinate
// raises it (to second order). Otherwise what failed.
template <class Law>
std::string not_a_minimum(const Packing& p, double k, double energy, std::uint64_t seed) {
  const double u0 = brute_force_energy<Law>(p, k);
  if (!(std::abs(u0 - energy) <= 1e-12))
    return "brute-force energy " + std::to_string(u0) + " != " + std::to_string(energy);
  Rng rng(seed);
  for (int trial = 0; trial < 20; ++trial) {
    Packing q = p;
    for (double& x : q.positions) x = q.box.wrap(x + 1e-5 * (uniform_unit(rng) - 0.5));
    if (!(brute_force_energy<Law>(q, k) > u0)) return "displacement " + std::to_string(trial) + " lowers the energy";
  }
  return "";
}

// The relaxation by L-BFGS from the start (FireParams::lbfgs_below = inf; FIRE only where it
// stalls), with or without the Newton finish.
inline FireParams lbfgs_from_start(bool newton = true) {
  FireParams p;
  p.lbfgs_below = std::numeric_limits<double>::infinity();
  if (!newton) p.newton.start_below = 0;
  return p;
}

// Runs f() with the process limited to `threads` TBB workers.
template <class F>
auto with_threads(std::size_t threads, F&& f) {
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, threads);
  return f();
}

// The message of the std::invalid_argument that call() throws, or "no exception".
template <class F>
std::string invalid_argument_message(F&& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace gp::test
