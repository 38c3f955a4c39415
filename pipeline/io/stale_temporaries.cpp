#include "io/stale_temporaries.hpp"

#include <signal.h>

#include <cerrno>
#include <charconv>
#include <optional>
#include <string>

namespace gp::io {
namespace {

// A non-empty run of decimal digits, as a number.
std::optional<long> digits(const std::string& s) {
  long value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || s[0] == '-' || s[0] == '+') return std::nullopt;
  return value;
}

// The pid of NAME.tmp.<pid> or NAME.tmp.<pid>.<n>; 0 for NAME.tmp; nullopt for anything else.
std::optional<long> temporary_owner(const std::string& name) {
  const std::size_t at = name.rfind(".tmp");
  if (at == std::string::npos || at == 0) return std::nullopt;
  const std::string tail = name.substr(at + 4);
  if (tail.empty()) {  // only beside the kinds of file greenpack writes: a user's notes.tmp stays
    const std::string base = std::filesystem::path(name.substr(0, at)).extension().string();
    for (const char* ext : {".png", ".pdf", ".svg", ".md", ".plplot", ".json", ".csv", ".h5"})
      if (base == ext) return 0;
    return std::nullopt;
  }
  if (tail[0] != '.') return std::nullopt;
  const std::string rest = tail.substr(1);
  const std::size_t dot = rest.find('.');
  const std::optional<long> pid = digits(rest.substr(0, dot));
  if (!pid || *pid <= 0) return std::nullopt;
  if (dot != std::string::npos && !digits(rest.substr(dot + 1))) return std::nullopt;
  return pid;
}

bool alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

}  // namespace

std::size_t remove_stale_temporaries(const std::filesystem::path& folder, bool unnamed_too) {
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const std::optional<long> owner = temporary_owner(entry.path().filename().string());
    if (!owner || (*owner == 0 ? !unnamed_too : alive(*owner))) continue;
    removed += std::filesystem::remove(entry.path(), ec);
  }
  return removed;
}

}  // namespace gp::io
