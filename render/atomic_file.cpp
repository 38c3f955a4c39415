#include "render/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <string>
#include <system_error>

#include "render/render_error.hpp"

namespace gp::render {
namespace {

std::filesystem::path temporary_for(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::filesystem::path tmp = path;
  std::string suffix = ".";
  suffix += std::to_string(::getpid());
  suffix += '-';
  suffix += std::to_string(counter++);
  suffix += ".tmp";
  tmp += suffix;
  return tmp;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, const char* what,
                           const std::function<bool(std::FILE*)>& write) {
  std::error_code ec;
  const std::filesystem::file_status existing = std::filesystem::symlink_status(path, ec);
  if (!ec && std::filesystem::exists(existing) && !std::filesystem::is_regular_file(existing)) {
    throw RenderError(std::string(what) + ": " + path.string() +
                      " exists and is not a regular file; not replacing it");
  }
  const std::filesystem::path tmp = temporary_for(path);
  std::FILE* file = std::fopen(tmp.c_str(), "wbx");
  if (file == nullptr) throw RenderError(std::string(what) + ": cannot create " + tmp.string());
  const bool written = write(file);
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::filesystem::remove(tmp, ec);
    throw RenderError(std::string(what) + ": writing " + tmp.string() + " failed");
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw RenderError(std::string(what) + ": cannot rename " + tmp.string() + " to " + path.string());
  }
}

}  // namespace gp::render
