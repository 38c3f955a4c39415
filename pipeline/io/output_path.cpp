#include "io/output_path.hpp"

#include "io/atomic_file.hpp"

namespace gp::io {
namespace {

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  const auto ca = std::filesystem::weakly_canonical(a, ec);
  if (!ec) {
    const auto cb = std::filesystem::weakly_canonical(b, ec);
    if (!ec && ca == cb) return true;
  }
  // Hard links and bind mounts: the same inode under another name. False if either is absent.
  return std::filesystem::equivalent(a, b, ec) && !ec;
}

}  // namespace

void check_output_path(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs) {
  for (const auto& input : inputs)
    if (same_file(output, input))
      throw OutputPathError(output.string() + ": is the input " + input.string() +
                            "; greenpack never writes over its input (choose another output path)");
  require_replaceable(output);
}

}  // namespace gp::io
