#pragma once
// Thin helpers over the HDF5 C++ API shared by every greenpack file: attributes and datasets
// of doubles, integers and strings, atomic writes, and errors that name the file and the
// object instead of HDF5's stack dump.
//
// Integrity: files are written in the HDF5 1.8 format, whose metadata (object headers with
// their attributes, B-trees, heaps, the superblock) carry checksums, and every non-empty
// dataset of numbers is chunked with HDF5's Fletcher32 filter, so a flipped bit in a stored
// number or attribute makes the read fail (FileError) instead of returning another value.
#include <H5Cpp.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/file_errors.hpp"

namespace gp::io {

// The bytes of the HDF5 file that `write` fills, built in memory (HDF5's core driver, so HDF5
// itself never writes to a disk, which it cannot do safely when the disk is full). A failure
// of HDF5 is a WriteError naming `path`, the file the bytes are for; an exception from `write`
// propagates unchanged.
std::string hdf5_image(const std::filesystem::path& path, const std::function<void(H5::H5File&)>& write);
// HDF5 1.10's H5Fget_file_image clears the superblock's status flags in the image it returns
// but keeps the checksum computed with them set, so the image would not open ("incorrect
// metadata checksum"). This recomputes it (for superblock versions 2 and 3; others have
// none); hdf5_image calls it. Idempotent, and a no-op on a correct image.
void restore_superblock_checksum(std::string& image);
// Writes `path` atomically: hdf5_image, then write_file_atomically (atomic_file.hpp), so the
// old file survives any failure, which is a WriteError naming the path and the reason.
void write_atomically(const std::filesystem::path& path, const std::function<void(H5::H5File&)>& write);

// Opens an existing greenpack HDF5 file read-only; FileError if missing, not a regular file,
// not HDF5 or damaged.
H5::H5File open_for_reading(const std::filesystem::path& path);

// Turns HDF5's automatic error printing off for the calling thread. HDF5's error stacks are
// per thread, so every thread that calls HDF5 needs it once; the entry points above call it.
void silence_hdf5_on_this_thread();

// The innermost message of the calling thread's HDF5 error stack (e.g. "data error detected
// by Fletcher32 checksum"), else the exception's own. Call it before any other HDF5 call.
std::string hdf5_error_text(const H5::Exception& e);

// Attributes on a group. Readers throw FileError naming file, group and attribute.
void set_attr(H5::Group& g, const std::string& name, double value);
void set_attr(H5::Group& g, const std::string& name, std::int64_t value);
void set_attr(H5::Group& g, const std::string& name, const std::string& value);
double get_double(const H5::Group& g, const std::string& name);
std::int64_t get_int(const H5::Group& g, const std::string& name);
std::string get_string(const H5::Group& g, const std::string& name);
bool has_attr(const H5::Group& g, const std::string& name);
// True if `name` in g leads to a group: false if it is missing, a dataset, or a dangling link.
bool has_group(const H5::Group& g, const std::string& name);

// Creation properties of a dataset of `rank` (1 or 2) and `dims` whose elements have
// `element_bytes` bytes: chunked (chunks of at most 1 MiB) with the Fletcher32 checksum, or the
// defaults for an empty dataset (HDF5 cannot chunk it, and it holds nothing to check).
H5::DSetCreatPropList checked_layout(int rank, const hsize_t* dims, std::size_t element_bytes);

// Row-major float64 datasets of shape rows x cols (cols = 1 writes a 1-D dataset).
void write_matrix(H5::Group& g, const std::string& name, const std::vector<double>& data,
                  std::size_t rows, std::size_t cols);
// Reads a float64 dataset and checks its shape; expected_cols = 1 accepts 1-D. FileError on a
// mismatch, on another type (float32 included: it would not round-trip) and on a failed checksum.
std::vector<double> read_matrix(const H5::Group& g, const std::string& name, std::size_t expected_cols,
                                std::size_t* rows_out);

// "file.h5:/group" for messages.
std::string where(const H5::Group& g);

}  // namespace gp::io
