#include "run/stage_cache.hpp"

#include <sstream>
#include <vector>

#include "io/file_errors.hpp"

namespace gp {
namespace {

std::filesystem::path lock_path(const std::filesystem::path& file) { return file.string() + ".lock"; }

// The space-separated words of a key's text ("name=value"), for the first that differs.
std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

void require_same_key(const std::filesystem::path& file, const StageKey& stored, const StageKey& expected) {
  if (stored.text == expected.text) return;
  const std::vector<std::string> a = words(stored.text), b = words(expected.text);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  std::string detail;
  if (i < a.size() && i < b.size())
    detail = ": the file has " + a[i] + ", this run " + b[i];
  throw io::CacheMismatch(file.string() + ": stored for other parameters (its parameter record gives the key " +
                          stored.hash + ", not " + expected.hash + detail + ")");
}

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
