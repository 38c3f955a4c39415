#include "io/packing_file.hpp"

#include <cmath>

#include "greenpack/version.hpp"
#include "io/hdf5_file.hpp"
#include "io/packing_checks.hpp"
#include "io/parameter_record.hpp"

namespace gp::io {
namespace {

using i64 = std::int64_t;

void write_spec(H5::Group& g, const PackingSpec& s) {
  Workflow w;
  w.packing = s;
  write_parameter_record(g, Stage::packing, w);
}

PackingSpec read_spec(const H5::Group& g) {
  Workflow w;
  // Files written before the Newton finish were relaxed by FIRE alone.
  w.packing.fire.newton.start_below = 0.0;
  read_parameter_record(g, Stage::packing, w,
                        {"cells", "phi", "k", "removed", "seed", "f_tol", "max_steps", "dt_start", "dt_max", "dt_min", "skin"});
  return w.packing;
}

}  // namespace

void write_packing_file(const std::filesystem::path& path, const RelaxedPacking& rp) {
  write_atomically(path, [&](H5::H5File& file) {
    H5::Group g = file.createGroup("/packing");
    const std::size_t n = rp.packing.size();
    write_matrix(g, "positions", rp.packing.positions, n, 3, "d");
    write_matrix(g, "diameters", rp.packing.diameters, n, 1, "d");
    set_attr(g, "format", std::string(packing_format));
    set_attr(g, "version", std::string(version_string));
    set_attr(g, "L", rp.packing.box.L, "d");
    set_attr(g, "N", static_cast<i64>(n), "1");
    write_spec(g, rp.spec);
    set_attr(g, "residual", rp.relax.final.max_force, "k d");
    set_attr(g, "energy", rp.relax.final.energy, "k d^2");
    set_attr(g, "iterations", static_cast<i64>(rp.relax.iterations), "1");
    set_attr(g, "force_evals", static_cast<i64>(rp.relax.force_evals), "1");
    set_attr(g, "lbfgs_steps", static_cast<i64>(rp.relax.lbfgs.steps), "1");
    set_attr(g, "newton_steps", static_cast<i64>(rp.relax.newton.steps), "1");
    set_attr(g, "cg_iterations", static_cast<i64>(rp.relax.newton.cg_iterations), "1");
    set_attr(g, "relax_seconds", rp.relax.seconds, "s");
    set_attr(g, "contacts", static_cast<i64>(rp.stats.contacts), "1");
    set_attr(g, "z", rp.stats.z, "1");
    set_attr(g, "z_nr", rp.stats.z_nr, "1");
    set_attr(g, "rattlers", static_cast<i64>(rp.stats.rattlers), "1");
    set_attr(g, "f_av", rp.stats.f_av, "k d");
    set_attr(g, "mean_overlap", rp.stats.mean_overlap, "d");
    set_attr(g, "max_overlap", rp.stats.max_overlap, "d");
    set_attr(g, "pressure", rp.stats.pressure, "k/d");
  });
}

RelaxedPacking read_packing_file(const std::filesystem::path& path, const PackingReadOptions& options) {
  H5::H5File file = open_for_reading(path);
  try {
    // A dangling link or a dataset named "packing" is not a packing group.
    if (!has_group(file, "packing"))
      throw FileError(path.string() + ": no /packing group (not a packing file)");
    const H5::Group g = file.openGroup("packing");
    if (get_string(g, "format") != packing_format)
      throw FileError(where(g) + ": format '" + get_string(g, "format") + "' is not " + packing_format);
    RelaxedPacking rp;
    rp.spec = read_spec(g);
    try {
      rp.spec.contact_law();
    } catch (const std::invalid_argument& e) {
      throw FileError(where(g) + ": attribute 'law': " + e.what());
    }
    rp.packing.box.L = get_double(g, "L");
    std::size_t rows = 0, drows = 0;
    rp.packing.positions = read_matrix(g, "positions", 3, &rows);
    rp.packing.diameters = read_matrix(g, "diameters", 1, &drows);
    if (rows != drows || static_cast<i64>(rows) != get_int(g, "N"))
      throw FileError(where(g) + ": positions, diameters and N disagree on the particle count");
    // The recorded parameters the checks below use: the forces (k, skin) and the equilibrium
    // test (f_tol). A NaN or negative k would otherwise read as "not rigid" or "not relaxed".
    Workflow parameters;
    parameters.packing = rp.spec;
    for (const char* name : {"packing.k", "relax.f_tol", "relax.skin"}) {
      const ParameterSpec& p = *find_parameter(name);
      const std::optional<RangeProblem> bad = range_problem(p, p.get(parameters), {});
      if (bad) throw FileError(where(g) + ": " + std::string(p.attribute) + bad->element + ": " + bad->problem);
    }
    try {
      validate(rp.packing);
    } catch (const std::invalid_argument& e) {
      throw FileError(where(g) + ": " + e.what());
    }
    rp.relax.status = FireStatus::converged;
    const double recorded = get_double(g, "residual");
    rp.relax.final.energy = get_double(g, "energy");
    rp.relax.iterations = static_cast<std::size_t>(get_int(g, "iterations"));
    rp.relax.force_evals = static_cast<std::size_t>(get_int(g, "force_evals"));
    // Files written before the L-BFGS descent: FIRE alone, no L-BFGS steps.
    if (has_attr(g, "lbfgs_steps")) rp.relax.lbfgs.steps = static_cast<std::size_t>(get_int(g, "lbfgs_steps"));
    if (has_attr(g, "newton_steps")) {
      rp.relax.newton.steps = static_cast<std::size_t>(get_int(g, "newton_steps"));
      rp.relax.newton.cg_iterations = static_cast<std::size_t>(get_int(g, "cg_iterations"));
    }
    rp.relax.seconds = get_double(g, "relax_seconds");
    rp.stats.particles = rows;
    rp.stats.contacts = static_cast<std::size_t>(get_int(g, "contacts"));
    rp.stats.z = get_double(g, "z");
    rp.stats.z_nr = get_double(g, "z_nr");
    rp.stats.rattlers = static_cast<std::size_t>(get_int(g, "rattlers"));
    rp.stats.f_av = get_double(g, "f_av");
    rp.stats.mean_overlap = get_double(g, "mean_overlap");
    rp.stats.max_overlap = get_double(g, "max_overlap");
    // Files written before the pressure was recorded: not known (NaN), never a zero.
    rp.stats.pressure = has_attr(g, "pressure") ? get_double(g, "pressure") : std::nan("");
    rp.relax.final.max_force = measure_residual(rp, path.string());
    if (options.require_equilibrium) require_equilibrium(rp, recorded, path.string());
    return rp;
  } catch (const H5::Exception& e) {
    throw FileError(path.string() + ": malformed packing file: " + hdf5_error_text(e));
  }
}

}  // namespace gp::io
