#pragma once
// Atomic, checked writes, used by every writer of greenpack's outputs and cache files.
//
// The bytes go to a temporary file beside the target, NAME.tmp.<pid>.<n> (n counts this
// process's temporaries, so two writers of one target, in one process or two, never share a
// temporary). Every write is checked; the file is flushed to the disk (fsync) and closed, both
// checked, and only then renamed over NAME; the folder is synced after, so that the rename
// survives a power cut. On any failure the previous NAME is left as it was, the temporary is
// removed and WriteError names the target and the reason ("No space left on device", "File
// too large", "Permission denied"). A target that exists and is not a regular file (a symlink,
// a device, a directory, a FIFO) is never replaced: OutputPathError, before anything is written.
#include <filesystem>
#include <string_view>

#include "io/file_errors.hpp"

namespace gp::io {

// NAME.tmp.<pid>.<n> beside `target` (the pattern stale_temporaries.hpp recognises).
std::filesystem::path temporary_path(const std::filesystem::path& target);

// Throws OutputPathError unless `target` is absent or a regular file. Uses lstat: a symlink is
// refused even when it points to a regular file, since the rename would replace the link.
void require_replaceable(const std::filesystem::path& target);

// One temporary file for `target`, created exclusively beside it (missing folders are
// created). write() appends; sync() flushes it to disk and closes it; commit() syncs (if not
// yet) and renames it over the target. Several files that belong together are all synced
// before any is committed, so that a failed write replaces none of them. The
// destructor removes the temporary unless commit() succeeded and never throws, so it is safe
// during unwinding. A library that writes by file name may write temporary() itself (opening
// it for writing truncates the same file) before commit().
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  void sync();
  void commit();
  const std::filesystem::path& temporary() const { return temporary_; }

 private:
  [[noreturn]] void fail(const char* what, int error) const;

  std::filesystem::path target_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

// The whole of `bytes` as `target`, atomically.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace gp::io
