#pragma once
// The isotropic-elastic continuum's response to a source's own force dipole, in the same fixed
// periodic box (docs/jamming.md, "The response length against the source's own continuum
// field").
//
// Force dipole of a load g (forces g_i on particles at offsets r_i = x_i - x_s from the
// source's centre, minimum image, sum_i g_i = 0):
//   D = sum_i g_i (x) r_i,   D_ab = sum_i g_ia r_ib        (k d^2 for g in k d and r in d)
// symmetric when every g_i is a central pair force (the torques balance). Its body force in the
// continuum is f = -D . grad delta(x - x_s), whose leading multipole it is.
//
// The periodic field of f, exact for the fixed box (no net strain: the k = 0 term is absent),
// Fourier series over the reciprocal lattice k = 2 pi m / L, m != 0:
//   u(r) = (1/V) sum_{k != 0} [ a (I - k^ k^) + b k^ k^ ] (D k) sin(k . r) / k^2 * phi(k)
// with the compliances a = 1/G and b = 1/(lambda + 2G) (G shear modulus, lambda + 2G the
// longitudinal modulus). u is linear in (a, b): the two basis fields, U_a (the transverse part,
// a = 1, b = 0) and U_b (the longitudinal part, a = 0, b = 1), serve every pair of moduli.
//
// The spread phi(k) = exp(-s) (1 + s), s = k^2 w^2 / 2: a Gaussian of width w times a factor
// that makes its second moment vanish. Why not the plain Gaussian: the Kelvin field is
// biharmonic, and a radial spread changes a biharmonic field outside it by (second moment / 6)
// times its Laplacian (Pizzetti's formula), so a plain Gaussian leaves an error of up to about
// 6 w^2 / r^2 of the field at every distance (18 % at r = 1.5 d for w = 0.25 d, the Kelvin test's). With the second moment
// zero, u equals the point dipole's periodic field wherever the spread has decayed, e^{-r^2 / 2w^2}
// (a few w from the source), and the k-sum converges as e^{-s} beyond k ~ 1/w. The sum stops at
// |k| <= cutoff / w (cutoff 6: the omitted modes weigh below e^{-18} * 19 = 3e-7).
//
// Units: offsets and L in d, D in (force unit) d, the fields in (force unit) / d^2 per unit of
// the compliances: a U_a + b U_b is a displacement in d when a, b are in d^2 / (force unit)
// (1 / (k/d) for stresses in k/d).
#include <array>
#include <cstddef>
#include <vector>

namespace gp::analysis {

using Dipole = std::array<double, 9>;  // D_ab at [3 a + b]

// D of the loads g (3n) at the offsets (3n). Throws AnalysisError for mismatched sizes, sizes
// not multiples of 3, or a non-finite value.
Dipole force_dipole(const std::vector<double>& offset, const std::vector<double>& load);

struct ContinuumSpread {
  double width = 0.3;   // w, d: the source's spread (the field is exact beyond a few w)
  double cutoff = 6.0;  // the k-sum keeps |k| <= cutoff / w
};

struct DipoleField {
  std::vector<double> transverse;    // U_a at the offsets, 3n
  std::vector<double> longitudinal;  // U_b at the offsets, 3n
  std::size_t modes = 0;             // k-vectors summed (each with its -k)
};

// U_a and U_b of D at the offsets (3n, any image: the field is periodic) in the cube of side
// box. Parallel over the offsets with gp::for_each_particle, each writing its own slots and
// summing the modes in one fixed order: the same bits for any thread count. Throws AnalysisError
// for offsets not 3 per point or non-finite, box <= 0, width <= 0, cutoff <= 0 or a non-finite D.
DipoleField periodic_dipole_field(const std::vector<double>& offset, const Dipole& d, double box,
                                  const ContinuumSpread& spread = {});

// Subtracts the mean over the points of a 3n field from each of its components (the linear
// response has zero mean displacement over the non-rattlers: the solve projects the
// translations out, so the continuum field is compared at the same zero mean).
void subtract_mean(std::vector<double>& field);

}  // namespace gp::analysis
