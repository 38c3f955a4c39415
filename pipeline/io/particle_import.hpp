#pragma once
// What every importer of a foreign packing file shares (import_lammps_data.*, import_extxyz.*):
// the checks on the particles it read, with messages naming the file and line.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "kernels/core/packing.hpp"

namespace gp::io {

// Lengths of an imported file are taken to be in d (the undeformed diameter of the protocol).
struct ImportedParticle {
  double x = 0, y = 0, z = 0;  // box coordinates, origin at the box's lower corner
  double diameter = 1;
  std::size_t line = 0;        // where it was read: a line of a text file, or a row (from 1) of a dataset
};

// How messages name a particle's place: "file:7: " for text files, "file: row 7: " for rows of
// an HDF5 dataset.
enum class Place { line, row };

// The packing of `particles` in a periodic cube of side L: each coordinate wrapped into [0, L),
// then checked: finite numbers, positive finite diameters, no two centres at the same point,
// and the box large enough for a unique minimum image (L > 2 max d). FileError "file:line: ..."
// for the first particle that breaks one ("file: row r: ..." with Place::row).
Packing imported_packing(const std::filesystem::path& file, double L, const std::vector<ImportedParticle>& particles,
                         Place place = Place::line);

// "file:line: " for messages.
std::string at_line(const std::filesystem::path& file, std::size_t line);

}  // namespace gp::io
