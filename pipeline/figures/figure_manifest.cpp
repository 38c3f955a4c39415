#include "figures/figure_manifest.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "greenpack/version.hpp"
#include "io/hdf5_file.hpp"

namespace gp::figures::detail {
namespace {

const char* kManifest = "manifest.json";

std::regex pattern_of(const std::string& family) {
  const std::string tmp = R"((\.[0-9]+-[0-9]+\.tmp)?)";
  if (family.rfind("fig", 0) == 0) return std::regex("^" + family + R"((_[A-Za-z0-9_.-]+)?\.(png|pdf|svg))" + tmp + "$");
  if (family == "table") return std::regex(R"(^table1\.(md|png|pdf|svg))" + tmp + "$");
  if (family == "schematic") return std::regex(R"(^schematic\.(png|pdf|svg))" + tmp + "$");
  return std::regex("^" + family + R"(_[A-Za-z0-9_.-]+\.(png|pdf|svg))" + tmp + "$");
}

}  // namespace

bool owned_by(const std::string& family, const std::string& file_name) {
  return std::regex_match(file_name, pattern_of(family));
}

std::vector<std::filesystem::path> remove_stale(const std::filesystem::path& out_dir,
                                                const std::vector<std::string>& families,
                                                const std::vector<std::filesystem::path>& written) {
  std::vector<std::filesystem::path> removed;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(out_dir, ec)) {
    if (!entry.is_regular_file(ec) || entry.is_symlink(ec)) continue;
    const std::string name = entry.path().filename().string();
    if (std::none_of(families.begin(), families.end(), [&](const std::string& f) { return owned_by(f, name); })) continue;
    if (std::any_of(written.begin(), written.end(),
                    [&](const std::filesystem::path& w) { return w.filename() == entry.path().filename(); }))
      continue;
    if (std::filesystem::remove(entry.path(), ec)) removed.push_back(entry.path());
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

void write_manifest(const std::filesystem::path& out_dir, const std::string& source,
                    const std::vector<ManifestEntry>& drawn) {
  const std::filesystem::path path = out_dir / kManifest;
  nlohmann::json figures = nlohmann::json::object();
  if (std::ifstream old(path); old) {
    try {
      const nlohmann::json j = nlohmann::json::parse(old);
      if (j.contains("figures") && j["figures"].is_object()) figures = j["figures"];
    } catch (const nlohmann::json::exception&) {
      // A damaged manifest is replaced by this render's.
    }
  }
  for (const ManifestEntry& e : drawn)
    figures[e.family] = {{"results", source}, {"written_by", std::string("greenpack ") + version_string},
                         {"files", e.files}, {"render_seconds", e.seconds}};
  nlohmann::json j;
  j["figures"] = figures;
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << j.dump(2) << '\n';
    f.close();
    if (!f) throw io::FileError(tmp.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace gp::figures::detail
