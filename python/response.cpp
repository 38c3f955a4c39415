// Response: linear and nonlinear (the CLI's `respond`: every source it offers), per run the
// displacement (N x 3) and stress change (N x 6, xx yy zz xy xz yz) as NumPy views, contacts
// broken and made, maps and profiles; saving as a response file; export for visualisers.
#include "bindings.hpp"
#include "dicts.hpp"
#include "cli/respond_command.hpp"
#include "io/export_extxyz.hpp"
#include "io/export_lammps_dump.hpp"
#include "io/export_xdmf.hpp"
#include "io/particle_export.hpp"
#include "io/response_file.hpp"
#include "stages/ensemble_stage.hpp"

namespace gp::python {
namespace {

struct Response {
  std::shared_ptr<RelaxedPacking> packing;
  std::string packing_path;  // where it was read from, for the file's provenance and messages
  ResponseSpec spec;
  Baseline baseline = Baseline::global;  // of the features in `depths` (stress.baseline)
  bool relaxed = false;                   // relax=True: `packing` is not the one read from packing_path
  ResponseResult result;
};

py::list depths_list(const ResponseRun& run) {
  static const char* face_names[6] = {"px", "mx", "py", "my", "pz", "mz"};
  py::list out;
  for (const DepthMaps& dm : run.depths) {
    py::dict d, faces;
    d["depth"] = dm.depth;
    d["background"] = dm.background;  // k/d
    d["mean"] = map_dict(dm.mean);
    for (std::size_t f = 0; f < 6; ++f) faces[face_names[f]] = map_dict(dm.faces[f]);
    d["faces"] = faces;
    d["cut"] = profile_dict(dm.cut);
    d["radial"] = profile_dict(dm.radial);
    out.append(d);
  }
  return out;
}

// As `greenpack respond`; relax=True is --relax (a relaxed copy, the given packing stays as it is).
std::shared_ptr<Response> respond(std::shared_ptr<RelaxedPacking> packing, const std::string& packing_path, bool relax,
                                  std::optional<int> threads, const py::kwargs& kwargs) {
  const CommandFlags flags(respond_command, kwargs, "respond");
  auto r = std::make_shared<Response>();
  const Workflow w = cli::respond_workflow(flags.flags(), *packing, packing_path, relax);
  r->packing_path = packing_path;
  r->relaxed = relax;
  r->spec = w.response;
  r->baseline = w.analysis.baseline;
  const ThreadCap cap(threads);
  py::gil_scoped_release unlocked;
  if (relax || w.packing.law != packing->spec.law) {  // a prepared copy; the given packing stays as it is
    RelaxedPacking copy = *packing;
    cli::prepare_packing(copy, w.packing, packing_path, relax);
    packing = std::make_shared<RelaxedPacking>(std::move(copy));
  }
  r->packing = std::move(packing);
  r->result = compute_response(*r->packing, r->spec, packing_path);
  return r;
}

io::ParticleTable table_of(const Response& r, std::size_t run) {
  if (run >= r.result.runs.size())
    throw std::invalid_argument("run " + std::to_string(run) + " asked for, the response has " +
                                std::to_string(r.result.runs.size()));
  return io::particle_table(*r.packing, &r.result.runs[run], r.result.sources, "response run " + std::to_string(run));
}

// The exporters by the names of `greenpack export --format`.
void write_table(const io::ParticleTable& t, const std::string& path, const std::string& format) {
  if (format == "extxyz")
    io::write_extxyz(path, t);
  else if (format == "xdmf")
    io::write_xdmf(path, t);
  else if (format == "lammps-dump")
    io::write_lammps_dump(path, t);
  else
    throw std::invalid_argument("export: format '" + format + "' is not one of extxyz, xdmf, lammps-dump");
}

}  // namespace

void bind_response(py::module_& m) {
  py::class_<ResponseRun>(m, "ResponseRun", "One (method, delta_d) of a response")
      .def_property_readonly("method", [](const ResponseRun& r) { return to_string(r.method); })
      .def_readonly("delta_d", &ResponseRun::delta_d, "source inflation, d")
      .def_readonly("F", &ResponseRun::force, "force scale k delta_d / 2, k d")
      .def_property_readonly(
          "displacement",
          [](py::object self) {
            const auto& r = self.cast<const ResponseRun&>();
            return view(r.displacement.data(), r.stress.size(), 3, self);
          },
          "(N, 3) float64 view: displacement of each particle, d")
      .def_property_readonly(
          "stress",
          [](py::object self) {
            const auto& r = self.cast<const ResponseRun&>();
            return view(r.stress.empty() ? nullptr : r.stress.front().data(), r.stress.size(), 6, self);
          },
          "(N, 6) float64 view: per-particle stress change xx, yy, zz, xy, xz, yz, k/d")
      .def_readonly("iterations", &ResponseRun::iterations)
      .def_readonly("residual", &ResponseRun::residual)
      .def_readonly("contacts_broken", &ResponseRun::contacts_broken)
      .def_readonly("contacts_made", &ResponseRun::contacts_made)
      .def_readonly("max_displacement", &ResponseRun::max_displacement)
      .def_property_readonly(
          "depths", &depths_list,
          "per depth: depth, background (k/d), mean map, faces (px ... mz), cut and radial profiles\n"
          "(sigma h^2 / F)")
      .def_property_readonly("side", [](const ResponseRun& r) { return map_dict(r.side); }, "side view, k/d");

  py::class_<Response, std::shared_ptr<Response>>(m, "Response", "The stress response of one packing")
      .def_property_readonly("source", [](const Response& r) { return r.result.centre; }, "central source index")
      .def_property_readonly("sources", [](const Response& r) { return r.result.sources; }, "inflated particles")
      .def_property_readonly("slab", [](const Response& r) { return r.result.slab; }, "slab thickness used, d")
      .def_property_readonly("packing", [](const Response& r) { return r.packing; })
      .def_property_readonly(
          "runs",
          [](py::object self) {
            auto& r = self.cast<Response&>();
            py::list out;
            for (const ResponseRun& run : r.result.runs)
              out.append(py::cast(&run, py::return_value_policy::reference_internal, self));
            return out;
          },
          "ResponseRun per (method, delta_d), methods outer")
      .def_property_readonly(
          "features",
          [](const Response& r) {
            py::list runs;
            for (const ResponseRun& run : r.result.runs) {
              py::list depths;
              for (const DepthMaps& dm : run.depths)
                depths.append(features_dict(cut_features(dm, dm.cut, run.force, r.baseline)));
              runs.append(depths);
            }
            return runs;
          },
          "per run, per depth: the central cut's features above the baseline (stress.baseline), as\n"
          "`respond` reports them, under results.h5's names: shape, peak_x, peak_height, peak_fwhm,\n"
          "width (W), delta_r_peak, dip_x, dip_height, baseline, axis_distance, note")
      .def(
          "save",
          [](const Response& r, const std::string& path) {
            cli::save_response(path, r.result, r.spec, *r.packing, r.packing_path, r.relaxed);
          },
          py::arg("path"),
          "Writes a response file (greenpack-response/3); after relax=True also the relaxed packing beside\n"
          "it (PATH with .packing.h5), which the response names, as `respond --relax --out` does")
      .def(
          "export",
          [](const Response& r, const std::string& path, const std::string& format, std::size_t run) {
            write_table(table_of(r, run), path, format);
          },
          py::arg("path"), py::arg("format"), py::arg("run") = 0,
          "Writes run `run` for a visualiser: format extxyz, xdmf or lammps-dump (as `greenpack export`)");

  m.def("respond", &respond, py::arg("packing"), py::kw_only(), py::arg("packing_path") = "packing",
        py::arg("relax") = false, py::arg("threads") = py::none(),
        "The stress response of a packing: the keywords are the flags of `greenpack respond`\n"
        "(method='linear'|'nonlinear'|'both', delta_d=[1e-4], radius=0, depths=[...], accuracy=...;\n"
        "source='inflation'|'point'|'dipole' with force=[...] and axis='x'|'y'|'z' for the force\n"
        "sources; law='hooke'|'hertz', the packing's own unless given), same defaults, checks and bits.\n"
        "packing_path names the packing in messages and files; relax=True relaxes (a copy of) the\n"
        "packing to its f_tol, or a tighter f_tol, first (--relax); a law other than the packing's\n"
        "needs an equilibrium of that law, or relax=True.");
  m.def(
      "export",
      [](const std::string& file, const std::string& path, const std::string& format, std::size_t run,
         const std::string& packing) { write_table(io::particle_table_of_file(file, run, packing), path, format); },
      py::arg("file"), py::arg("path"), py::arg("format"), py::arg("run") = 0, py::arg("packing") = "",
      "`greenpack export FILE --format FORMAT --out PATH [--run R] [--packing P]` from Python");
  m.def(
      "export_packing",
      [](const RelaxedPacking& rp, const std::string& path, const std::string& format) {
        write_table(io::particle_table(rp, nullptr, {}, "packing"), path, format);
      },
      py::arg("packing"), py::arg("path"), py::arg("format"), "Writes a Packing for a visualiser");
}

}  // namespace gp::python
