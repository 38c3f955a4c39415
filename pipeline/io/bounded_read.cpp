#include "io/bounded_read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gp::io {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw FileError(path.string() + ": " + what);
}

void require_regular(const std::filesystem::path& path, const struct stat& st) {
  if (S_ISREG(st.st_mode)) return;
  fail(path, S_ISDIR(st.st_mode)    ? "is a directory, not a file"
             : S_ISFIFO(st.st_mode) ? "is a FIFO; only a regular file is read"
                                    : "is a device or other special file; only a regular file is read");
}

}  // namespace

std::string read_bounded_file(const std::filesystem::path& path, std::size_t limit) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(path, errno == ENOENT ? "no such file" : std::strerror(errno));
  require_regular(path, st);
  // O_NONBLOCK: should the path have become a FIFO since the check, open does not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  try {
    if (::fstat(fd, &st) != 0) fail(path, std::strerror(errno));
    require_regular(path, st);
    char buffer[65536];
    while (true) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0) {
        if (errno == EINTR) continue;
        fail(path, std::string("cannot read: ") + std::strerror(errno));
      }
      if (n == 0) break;
      if (text.size() + static_cast<std::size_t>(n) > limit)
        fail(path, "is larger than " + std::to_string(limit) + " bytes, the limit for this file");
      text.append(buffer, static_cast<std::size_t>(n));
    }
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  return text;
}

}  // namespace gp::io
