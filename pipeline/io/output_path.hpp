#pragma once
// Checks of an output path before any work: greenpack never writes an output over one of its
// inputs, nor over anything that is not a regular file.
#include <filesystem>
#include <vector>

#include "io/file_errors.hpp"

namespace gp::io {

// Throws OutputPathError (exit 2) if `output` resolves to any of `inputs` (the same path after
// resolving ".", "..", and symlinks, or the same file through a hard link or another mount),
// or exists and is not a regular file (atomic_file.hpp, require_replaceable).
void check_output_path(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs);

}  // namespace gp::io
