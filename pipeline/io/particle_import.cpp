#include "io/particle_import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "io/hdf5_file.hpp"
#include "kernels/core/format.hpp"

namespace gp::io {

std::string at_line(const std::filesystem::path& file, std::size_t line) {
  return file.string() + ":" + std::to_string(line) + ": ";
}

Packing imported_packing(const std::filesystem::path& file, double L, const std::vector<ImportedParticle>& particles,
                         Place place) {
  const auto at = [&](std::size_t n) {
    return place == Place::line ? at_line(file, n) : file.string() + ": row " + std::to_string(n) + ": ";
  };
  const char* noun = place == Place::line ? "line " : "row ";
  if (!(std::isfinite(L) && L > 0)) throw FileError(file.string() + ": box side L = " + format_number(L) + " is not positive");
  if (particles.empty()) throw FileError(file.string() + ": no particles");
  Packing p;
  p.box.L = L;
  std::map<std::array<double, 3>, std::size_t> seen;  // wrapped centre -> line
  for (const ImportedParticle& q : particles) {
    std::array<double, 3> r{q.x, q.y, q.z};
    for (double& c : r) {
      if (!std::isfinite(c)) throw FileError(at(q.line) + "coordinate " + format_number(c) + " is not finite");
      c -= L * std::floor(c / L);
      if (c >= L) c = 0;  // -tiny wraps to L in floating point
    }
    if (!(std::isfinite(q.diameter) && q.diameter > 0))
      throw FileError(at(q.line) + "diameter " + format_number(q.diameter) + " is not positive");
    if (2 * q.diameter >= L)
      throw FileError(at(q.line) + "diameter " + format_number(q.diameter) + " is not below L/2 = " +
                      format_number(L / 2) + " (the minimum image would be ambiguous)");
    const auto [it, fresh] = seen.emplace(r, q.line);
    if (!fresh)
      throw FileError(at(q.line) + std::string("the centre coincides with that of ") + noun + std::to_string(it->second));
    p.positions.insert(p.positions.end(), r.begin(), r.end());
    p.diameters.push_back(q.diameter);
  }
  validate(p);
  return p;
}

}  // namespace gp::io
