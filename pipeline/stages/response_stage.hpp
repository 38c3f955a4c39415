#pragma once
// The perturb and stress stages: apply the source (an inflation, a point force or a force
// dipole, kernels/response/source.hpp), compute the response by the exact linear solve and/or
// the paper's nonlinear re-relaxation, and map the stress change on the face planes at each
// depth (docs/protocol.md "Perturb", "Stress", "Profiles").
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "kernels/minimise/conjugate_gradient.hpp"
#include "kernels/response/source.hpp"
#include "kernels/stress/plane_sum_rule.hpp"
#include "kernels/stress/profiles.hpp"
#include "kernels/stress/stress_maps.hpp"
#include "stages/packing_stages.hpp"

namespace gp {

enum class ResponseMethod { linear, nonlinear };
std::string to_string(ResponseMethod m);

struct ResponseSpec {
  SourceKind source = SourceKind::inflation;   // what perturbs the packing
  std::vector<double> delta_d{1e-4};           // inflation: source inflations, d
  std::vector<double> force{1e-4};             // point, dipole: forces F, k d
  int axis = 2;                                // point, dipole: direction (0 x, 1 y, 2 z)
  std::vector<ResponseMethod> methods{ResponseMethod::linear};
  double radius = 0;                           // inflation: 0 the single central particle, else a region
  std::vector<double> depths{2.8284271247461903, 4.242640687119285, 7.0710678118654755};
  double pixel = 0.5;                          // map pixel, d
  double strip = 1.0;                          // central-cut strip width, d
  double slab = 0;                             // 0: a/2 for lattices, 1 d otherwise (slab_for)
  double gaussian_width = 0;                   // maps only: 0 plain binning, else Gaussian w, d
  // True-position profiles (kernels/stress/profiles.hpp): the headline coarse-graining width
  // and the widths every feature is also computed at (docs/analysis.md, "Coarse-graining"),
  // each in (0, L/4], d.
  double profile_width = 0.75;
  std::vector<double> coarse_graining{0.5, 0.75, 1.0};
  CgParams cg;                                 // linear solve
  FireParams fire;                             // nonlinear relaxation (its f_tol as the packing's)
  // Ranges are the parameter table's (workflow/parameters.hpp), checked where the values are
  // read (those relative to L against the packing's box); the kernels guard what they need.

  // The runs' amplitudes: delta_d for an inflation, force for the force sources.
  const std::vector<double>& amplitudes() const { return source == SourceKind::inflation ? delta_d : force; }
  SourceSpec source_spec() const { return {source, radius, axis}; }
};

// The slab thickness the spec asks for: slab if set, else a/2 (a = L/cells, one (001) layer)
// for packings that keep their FCC layers (at most a quarter of the sites removed), else 1 d.
double slab_for(const ResponseSpec& spec, const RelaxedPacking& rp);
// The same for a packing spec (remove set) in a box of side L (the workflow's checks).
double slab_for(const ResponseSpec& spec, const PackingSpec& packing, double L);

// The true-position profiles at one coarse-graining width, rescaled sigma h^2 / F.
struct WidthProfiles {
  double width = 0;                 // w, d
  Profile1D cut;                    // central cut sigma(x), the source's faces pooled (map_faces)
  Profile1D radial;                 // azimuthal profile sigma(r)
};

struct DepthMaps {
  double depth = 0;
  std::array<StressMap, 6> faces;   // +x, -x, +y, -y, +z, -z (all_faces order)
  StressMap mean;                   // pooled map of the source's faces (six-face mean for an inflation)
  Profile1D cut;                    // true-position central cut at profile_width, rescaled
  Profile1D radial;                 // true-position azimuthal profile at profile_width, rescaled
  std::vector<WidthProfiles> widths;  // the same at each coarse_graining width
  double background = 0;            // uniform finite-box background of the pooled faces, k/d (slab_background)
};


struct ResponseRun {
  ResponseMethod method = ResponseMethod::linear;
  double delta_d = 0;                    // the inflation; 0 for the force sources
  double force = 0;                      // F: k_n delta_d / 2 for an inflation (force_scale; Hookean
                                         // k delta_d / 2), the force itself for the force sources
  std::vector<double> displacement;      // 3N, d
  std::vector<SymTensor> stress;         // N, per-particle stress change, k/d
  std::vector<DepthMaps> depths;
  StressMap side;                        // side view, not rescaled
  // Solver figures: CG iterations and relative residual (linear; shared by all delta_d of
  // one packing), or FIRE iterations and max|F| (nonlinear).
  std::size_t iterations = 0;
  double residual = 0;
  double seconds = 0;
  // Contacts broken and made: by the re-relaxation (nonlinear), or those the linear solution
  // would break and make at this delta_d (linear_contact_changes).
  std::size_t contacts_broken = 0, contacts_made = 0;
  double max_displacement = 0;
  PlaneSumRule sum_rule;                 // Delta T through planes against Delta W / L
  // Relative L2 difference of the nonlinear and linear central cuts at this delta_d (worst
  // depth, profile_width); NaN unless both methods ran. With the contact changes it decides
  // the linear regime (stages/ensemble_stage.hpp).
  double linear_difference = NAN;
};

struct ResponseResult {
  SourceKind source_kind = SourceKind::inflation;
  int axis = 2;                       // point, dipole
  std::size_t centre = 0;             // the central source: nearest the box centre, not a rattler
  std::vector<std::size_t> sources;   // the source's particles (Source::particles)
  Vec3 origin;                        // the maps' centre (Source::origin)
  double slab = 0;
  std::vector<ResponseRun> runs;  // methods outer, amplitudes inner
};

// The perturb stage: the source, then per method and amplitude the displacement and
// per-particle stress change (runs without maps). Throws std::invalid_argument for an
// unrelaxed packing or a source that cannot be placed, and ConvergenceError / SolverError
// naming `context` if a solve fails.
ResponseResult perturb_packing(const RelaxedPacking& rp, const ResponseSpec& spec, const std::string& context);
// The stress stage: face maps, the pooled map of the source's equivalent faces (map_faces:
// the six-face mean for an inflation), side views, true-position profiles and backgrounds of
// every run (pooled over the same faces), then linear_difference where both methods ran.
void map_response(ResponseResult& result, const RelaxedPacking& rp, const ResponseSpec& spec);
// perturb_packing, then map_response.
ResponseResult compute_response(const RelaxedPacking& rp, const ResponseSpec& spec, const std::string& context);

}  // namespace gp
