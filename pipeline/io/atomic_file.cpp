#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

namespace gp::io {
namespace {

std::atomic<unsigned long> temporaries_made{0};

std::string describe_kind(mode_t mode) {
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Makes a completed rename durable. Best effort: the file is already in place, and some file
// systems cannot sync a folder.
void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::filesystem::path temporary_path(const std::filesystem::path& target) {
  return target.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(temporaries_made++);
}

void require_replaceable(const std::filesystem::path& target) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) return;  // absent (or unreachable: the write will say why)
  if (S_ISREG(st.st_mode)) return;
  throw OutputPathError(target.string() + ": is " + describe_kind(st.st_mode) +
                        "; greenpack replaces only regular files (choose another output path)");
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  require_replaceable(target_);
  if (target_.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(target_.parent_path(), ec);
    if (ec) fail("cannot create its folder", ec.value());
  }
  temporary_ = temporary_path(target_);
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd_ < 0) fail("cannot create a temporary file", errno);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temporary_.c_str());
}

void AtomicFile::fail(const char* what, int error) const {
  throw WriteError(target_.string() + ": " + what + ": " + std::strerror(error));
}

void AtomicFile::write(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", errno);
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AtomicFile::sync() {
  if (fd_ < 0) return;
  if (::fsync(fd_) != 0) fail("cannot flush to disk", errno);
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) fail("cannot close", errno);
}

void AtomicFile::commit() {
  sync();
  require_replaceable(target_);  // again: it may have changed while the file was written
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) fail("cannot rename the temporary file over it", errno);
  committed_ = true;
  sync_folder(target_.parent_path());
}

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  AtomicFile file(target);
  file.write(bytes);
  file.commit();
}

}  // namespace gp::io
