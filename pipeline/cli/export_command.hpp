#pragma once
// `greenpack export`: a packing or response file as a particle file that OVITO, ParaView or
// LAMMPS reads (extended XYZ, XDMF + HDF5, LAMMPS dump; docs/FORMAT.md "Exports").
#include <CLI/CLI.hpp>

namespace gp::cli {

void add_export_command(CLI::App& app);

}  // namespace gp::cli
