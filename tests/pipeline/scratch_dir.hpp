#pragma once
// A fresh, empty folder for one test, under the system's temporary folder and named by the
// process, so that parallel test processes never share one.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace gp::test {

inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("greenpack-" + suite + "-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace gp::test
