#pragma once
// One-dimensional stress profiles from the particles' true positions (docs/protocol.md "Profiles
// and fits"; docs/maps.md, "Profiles").
//
// A profile is a Gaussian coarse-graining of the six face slabs at depth h, evaluated on a
// regular grid: at grid point x,
//
//   sigma(x) = sum_i V_i sigma_i G_w(x - x_i) / sum_i V_i G_w(x - x_i),
//
// V_i the particle volume (the sample's weight), sigma_i its sigma^{ee} (e the face's depth
// direction), x_i its own in-plane coordinate (never a pixel centre), G_w a Gaussian of
// standard deviation w truncated at gaussian_reach * w. The faces are pooled with their signs
// (sigma_i times s_f), as in pooled_face_map: by default the six faces with +1, as in
// six_face_mean; a force source passes its map_faces (kernels/response/source.hpp). The central cut takes the strip |v_i| < strip/2 and smooths along u only
// (no weighting in v: the strip selects, as docs/protocol.md's "strip |y| < strip/2" reads); the
// azimuthal profile smooths the in-plane radius r_i = sqrt(u_i^2 + v_i^2) of every slab
// particle. Pixel maps (stress_maps.hpp) stay for pictures.
//
// Several fields on the same particles (StressFields, stress_maps.hpp) are profiled in one
// call: one slab selection and one Gaussian weight per (particle, grid point) for all, each
// field's sums added in the single-field order, so result f has the bits of the single-field
// profile of fields[f].
//
// Units: x in d, value in k/d (k/d times h^2 / F = dimensionless after rescale), weight =
// sum_i V_i G_w, in d^2 (volume per unit length). Serial, fixed particle order: deterministic.
#include <array>
#include <span>
#include <vector>

#include "kernels/stress/stress_maps.hpp"

namespace gp {

struct Profile1D {
  std::vector<double> x;       // ascending, d
  std::vector<double> value;   // NaN where weight == 0 (no particle within reach)
  std::vector<double> weight;  // sum_i V_i G_w(x - x_i), d^2
};

// Grid spacing of every true-position profile, d: a tenth of the smallest sensible width
// (0.5 d), so that the linear half-height interpolation and the parabolic peak refinement
// (pipeline/analysis/peaks.hpp) add errors of order step^2 / w^2 ~ 1e-2 of a width at most.
inline constexpr double profile_step = 0.05;

// A strip must hold, pooled over the six faces, at least this many particles per
// coarse-graining width on average (count >= min_strip_particles_per_width * L / w); fewer, and
// most grid points would be the stress of a single particle, so the strip is rejected.
inline constexpr double min_strip_particles_per_width = 1.0;

struct ProfileSpec {
  double depth = 0;  // h in [0, L/2], d
  double slab = 1;   // slab thickness in (0, L], d (as the maps')
  double strip = 1;  // central-cut strip width in (0, L], d
  double width = 1;  // Gaussian standard deviation w in (0, L/4], d
};

// sigma(x) on x = k profile_step, |x| <= L/2 (the periodic cut; x measured from the source
// axis along the face's u). The Gaussian is periodic (summed over the images u_i + m L), so a
// particle near +-L/2 counts on both ends. Throws std::invalid_argument naming the parameter
// for a bad spec, and for a strip that holds fewer than min_strip_particles_per_width * L / w
// particles ("strip ... holds n particles at depth h ...").
Profile1D coarse_grained_cut(const StressSample& sample, const ProfileSpec& spec,
                             std::span<const SignedFace> faces = six_faces);

// sigma(r) on r = k profile_step, 0 <= r <= L/2, from the slab particles' in-plane radii
// (minimum image; the strip is not used). Throws as coarse_grained_cut for a bad spec.
Profile1D coarse_grained_radial(const StressSample& sample, const ProfileSpec& spec,
                                std::span<const SignedFace> faces = six_faces);

// The same for several fields: result f is the single-field profile of fields[f] (the
// geometry's own stress is not read).
std::vector<Profile1D> coarse_grained_cuts(const StressSample& geometry, StressFields fields, const ProfileSpec& spec,
                                           std::span<const SignedFace> faces = six_faces);
std::vector<Profile1D> coarse_grained_radials(const StressSample& geometry, StressFields fields,
                                              const ProfileSpec& spec, std::span<const SignedFace> faces = six_faces);

// The uniform finite-box background of the map at depth h (docs/analysis.md, "Background"):
// on face e it is Delta W_ee / L^3, the change of the global stress, which mean_normal_stress
// returns as the mean of the per-particle sigma_i (sum_i sigma_i V = W with V = L^3 / N). The
// faces pooled by their slab volumes and signs: sum_f W_f s_f b_f / sum_f W_f (zero for a pool
// whose signs cancel, as a point force's: a uniform field is even). k/d.
std::array<double, 3> mean_normal_stress(const StressSample& sample);
double slab_background(const StressSample& sample, double depth, double slab,
                       std::span<const SignedFace> faces = six_faces);

// slab_background of each field (result f for fields[f]).
std::vector<double> slab_backgrounds(const StressSample& geometry, StressFields fields, double depth, double slab,
                                     std::span<const SignedFace> faces = six_faces);

// The rescaled profile of docs/protocol.md: value *= h^2 / F, h the depth (d), F the source force
// (k d, F = k delta_d / 2 > 0). Weights are unchanged.
void rescale(Profile1D& profile, double h, double F);

}  // namespace gp
