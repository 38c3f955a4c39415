#pragma once
// Reading a small text input (a workflow file) without trusting it: only a regular file (after
// following symlinks) is read, never a FIFO, a device such as /dev/zero, or a directory, and
// never more than a size limit, so a wrong path cannot block the run or exhaust the memory.
#include <cstddef>
#include <filesystem>
#include <string>

#include "io/file_errors.hpp"

namespace gp::io {

inline constexpr std::size_t max_workflow_bytes = std::size_t{1} << 20;  // 1 MiB

// The whole file. FileError (exit 2) naming the file if it is missing, not a regular file,
// unreadable, or longer than `limit` bytes.
std::string read_bounded_file(const std::filesystem::path& path, std::size_t limit);

}  // namespace gp::io
