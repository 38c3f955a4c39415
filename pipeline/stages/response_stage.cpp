#include "stages/response_stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <span>
#include <sstream>
#include <stdexcept>

#include "kernels/core/parallel.hpp"
#include "kernels/response/linear_response.hpp"

namespace gp {

std::string to_string(ResponseMethod m) { return m == ResponseMethod::linear ? "linear" : "nonlinear"; }

double slab_for(const ResponseSpec& spec, const PackingSpec& packing, double L) {
  if (spec.slab > 0) return spec.slab;
  const bool lattice = !packing.random() && 4 * packing.remove <= packing.sites();
  return lattice ? 0.5 * L / packing.cells : 1.0;
}

double slab_for(const ResponseSpec& spec, const RelaxedPacking& rp) { return slab_for(spec, rp.spec, rp.packing.box.L); }

namespace {

// The plane sum rule of a run (load: the source's load offsets at the run's amplitude); a
// residual above sum_rule_tolerance is a broken invariant.
PlaneSumRule checked_sum_rule(const PlaneForces& delta, const PlaneForces& load, const ResponseRun& run, double L,
                              const std::string& where) {
  const PlaneSumRule rule = plane_sum_rule(delta, run.stress, L, run.force, load);
  if (!(rule.max_relative_residual <= sum_rule_tolerance)) {
    std::ostringstream s;
    s << where << ": the plane sum rule is broken: Delta T differs from Delta W / L by "
      << rule.max_relative_residual << " F (tolerance " << sum_rule_tolerance
      << " F); the response is not in equilibrium: tighten perturb.cg_tol or perturb.f_tol";
    throw SolverError(s.str());
  }
  return rule;
}

std::vector<SymTensor> scaled(const std::vector<SymTensor>& t, double s) {
  std::vector<SymTensor> out(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    for (int c = 0; c < 6; ++c) out[i][c] = s * t[i][c];
  return out;
}

PlaneForces scaled(PlaneForces t, double s) {
  for (auto& axis : t.through)
    for (double& v : axis) v *= s;
  return t;
}

// The true-position profiles of every field at one coarse-graining width, rescaled with each
// run's force.
std::vector<WidthProfiles> true_profiles(const StressSample& geometry, StressFields fields,
                                         const std::vector<ResponseRun>& runs, const ResponseSpec& spec,
                                         std::span<const SignedFace> faces, double h, double slab, double width) {
  const ProfileSpec ps{h, slab, spec.strip, width};
  std::vector<Profile1D> cuts = coarse_grained_cuts(geometry, fields, ps, faces);
  std::vector<Profile1D> radials = coarse_grained_radials(geometry, fields, ps, faces);
  std::vector<WidthProfiles> out;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    out.push_back({width, std::move(cuts[r]), std::move(radials[r])});
    rescale(out.back().cut, h, runs[r].force);
    rescale(out.back().radial, h, runs[r].force);
  }
  return out;
}

// The maps, profiles and backgrounds of every run at depth h. The runs share the packing's
// positions (the maps are drawn at the relaxed positions for both methods), so each map and
// profile is made for all runs at once; a width listed twice (the headline profile_width is
// usually one of coarse_graining) is computed once.
void map_depth(std::vector<ResponseRun>& runs, std::size_t k, const StressSample& geometry, StressFields fields,
               const ResponseSpec& spec, std::span<const SignedFace> faces, const MapGrid& grid, double h) {
  for (ResponseRun& run : runs) run.depths[k].depth = h;
  for (std::size_t f = 0; f < 6; ++f) {
    std::vector<StressMap> maps = face_maps(geometry, fields, all_faces[f], h, grid);
    for (std::size_t r = 0; r < runs.size(); ++r) runs[r].depths[k].faces[f] = std::move(maps[r]);
  }
  std::vector<StressMap> pooled = pooled_face_maps(geometry, fields, faces, h, grid);
  for (std::size_t r = 0; r < runs.size(); ++r) runs[r].depths[k].mean = std::move(pooled[r]);
  std::vector<double> widths{spec.profile_width};
  for (double w : spec.coarse_graining)
    if (std::find(widths.begin(), widths.end(), w) == widths.end()) widths.push_back(w);
  std::vector<std::vector<WidthProfiles>> at_width;  // [width][run]
  for (double w : widths) at_width.push_back(true_profiles(geometry, fields, runs, spec, faces, h, grid.slab, w));
  const auto width_index = [&](double w) {
    return static_cast<std::size_t>(std::find(widths.begin(), widths.end(), w) - widths.begin());
  };
  const std::vector<double> backgrounds = slab_backgrounds(geometry, fields, h, grid.slab, faces);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    DepthMaps& d = runs[r].depths[k];
    d.cut = at_width[0][r].cut;
    d.radial = at_width[0][r].radial;
    for (double w : spec.coarse_graining) d.widths.push_back(at_width[width_index(w)][r]);
    d.background = backgrounds[r];
  }
}

// Every run's maps, profiles, backgrounds and side view, the depths and the side view in
// parallel: each writes only its own slots, so the bits do not depend on the thread count, and
// a failure is rethrown in depth order, so the message does not either.
void map_runs(std::vector<ResponseRun>& runs, const Packing& p, const ResponseResult& result, const ResponseSpec& spec) {
  if (runs.empty()) return;
  const StressSample geometry{p.box, p.positions, volume_weights(p.diameters), {}, result.origin};
  std::vector<std::span<const SymTensor>> fields;
  for (const ResponseRun& run : runs) fields.push_back(run.stress);
  const MapGrid grid{spec.pixel, result.slab, spec.gaussian_width};
  const std::vector<SignedFace> faces = map_faces(result.source_kind, result.axis);
  for (ResponseRun& run : runs) run.depths.assign(spec.depths.size(), DepthMaps{});
  std::vector<std::exception_ptr> failed(spec.depths.size() + 1);
  for_each_block(failed.size(), [&](std::size_t k) {
    try {
      if (k < spec.depths.size()) {
        map_depth(runs, k, geometry, fields, spec, faces, grid, spec.depths[k]);
      } else {
        std::vector<StressMap> side = pooled_side_views(geometry, fields, faces, grid);
        for (std::size_t r = 0; r < runs.size(); ++r) runs[r].side = std::move(side[r]);
      }
    } catch (...) {
      failed[k] = std::current_exception();
    }
  });
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}

// sqrt(sum (a - b)^2 / sum b^2) over the points both profiles sample.
double relative_difference(const Profile1D& a, const Profile1D& b) {
  double diff2 = 0, norm2 = 0;
  for (std::size_t k = 0; k < a.value.size() && k < b.value.size(); ++k) {
    if (!(std::isfinite(a.value[k]) && std::isfinite(b.value[k]))) continue;
    diff2 += (a.value[k] - b.value[k]) * (a.value[k] - b.value[k]);
    norm2 += b.value[k] * b.value[k];
  }
  return norm2 > 0 ? std::sqrt(diff2 / norm2) : NAN;
}

// For each amplitude run by both methods (equal F: the force scale is one per source), the
// worst depth's difference of the rescaled central cuts, stored in both runs.
void compare_methods(ResponseResult& result) {
  for (ResponseRun& nl : result.runs) {
    if (nl.method != ResponseMethod::nonlinear) continue;
    for (ResponseRun& lin : result.runs) {
      if (lin.method != ResponseMethod::linear || lin.force != nl.force) continue;
      double worst = 0;
      for (std::size_t k = 0; k < nl.depths.size(); ++k)
        worst = std::max(worst, relative_difference(nl.depths[k].cut, lin.depths[k].cut));
      nl.linear_difference = lin.linear_difference = worst;
    }
  }
}

}  // namespace

ResponseResult perturb_packing(const RelaxedPacking& rp, const ResponseSpec& spec, const std::string& context) {
  const Packing& p = rp.packing;
  if (!(rp.relax.final.max_force < spec.fire.f_tol)) {
    std::ostringstream s;
    s << "the packing is not relaxed: residual max|F| = " << rp.relax.final.max_force
      << " is not below f_tol = " << spec.fire.f_tol;
    throw std::invalid_argument(s.str());
  }
  ResponseResult out;
  const ContactLaw contact = rp.spec.contact_law();
  // One neighbour list and contact network for the source choice and every run.
  const ResponseState state = response_state(p, contact);
  // Rattlers are passed over as sources: they carry no load (docs/response.md).
  const Source source = make_source(p, state, contact, spec.source_spec());
  out.source_kind = source.kind;
  out.axis = source.axis;
  out.centre = source.centre;
  out.sources = source.particles;
  out.origin = source.origin;
  out.slab = slab_for(spec, rp);
  const double scale = force_scale(p, state, contact, source);
  const bool inflation = source.kind == SourceKind::inflation;
  // The plane sum rule's planes, through the central particle's coordinates, and what a
  // constant load adds to their forces at the relaxed positions (per unit amplitude; none for
  // an inflation): the linear runs' offsets.
  const Vec3 planes_through = p.position(source.centre);
  const std::vector<double> offsets = sum_rule_offsets(p.box.L);
  const PlaneForces load_rate = plane_load_offsets(p, source.load, planes_through, offsets);
  for (ResponseMethod method : spec.methods) {
    if (method == ResponseMethod::linear) {
      // One solve serves every amplitude: the response is linear in it.
      const LinearResponse lr = linear_response(p, state, source, contact, spec.cg);
      require_converged(lr.solve, spec.cg, "perturb linear (" + context + ")");
      const PlaneForces t_rate = plane_force_rates(p, state.nlist, contact, lr.displacement_rate,
                                                   source.diameter_rate, state.active(), planes_through, offsets);
      for (double a : spec.amplitudes()) {
        ResponseRun run;
        run.method = method;
        run.delta_d = inflation ? a : 0.0;
        run.force = scale * a;
        run.displacement = lr.displacement_rate;
        for (double& x : run.displacement) x *= a;
        run.stress = scaled(lr.stress_rate, a);
        run.iterations = lr.solve.iterations;
        run.residual = lr.solve.rel_residual;
        run.seconds = lr.solve.seconds;
        for (std::size_t i = 0; i < p.size(); ++i)
          run.max_displacement = std::max(run.max_displacement, norm(load3(run.displacement, i)));
        const ContactChanges predicted = linear_contact_changes(p, state.nlist, contact, lr.displacement_rate,
                                                                source.diameter_rate, state.active(), a);
        run.contacts_broken = predicted.broken;
        run.contacts_made = predicted.made;
        run.sum_rule = checked_sum_rule(scaled(t_rate, a), scaled(load_rate, a), run, p.box.L,
                                        "perturb linear (" + context + ")");
        out.runs.push_back(std::move(run));
      }
    } else {
      for (double a : spec.amplitudes()) {
        NonlinearResponse nl = nonlinear_response(p, state, source, a, contact, spec.fire);
        std::ostringstream where;
        where << "perturb nonlinear (" << context << ", " << (inflation ? "delta_d " : "force ") << a << ")";
        require_converged(nl.relax, spec.fire, where.str());
        ResponseRun run;
        run.method = method;
        run.delta_d = inflation ? a : 0.0;
        run.force = scale * a;
        run.displacement = std::move(nl.displacement);
        run.stress = std::move(nl.stress_change);
        run.iterations = nl.relax.iterations;
        run.residual = nl.relax.final.max_force;
        run.seconds = nl.relax.seconds;
        run.contacts_broken = nl.changes.broken;
        run.contacts_made = nl.changes.made;
        run.max_displacement = nl.max_displacement;
        NeighbourList after(contact_list_skin);
        after.build(nl.final);
        const PlaneForces t = plane_force_change(p, state.nlist, nl.final, after, contact, planes_through, offsets);
        // The load's offsets at the final positions, whose planes T(final) was taken through.
        const PlaneForces load = scaled(plane_load_offsets(nl.final, source.load, planes_through, offsets), a);
        run.sum_rule = checked_sum_rule(t, load, run, p.box.L, where.str());
        out.runs.push_back(std::move(run));
      }
    }
  }
  return out;
}

void map_response(ResponseResult& result, const RelaxedPacking& rp, const ResponseSpec& spec) {
  map_runs(result.runs, rp.packing, result, spec);
  compare_methods(result);
}

ResponseResult compute_response(const RelaxedPacking& rp, const ResponseSpec& spec, const std::string& context) {
  ResponseResult result = perturb_packing(rp, spec, context);
  map_response(result, rp, spec);
  return result;
}

}  // namespace gp
