#pragma once
// The errors of greenpack's file handling, one type per exit status (docs/exit-codes.md).
// Every message starts with the path it concerns.
#include <stdexcept>

namespace gp::io {

// An input file that cannot be used: missing, not a regular file, not HDF5, foreign, damaged,
// malformed, or holding values that fail their checks. Bad input: exit 2.
struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A stage file (run/stage_cache.hpp) that is intact but was stored for other parameters: the
// key recomputed from its parameter record is not the key it was looked up under.
struct CacheMismatch : FileError {
  using FileError::FileError;
};

// An output that could not be written (no space, file size limit, permissions, a read-only
// file system, a failed close or rename). The previous file, if any, is left as it was and no
// temporary file is left behind. Exit 3.
struct WriteError : FileError {
  using FileError::FileError;
};

// An output path refused before anything is written: it resolves to an input, or it names
// something that is not a regular file (a symlink, a device, a directory, a FIFO). Bad input:
// exit 2.
struct OutputPathError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace gp::io
