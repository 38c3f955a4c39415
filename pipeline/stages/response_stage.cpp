#include "stages/response_stage.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "kernels/response/linear_response.hpp"

namespace gp {

std::string to_string(ResponseMethod m) { return m == ResponseMethod::linear ? "linear" : "nonlinear"; }

double slab_for(const ResponseSpec& spec, const RelaxedPacking& rp) {
  if (spec.slab > 0) return spec.slab;
  const bool lattice = 4 * rp.spec.remove <= rp.spec.sites();
  return lattice ? 0.5 * rp.packing.box.L / rp.spec.cells : 1.0;
}

namespace {

std::vector<SymTensor> scaled(const std::vector<SymTensor>& t, double s) {
  std::vector<SymTensor> out(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    for (int c = 0; c < 6; ++c) out[i][c] = s * t[i][c];
  return out;
}

void map_run(ResponseRun& run, const Packing& p, const ResponseResult& result, const ResponseSpec& spec) {
  const StressSample sample{p.box, p.positions, volume_weights(p.diameters), run.stress, result.origin};
  const MapGrid grid{spec.pixel, result.slab, spec.gaussian_width};
  const std::vector<SignedFace> faces = map_faces(result.source_kind, result.axis);
  for (double h : spec.depths) {
    DepthMaps d;
    d.depth = h;
    for (std::size_t f = 0; f < 6; ++f) d.faces[f] = face_map(sample, all_faces[f], h, grid);
    d.mean = pooled_face_map(sample, faces, h, grid);
    d.cut = central_cut(d.mean, spec.strip);
    rescale(d.cut, h, run.force);
    d.radial = azimuthal_mean(d.mean, spec.radial_bin);
    rescale(d.radial, h, run.force);
    run.depths.push_back(std::move(d));
  }
  run.side = pooled_side_view(sample, faces, grid);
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
  for (ResponseMethod method : spec.methods) {
    if (method == ResponseMethod::linear) {
      // One solve serves every amplitude: the response is linear in it.
      const LinearResponse lr = linear_response(p, state, source, contact, spec.cg);
      require_converged(lr.solve, spec.cg, "perturb linear (" + context + ")");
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
        out.runs.push_back(std::move(run));
      }
    }
  }
  return out;
}

void map_response(ResponseResult& result, const RelaxedPacking& rp, const ResponseSpec& spec) {
  for (ResponseRun& run : result.runs) map_run(run, rp.packing, result, spec);
}

ResponseResult compute_response(const RelaxedPacking& rp, const ResponseSpec& spec, const std::string& context) {
  ResponseResult result = perturb_packing(rp, spec, context);
  map_response(result, rp, spec);
  return result;
}

}  // namespace gp
