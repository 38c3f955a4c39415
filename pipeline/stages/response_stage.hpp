#pragma once
// The perturb and stress stages: inflate the source, compute the response by the exact
// linear solve and/or the paper's nonlinear re-relaxation, and map the stress change on the
// face planes at each depth (docs/protocol.md "Perturb", "Stress", "Profiles").
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "kernels/minimise/conjugate_gradient.hpp"
#include "kernels/stress/plane_sum_rule.hpp"
#include "kernels/stress/profiles.hpp"
#include "kernels/stress/stress_maps.hpp"
#include "stages/packing_stages.hpp"

namespace gp {

enum class ResponseMethod { linear, nonlinear };
std::string to_string(ResponseMethod m);

struct ResponseSpec {
  std::vector<double> delta_d{1e-4};           // source inflations, d
  std::vector<ResponseMethod> methods{ResponseMethod::linear};
  double radius = 0;                           // 0: the single central particle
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
};

// The slab thickness the spec asks for: slab if set, else a/2 (a = L/cells, one (001) layer)
// for packings that keep their FCC layers (at most a quarter of the sites removed), else 1 d.
double slab_for(const ResponseSpec& spec, const RelaxedPacking& rp);
// The same for a packing spec (remove set) in a box of side L (the workflow's checks).
double slab_for(const ResponseSpec& spec, const PackingSpec& packing, double L);

// The true-position profiles at one coarse-graining width, rescaled sigma h^2 / F.
struct WidthProfiles {
  double width = 0;                 // w, d
  Profile1D cut;                    // central cut sigma(x), six faces pooled
  Profile1D radial;                 // azimuthal profile sigma(r)
};

struct DepthMaps {
  double depth = 0;
  std::array<StressMap, 6> faces;   // +x, -x, +y, -y, +z, -z (all_faces order)
  StressMap mean;                   // six-face mean
  Profile1D cut;                    // true-position central cut at profile_width, rescaled
  Profile1D radial;                 // true-position azimuthal profile at profile_width, rescaled
  std::vector<WidthProfiles> widths;  // the same at each coarse_graining width
  double background = 0;            // uniform finite-box background, k/d (slab_background)
};


struct ResponseRun {
  ResponseMethod method = ResponseMethod::linear;
  double delta_d = 0;
  double force = 0;                      // F = k delta_d / 2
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
  std::size_t centre = 0;             // the central source: nearest the box centre, not a rattler
  std::vector<std::size_t> sources;   // all inflated particles (radius option), ascending
  double slab = 0;
  std::vector<ResponseRun> runs;  // methods outer, delta_d inner
};

// The perturb stage: sources, then per method and delta_d the displacement and per-particle
// stress change (runs without maps). Throws std::invalid_argument for an unrelaxed packing, and ConvergenceError / SolverError naming `context` if a solve fails.
ResponseResult perturb_packing(const RelaxedPacking& rp, const ResponseSpec& spec, const std::string& context);
// The stress stage: face maps, six-face means, side views, true-position profiles and
// backgrounds of every run, then linear_difference where both methods ran.
void map_response(ResponseResult& result, const RelaxedPacking& rp, const ResponseSpec& spec);
// perturb_packing, then map_response.
ResponseResult compute_response(const RelaxedPacking& rp, const ResponseSpec& spec, const std::string& context);

}  // namespace gp
