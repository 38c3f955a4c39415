#include "io/import_packing.hpp"

#include <cmath>
#include <vector>

#include "io/hdf5_file.hpp"
#include "io/import_extxyz.hpp"
#include "io/import_lammps_data.hpp"
#include "io/packing_checks.hpp"
#include "io/particle_import.hpp"
#include "kernels/interaction/contacts.hpp"
#include "kernels/interaction/forces.hpp"
#include "workflow/accuracy.hpp"
#include "workflow/parameters.hpp"
#include "workflow/workflow.hpp"

namespace gp::io {
namespace {

// Missing, a directory, a FIFO (whose reading would block) or a device: refused before reading.
void require_regular_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) throw FileError(path.string() + ": no such file");
  if (!std::filesystem::is_regular_file(st)) throw FileError(path.string() + ": not a regular file");
}

bool is_hdf5(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  silence_hdf5_on_this_thread();
  try {
    return H5::H5File::isHdf5(path.string());
  } catch (const H5::Exception&) {
    return false;  // unreadable: the text readers say why
  }
}

// The minimal HDF5 packing: /positions, /diameters and the root attribute L.
Packing read_minimal_hdf5(const std::filesystem::path& path) {
  H5::H5File file = open_for_reading(path);
  try {
    const H5::Group root = file.openGroup("/");
    for (const char* name : {"positions", "diameters"})
      if (!file.nameExists(name) || file.childObjType(name) != H5O_TYPE_DATASET)
        throw FileError(path.string() + ": no dataset /" + name +
                        " (a packing file from elsewhere needs /positions (N x 3), /diameters (N) and the attribute L)");
    if (!has_attr(root, "L"))
      throw FileError(path.string() + ": no attribute L on / (the side of the periodic cube, d)");
    const double L = get_double(root, "L");
    std::size_t rows = 0, drows = 0;
    const std::vector<double> positions = read_matrix(root, "positions", 3, &rows);
    const std::vector<double> diameters = read_matrix(root, "diameters", 1, &drows);
    if (rows != drows)
      throw FileError(path.string() + ": /positions has " + std::to_string(rows) + " rows, /diameters " +
                      std::to_string(drows));
    std::vector<ImportedParticle> particles(rows);
    for (std::size_t i = 0; i < rows; ++i)
      particles[i] = {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2], diameters[i], i + 1};
    return imported_packing(path, L, particles, Place::row);
  } catch (const H5::Exception& e) {
    throw FileError(path.string() + ": malformed HDF5 packing: " + hdf5_error_text(e));
  }
}

}  // namespace

PackingSpec imported_spec(const Packing& packing) {
  Workflow w;
  const AccuracyPreset preset = *accuracy_preset(w.accuracy);
  for (const ParameterSpec& p : parameters())
    if (p.stage == Stage::packing && p.fallback.kind == ParameterDefault::Kind::preset) p.set(w, default_value(p, preset));
  mark_imported(w.packing, packing);
  return w.packing;
}

void mark_imported(PackingSpec& spec, const Packing& packing) {
  spec.cells = 1;
  spec.remove = spec.sites();
  spec.seed = 0;
  spec.phi = packing.packing_fraction();
}

bool is_greenpack_file(const std::filesystem::path& path, const char* group) {
  return is_hdf5(path) && has_group(open_for_reading(path), group);
}

bool is_imported(const PackingSpec& spec) { return spec.cells == 1 && spec.remove == spec.sites(); }

Packing read_foreign_particles(const std::filesystem::path& path) {
  require_regular_file(path);
  if (is_hdf5(path)) {
    const H5::H5File file = open_for_reading(path);
    if (file.nameExists("packing") || file.nameExists("response"))
      throw FileError(path.string() + ": a greenpack file, not a packing from elsewhere");
    return read_minimal_hdf5(path);
  }
  const std::string ext = path.extension().string();
  if (ext == ".h5" || ext == ".hdf5") open_for_reading(path);  // names why it is no HDF5 file (missing, ...)
  if (ext == ".data" || ext == ".lmp") return read_lammps_data(path);
  if (ext == ".xyz" || ext == ".extxyz") return read_extxyz(path);
  throw FileError(path.string() +
                  ": not a packing file greenpack reads (HDF5: a greenpack packing file or /positions, /diameters "
                  "and L; text: LAMMPS data .data, .lmp or extended XYZ .xyz, .extxyz)");
}

RelaxedPacking read_any_packing(const std::filesystem::path& path, const PackingReadOptions& options) {
  require_regular_file(path);
  // Anything named /packing, even a dataset or a dangling link, is read (and refused) as a
  // packing file, which says what is wrong with it.
  if (is_hdf5(path) && open_for_reading(path).nameExists("packing")) return read_packing_file(path, options);
  RelaxedPacking rp;
  rp.packing = read_foreign_particles(path);
  rp.spec = imported_spec(rp.packing);
  measure_state(rp, path.string());
  if (options.require_equilibrium) require_equilibrium(rp, std::nullopt, path.string());
  return rp;
}

void measure_state(RelaxedPacking& rp, const std::string& where) {
  rp.relax.final.max_force = measure_residual(rp, where);  // also refuses coincident centres
  NeighbourList nlist(rp.spec.fire.skin);
  nlist.build(rp.packing);
  const ContactLaw contact = rp.spec.contact_law();
  std::vector<double> forces(rp.packing.positions.size());
  rp.relax.final.energy = compute_forces(rp.packing, nlist, contact, forces).energy;
  rp.stats = contact_statistics(rp.packing, nlist, contact);
}

void use_contact_law(RelaxedPacking& rp, const std::string& law, bool check_equilibrium, const std::string& where) {
  if (law == rp.spec.law) return;
  const std::string with_law = where + " (with the contact law " + law + ", not its own " + rp.spec.law + ")";
  rp.spec.law = law;
  try {
    rp.spec.contact_law();
  } catch (const std::invalid_argument& e) {
    throw FileError(with_law + ": " + e.what());
  }
  measure_state(rp, with_law);
  if (check_equilibrium) require_equilibrium(rp, std::nullopt, with_law);
}

}  // namespace gp::io
