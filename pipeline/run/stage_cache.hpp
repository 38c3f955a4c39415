#pragma once
// The stage cache: the relax stage's packings and the stress stage's responses, stored in one
// folder under their keys (stage_keys.hpp), shared by reruns, resumed runs, other workflows
// and concurrent runs (docs/concurrency.md).
//
// - Integrity. A file is used only if it reads back intact (HDF5 checksums and the readers'
//   checks, a packing's equilibrium included) and the key recomputed from its parameter record
//   (io/parameter_record.hpp) is the one it was looked up under (require_same_key). Otherwise one warning names the file and the stage is
//   computed again, replacing it. Truncated, empty and foreign files are treated alike.
// - Concurrency. A process computes an entry only while it holds the entry's lock
//   (io/file_lock.hpp, FILE.lock beside it), and looks for the file again once it has the lock,
//   so identical work running in two processes is done once.
// - A cache that cannot be written (a read-only folder or file system, no space) is read as
//   it is, after one warning, and nothing more is stored: the results do not change.
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "io/file_lock.hpp"
#include "run/stage_keys.hpp"

namespace gp {

// Throws io::CacheMismatch naming `file` and the first parameter that differs unless the key
// recomputed from the file's parameter record (`stored`) is `expected`.
void require_same_key(const std::filesystem::path& file, const StageKey& stored, const StageKey& expected);

class StageCache {
 public:
  using Warn = std::function<void(const std::string&)>;
  // Creates the folder if needed (if it cannot, the cache is not writable).
  StageCache(std::filesystem::path folder, Warn warn);

  const std::filesystem::path& folder() const { return folder_; }
  bool writable() const;

  // Runs `read` on `file` if it exists. True if it returned; false if the file is absent, or
  // if `read` threw io::FileError (damaged, foreign, or stored for another key): then after
  // one warning naming the file. Other exceptions pass.
  bool load(const std::filesystem::path& file, const std::function<void(const std::filesystem::path&)>& read);

  // The lock of the entry `file` if no other process holds it (taken); `busy` if one does;
  // neither if the cache is not writable (nothing is stored, so there is nothing to guard).
  struct Claim {
    std::optional<io::FileLock> lock;
    bool busy = false;
  };
  Claim claim(const std::filesystem::path& file);
  // Waits for the entry's lock (Cancelled if `cancel` is set meanwhile); nullopt if the cache
  // is not writable. `on_wait` runs once if the lock is busy.
  std::optional<io::FileLock> wait_for(const std::filesystem::path& file, const CancelFlag* cancel,
                                       const std::function<void()>& on_wait);

  // Runs `write`, which stores one entry, if the cache is writable; if it throws
  // io::WriteError or io::OutputPathError the cache stops storing, after one warning.
  void store(const std::function<void()>& write);

 private:
  void stop_storing(const std::string& reason);

  std::filesystem::path folder_;
  Warn warn_;
  mutable std::mutex mutex_;
  bool writable_ = true;
  std::set<std::filesystem::path> warned_;
};

}  // namespace gp
