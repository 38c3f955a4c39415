#include "io/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

namespace gp::io {
namespace {

// True if `fd` is still the file at `path` (a releasing holder may have removed it).
bool still_at_path(int fd, const std::filesystem::path& path) {
  struct stat held {}, current {};
  if (::fstat(fd, &held) != 0 || ::stat(path.c_str(), &current) != 0) return false;
  return held.st_dev == current.st_dev && held.st_ino == current.st_ino;
}

}  // namespace

std::optional<FileLock> FileLock::try_take(const std::filesystem::path& path) {
  while (true) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) throw WriteError(path.string() + ": cannot create the lock file: " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd);
      if (error == EWOULDBLOCK || error == EINTR) return std::nullopt;
      throw WriteError(path.string() + ": cannot lock: " + std::strerror(error));
    }
    if (still_at_path(fd, path)) return FileLock(path, fd);
    ::close(fd);  // locked a file its holder removed on release: take the new one
  }
}

FileLock FileLock::take(const std::filesystem::path& path, const CancelFlag* cancel,
                        const std::function<void()>& on_wait) {
  bool waited = false;
  while (true) {
    if (std::optional<FileLock> lock = try_take(path)) return std::move(*lock);
    if (cancel_requested(cancel)) throw Cancelled(path.string() + ": cancelled while waiting for the lock");
    if (!waited && on_wait) on_wait();
    waited = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

FileLock::FileLock(FileLock&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) { other.fd_ = -1; }

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FileLock::~FileLock() { release(); }

void FileLock::release() noexcept {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still holding it, so no one else holds the file removed
  ::close(fd_);
  fd_ = -1;
}

}  // namespace gp::io
