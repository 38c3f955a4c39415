#pragma once
// XDMF 3 (read by ParaView and VisIt): an XML file describing the particles as a Polyvertex grid
// whose data sit in an HDF5 file beside it. Format: docs/FORMAT.md "Exports".
#include <filesystem>

#include "io/particle_export.hpp"

namespace gp::io {

// The HDF5 file that holds the data of the XDMF file `xdmf`: NAME.xdmf -> NAME.particles.h5
// beside it (never NAME.h5, which is often the file the export was made from).
std::filesystem::path xdmf_data_path(const std::filesystem::path& xdmf);

// Writes `xdmf` and xdmf_data_path(xdmf), both atomically (the data first). The HDF5 file holds
// group /particles with one float64 dataset per field (N or N x width), each with a UTF-8
// `unit` and `columns` attribute; the XML refers to it by its file name alone, so the two
// files move together. Position is the geometry, displacement a Vector, every other column a
// Scalar attribute (the six stress components one by one, sxx ... syz, so no reader has to
// guess a tensor's component order).
void write_xdmf(const std::filesystem::path& xdmf, const ParticleTable& table);

}  // namespace gp::io
