#pragma once
// Exclusive locks between greenpack processes (flock(2) on a lock file), for an output folder
// while a run writes it and for a cache entry while it is computed, so that concurrent runs do
// identical work once and never write one output at the same time (docs/concurrency.md).
//
// The lock file is created when taken and removed when released; a waiter checks that the file
// it locked is still the one at the path, so removal is safe. The kernel releases the lock when
// its process dies, even by kill -9. flock locks belong to an open file, so two locks on one
// path exclude each other within one process too; callers never wait for a lock they hold.
#include <filesystem>
#include <functional>
#include <optional>

#include "io/file_errors.hpp"
#include "kernels/minimise/cancellation.hpp"

namespace gp::io {

class FileLock {
 public:
  // The lock on `path` if no other holder has it now; nullopt if one has. WriteError if the
  // lock file cannot be created (e.g. a read-only folder).
  static std::optional<FileLock> try_take(const std::filesystem::path& path);
  // Waits for the lock, polling every 50 ms; calls `on_wait` once if it has to wait. Throws
  // Cancelled if `cancel` is set meanwhile, WriteError as try_take.
  static FileLock take(const std::filesystem::path& path, const CancelFlag* cancel,
                       const std::function<void()>& on_wait = {});

  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();  // removes the lock file and releases the lock; never throws

  const std::filesystem::path& path() const { return path_; }

 private:
  FileLock(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  void release() noexcept;

  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace gp::io
