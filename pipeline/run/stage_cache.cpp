#include "run/stage_cache.hpp"

#include "io/file_errors.hpp"

namespace gp {
namespace {

std::filesystem::path lock_path(const std::filesystem::path& file) { return file.string() + ".lock"; }

}  // namespace

StageCache::StageCache(std::filesystem::path folder, Warn warn) : folder_(std::move(folder)), warn_(std::move(warn)) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec) stop_storing("cannot create it: " + ec.message());
}

bool StageCache::writable() const {
  const std::lock_guard lock(mutex_);
  return writable_;
}

void StageCache::stop_storing(const std::string& reason) {
  {
    const std::lock_guard lock(mutex_);
    if (!writable_) return;
    writable_ = false;
  }
  warn_("greenpack: warning: cache " + folder_.string() + ": " + reason + "; going on without storing stages");
}

bool StageCache::load(const std::filesystem::path& file, const std::function<void(const std::filesystem::path&)>& read) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return false;
  try {
    read(file);
    return true;
  } catch (const io::FileError& e) {
    bool first = false;
    {
      const std::lock_guard lock(mutex_);
      first = warned_.insert(file).second;
    }
    if (first) warn_(std::string("greenpack: warning: ignoring the cached stage ") + e.what() + "; computing it again");
    return false;
  }
}

StageCache::Claim StageCache::claim(const std::filesystem::path& file) {
  if (!writable()) return {};
  try {
    Claim c;
    c.lock = io::FileLock::try_take(lock_path(file));
    c.busy = !c.lock;
    return c;
  } catch (const io::WriteError& e) {
    stop_storing(e.what());
    return {};
  }
}

std::optional<io::FileLock> StageCache::wait_for(const std::filesystem::path& file, const CancelFlag* cancel,
                                                 const std::function<void()>& on_wait) {
  if (!writable()) return std::nullopt;
  try {
    return io::FileLock::take(lock_path(file), cancel, on_wait);
  } catch (const io::WriteError& e) {
    stop_storing(e.what());
    return std::nullopt;
  }
}

void StageCache::store(const std::function<void()>& write) {
  if (!writable()) return;
  try {
    write();
  } catch (const io::WriteError& e) {
    stop_storing(e.what());
  } catch (const io::OutputPathError& e) {
    stop_storing(e.what());
  }
}

}  // namespace gp
