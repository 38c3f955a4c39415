#include "io/import_workflow_packing.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "io/fnv1a_hash.hpp"

namespace gp::io {

std::uint64_t content_checksum(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path.string() + ": cannot be read");
  Fnv1aHash h;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    h.add({buffer.data(), static_cast<std::size_t>(in.gcount())});
  }
  if (in.bad()) throw FileError(path.string() + ": read failed");
  return h.value();
}

WorkflowPacking read_workflow_packing(const std::filesystem::path& path) {
  WorkflowPacking out;
  RelaxedPacking rp = read_any_packing(path, {.require_equilibrium = false});
  if (is_greenpack_file(path, "packing")) out.recorded = rp.spec;  // a foreign file records no law
  out.packing = std::move(rp.packing);
  out.checksum = content_checksum(path);
  out.name = path.stem().string();
  return out;
}

std::string recorded_law_problem(const PackingSpec& settings, const WorkflowPacking& file) {
  if (!file.recorded || (file.recorded->law == settings.law && file.recorded->k == settings.k)) return "";
  std::ostringstream s;
  s << "the file records the contact law \"" << file.recorded->law << "\" with k = " << file.recorded->k
    << ", the workflow says \"" << settings.law << "\" with k = " << settings.k
    << ": set packing.law and packing.k to the file's (its equilibrium is of its own law)";
  return s.str();
}

PackingSpec workflow_packing_spec(PackingSpec settings, const WorkflowPacking& file) {
  mark_imported(settings, file.packing);
  settings.seed = file.checksum;
  return settings;
}

Packing read_workflow_particles(const std::filesystem::path& path, std::uint64_t checksum) {
  const std::uint64_t now = content_checksum(path);
  if (now != checksum) {
    std::ostringstream s;
    s << path.string() << ": changed since the workflow was read (content checksum " << std::hex << now
      << ", expected " << checksum << ")";
    throw FileError(s.str());
  }
  return read_any_packing(path, {.require_equilibrium = false}).packing;
}

}  // namespace gp::io
