#include "run/cache_dir.hpp"

#include <cstdlib>

namespace gp {

std::filesystem::path default_cache_dir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && std::filesystem::path(xdg).is_absolute()) return std::filesystem::path(xdg) / "greenpack";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::filesystem::path(home) / ".cache" / "greenpack";
  return ".greenpack-cache";
}

}  // namespace gp
