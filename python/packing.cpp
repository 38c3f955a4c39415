// Packings: build (the FCC + vacancy protocol, the CLI's `packing`), load, save, relax any
// positions, and NumPy views of positions (N x 3) and diameters (N) on the C++ arrays.
#include "bindings.hpp"
#include "cli/packing_command.hpp"
#include "io/import_packing.hpp"
#include "kernels/generation/random_packing.hpp"

namespace gp::python {
namespace {

using PackingPtr = std::shared_ptr<RelaxedPacking>;

py::dict stats_dict(const RelaxedPacking& rp) {
  const ContactStats& s = rp.stats;
  py::dict d;
  d["N"] = rp.packing.size();
  d["L"] = rp.packing.box.L;
  d["phi"] = rp.packing.packing_fraction();
  d["contacts"] = s.contacts;
  d["z"] = s.z;
  d["z_nr"] = s.z_nr;
  d["rattlers"] = s.rattlers;
  d["f_av"] = s.f_av;
  d["pressure"] = s.pressure;
  d["delta_z"] = s.z_nr - z_isostatic;
  d["jammed"] = is_jammed(s);
  d["mean_overlap"] = s.mean_overlap;
  d["max_overlap"] = s.max_overlap;
  d["max_force"] = rp.relax.final.max_force;
  d["energy"] = rp.relax.final.energy;
  d["iterations"] = rp.relax.iterations;
  d["lbfgs_steps"] = rp.relax.lbfgs.steps;
  return d;
}

PackingPtr make_packing(std::optional<int> threads, const py::kwargs& kwargs) {
  const CommandFlags flags(packing_command, kwargs, "make_packing");
  const PackingSpec spec = cli::packing_spec(flags.flags());
  const ThreadCap cap(threads);
  py::gil_scoped_release unlocked;
  return std::make_shared<RelaxedPacking>(make_relaxed_packing(spec, cli::packing_context(spec)));
}

// Relaxes any packing in a periodic cube with the settings of `packing` (k, f_tol, max_steps,
// skin, newton_below, lbfgs_below); one that is not from the FCC protocol gets slab 1 d in its maps.
PackingPtr relax_any(Packing p, std::optional<int> threads, const py::kwargs& kwargs, const char* function) {
  for (const char* key : {"cells", "remove", "seed", "phi", "protocol", "particles", "dispersity"})
    if (kwargs.contains(key))
      throw std::invalid_argument(std::string(function) + ": '" + key + "' belongs to make_packing");
  const CommandFlags flags(packing_command, kwargs, function);
  PackingSpec spec = cli::packing_spec(flags.flags());
  io::mark_imported(spec, p);
  const ThreadCap cap(threads);
  py::gil_scoped_release unlocked;
  return std::make_shared<RelaxedPacking>(relax_packing(std::move(p), spec, function));
}

PackingPtr relax(const py::handle& positions, const py::handle& diameters, double L, std::optional<int> threads,
                 const py::kwargs& kwargs) {
  Packing p;
  p.box.L = L;
  p.positions = as_vector(positions, 3, "positions");
  p.diameters = as_vector(diameters, 0, "diameters");
  return relax_any(std::move(p), threads, kwargs, "relax");
}

}  // namespace

void bind_packing(py::module_& m) {
  py::class_<RelaxedPacking, PackingPtr>(m, "Packing",
                                         "A relaxed packing of soft spheres in a periodic cube [0, L)^3 (lengths in d)")
      .def_property_readonly(
          "positions",
          [](py::object self) {
            const auto& rp = self.cast<const RelaxedPacking&>();
            return view(rp.packing.positions.data(), rp.packing.size(), 3, self);
          },
          "(N, 3) float64 view (read-only, no copy): centres in [0, L), d")
      .def_property_readonly(
          "diameters",
          [](py::object self) {
            const auto& rp = self.cast<const RelaxedPacking&>();
            return view(rp.packing.diameters.data(), rp.packing.size(), 0, self);
          },
          "(N,) float64 view (read-only, no copy): diameters, d")
      .def_property_readonly("L", [](const RelaxedPacking& rp) { return rp.packing.box.L; }, "box side, d")
      .def_property_readonly("N", [](const RelaxedPacking& rp) { return rp.packing.size(); })
      .def_property_readonly("k", [](const RelaxedPacking& rp) { return rp.spec.k; }, "spring stiffness")
      .def_property_readonly("stats", &stats_dict,
                             "contacts, z, z_nr, rattlers, f_av (k d), pressure (k/d), delta_z = z_nr - 6, jammed, overlaps (d), max_force (k d), energy, ...")
      .def(
          "save", [](const RelaxedPacking& rp, const std::string& path) { io::write_packing_file(path, rp); },
          py::arg("path"), "Writes a packing file (greenpack-packing/1, atomically)")
      .def("__repr__", [](const RelaxedPacking& rp) {
        return "<greenpack.Packing N=" + std::to_string(rp.packing.size()) + " L=" + std::to_string(rp.packing.box.L) +
               " z=" + std::to_string(rp.stats.z) + ">";
      });

  m.def("make_packing", &make_packing, py::kw_only(), py::arg("threads") = py::none(),
        "Generate, defect and relax one packing: the keywords are the flags of `greenpack packing`\n"
        "(cells=16, phi=0.742, k=1, remove=0, seed=1, f_tol=1e-13, ...; protocol=\"random\" with\n"
        "particles=N, dispersity=\"mono\"|\"bidisperse\"), same defaults, checks and bits.");
  m.def(
      "load_packing",
      [](const std::string& path, bool check) {
        return std::make_shared<RelaxedPacking>(io::read_any_packing(path, {.require_equilibrium = check}));
      },
      py::arg("path"), py::kw_only(), py::arg("require_equilibrium") = true,
      "Reads a packing as `greenpack respond` does: a packing file (greenpack-packing/1), a minimal\n"
      "HDF5 file (/positions, /diameters, attribute L), LAMMPS data (.data, .lmp) or extended XYZ\n"
      "(.xyz, .extxyz). Its forces are recomputed; one out of equilibrium at its f_tol (1e-13 for an\n"
      "imported file) raises FileError unless require_equilibrium=False (then respond(relax=True)).");
  m.def(
      "read_particles",
      [](const std::string& path) {
        const Packing p = io::read_foreign_particles(path);
        py::dict d;
        py::array_t<double> pos({p.size(), std::size_t{3}});
        std::copy(p.positions.begin(), p.positions.end(), pos.mutable_data());
        d["positions"] = pos;
        d["diameters"] = copy_of(p.diameters);
        d["L"] = p.box.L;
        return d;
      },
      py::arg("path"),
      "The particles of a minimal HDF5, LAMMPS data (.data, .lmp) or extended XYZ (.xyz, .extxyz) file,\n"
      "checked: "
      "{'positions': (N, 3) wrapped into [0, L), 'diameters': (N,), 'L'} (docs/FORMAT.md, 'Imports')");
  m.def(
      "import_packing",
      [](const std::string& path, std::optional<int> threads, const py::kwargs& kwargs) {
        return relax_any(io::read_foreign_particles(path), threads, kwargs, "import_packing");
      },
      py::arg("path"), py::kw_only(), py::arg("threads") = py::none(),
      "read_particles, then relax (keywords as relax): a foreign packing ready for respond");
  m.def("relax", &relax, py::arg("positions"), py::arg("diameters"), py::arg("L"), py::kw_only(),
        py::arg("threads") = py::none(),
        "Relax any packing (positions (N, 3) in [0, L), diameters (N,), box side L) with FIRE 2.0;\n"
        "keywords: k, f_tol, max_steps, skin, newton_below, lbfgs_below as in `greenpack packing`.");
}

}  // namespace gp::python
