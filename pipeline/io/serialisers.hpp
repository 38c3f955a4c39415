#pragma once
// One serialiser per result type shared by every greenpack file (docs/FORMAT.md, "Common
// layouts"): the stage cache's response files and results.h5 write a stress map and a profile
// the same way, and read them with the same checks. Readers throw FileError naming the file,
// the group and the missing or malformed item.
#include <H5Cpp.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/profile.hpp"
#include "io/hdf5_file.hpp"
#include "kernels/stress/profiles.hpp"
#include "kernels/stress/stress_maps.hpp"

namespace gp::io {

// ---- building blocks -------------------------------------------------------------------

// The child group `name` of g.
H5::Group child(const H5::Group& g, const std::string& name);
// Units: every writer records them (io/hdf5_file.hpp); counts, flags and text have unit "1".

// Non-negative integer attributes (counts, sizes).
void set_count(H5::Group& g, const std::string& name, std::size_t v);
std::size_t get_count(const H5::Group& g, const std::string& name);
// 0/1 int64 attributes.
void set_flag(H5::Group& g, const std::string& name, bool v);
bool get_flag(const H5::Group& g, const std::string& name);
// 1-D float64 datasets (write_matrix with one column).
void write_vector(H5::Group& g, const std::string& name, const std::vector<double>& v, const std::string& unit);
std::vector<double> read_vector(const H5::Group& g, const std::string& name);
// 1-D int64 datasets of counts.
void write_ints(H5::Group& g, const std::string& name, const std::vector<std::int64_t>& v);
std::vector<std::int64_t> read_ints(const H5::Group& g, const std::string& name);
// 1-D datasets of variable-length UTF-8 strings (h5py reads a list of str).
void write_strings(H5::Group& g, const std::string& name, const std::vector<std::string>& v);
std::vector<std::string> read_strings(const H5::Group& g, const std::string& name);
// A scalar variable-length UTF-8 string dataset, for text beyond the 64 KiB attribute limit.
void write_text(H5::Group& g, const std::string& name, const std::string& text);
std::string read_text(const H5::Group& g, const std::string& name);

// ---- result types ----------------------------------------------------------------------

// A stress map: group `name` with attributes nu, nv, pixel, first_u, first_v, u_min, v_min and
// datasets value, weight and error (nv x nu; weight and error only when not empty; an empty
// map stores no datasets). `error` is the ensemble's standard error (results.h5). Values and
// errors in k/d, weights in d^3.
void write_map(H5::Group& parent, const std::string& name, const StressMap& m,
               const std::vector<double>* error = nullptr);
StressMap read_map(const H5::Group& parent, const std::string& name, std::vector<double>* error = nullptr);

// A profile: group `name` with datasets x, value, and weight or error when present (equal
// lengths). A realisation's profile (Profile1D) has weights; an ensemble mean
// (analysis::Profile) has errors when there are at least two realisations. x in d, weights in
// d^2, values and errors rescaled (sigma h^2 / F, unit 1).
void write_profile(H5::Group& parent, const std::string& name, const Profile1D& p);
void write_profile(H5::Group& parent, const std::string& name, const analysis::Profile& p);
// A realisation's profile: FileError unless it has its weights.
Profile1D read_realisation_profile(const H5::Group& parent, const std::string& name);
analysis::Profile read_mean_profile(const H5::Group& parent, const std::string& name);

}  // namespace gp::io
