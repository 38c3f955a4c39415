#pragma once
// One door for every packing file greenpack reads as the input of a response (`respond`,
// `export`, the Python module): a greenpack packing file, or a packing from elsewhere
// (docs/FORMAT.md, "Imports"):
// - a minimal HDF5 file: root datasets positions (N x 3, float64, d) and diameters (N or N x 1,
//   float64, d) and the root attribute L (float64, the periodic cube's side, d), nothing else;
// - a LAMMPS data file (.data, .lmp; import_lammps_data.hpp);
// - extended XYZ (.xyz, .extxyz; import_extxyz.hpp).
// HDF5 files are told by their signature, text files by their extension.
#include <filesystem>
#include <string>

#include "io/packing_file.hpp"

namespace gp::io {

// The packing parameters an imported packing is given: every packing default (k = 1, f_tol,
// skin, ... of workflows/README.md; the preset's where the preset decides), phi its measured
// packing fraction, and cells = 1 with all 4 sites "removed", which marks it as no lattice
// (so its maps use slab = 1 d, slab_for).
PackingSpec imported_spec(const Packing& packing);
// The marks alone, on parameters chosen otherwise (Python's relax: k, f_tol, ... as keywords).
void mark_imported(PackingSpec& spec, const Packing& packing);

// True if `path` is an HDF5 file with the group `group` ("packing", "response") at its root.
bool is_greenpack_file(const std::filesystem::path& path, const char* group);

// True for a packing that imported_spec marked as not from the FCC protocol.
bool is_imported(const PackingSpec& spec);

// The positions, diameters and box of a file that is not a greenpack packing file, checked
// (finite, positive diameters below L/2, no coincident centres); FileError naming the file and
// the line (text) or row (HDF5) at fault. A greenpack packing file is refused here: it is read
// by read_any_packing.
Packing read_foreign_particles(const std::filesystem::path& path);

// Any of the files above as a relaxed packing: a greenpack packing file by read_packing_file,
// a foreign one with imported_spec, its forces and contact statistics measured as stored.
// With options.require_equilibrium (the default), a packing whose max|F| is not below its
// f_tol is refused (FileError): the caller relaxes it on request (respond --relax).
RelaxedPacking read_any_packing(const std::filesystem::path& path, const PackingReadOptions& options = {});

// The state of a packing measured with its own spec (k, law, skin): rp.relax.final's max|F| and
// energy, and the contact statistics. FileError naming `where` for coincident centres.
void measure_state(RelaxedPacking& rp, const std::string& where);

// The packing under the contact law `law` (packing.law: `respond --law`, the module's
// respond(law=...)) instead of its own (the recorded one, hooke for a foreign file): nothing if
// they agree, else its state measured again with that law and, with `check_equilibrium`, refused
// (FileError, "not in equilibrium") unless max|F| is below its f_tol: an equilibrium of one law
// is not one of another (respond --relax relaxes it instead).
void use_contact_law(RelaxedPacking& rp, const std::string& law, bool check_equilibrium, const std::string& where);

}  // namespace gp::io
