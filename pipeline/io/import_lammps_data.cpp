#include "io/import_lammps_data.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "io/hdf5_file.hpp"
#include "io/particle_import.hpp"
#include "kernels/core/format.hpp"

namespace gp::io {
namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line.substr(0, line.find('#')));
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

double number(const std::string& w, const std::filesystem::path& file, std::size_t line) {
  try {
    std::size_t used = 0;
    const double v = std::stod(w, &used);
    if (used == w.size()) return v;
  } catch (const std::exception&) {
  }
  throw FileError(at_line(file, line) + "'" + w + "' is not a number");
}

}  // namespace

Packing read_lammps_data(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw FileError(path.string() + ": cannot open");
  std::string line;
  std::size_t n = 0, count = 0;
  bool have_count = false;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool have_axis[3] = {false, false, false};
  std::getline(in, line);  // the title line
  ++n;
  // Header: keyword lines up to the first section.
  std::string section;
  while (std::getline(in, line)) {
    ++n;
    const std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    if (w.size() == 2 && w[1] == "atoms") {
      count = static_cast<std::size_t>(number(w[0], path, n));
      have_count = true;
    } else if (w.size() == 4 && (w[2] == "xlo" || w[2] == "ylo" || w[2] == "zlo")) {
      const int axis = w[2][0] - 'x';
      lo[axis] = number(w[0], path, n);
      hi[axis] = number(w[1], path, n);
      have_axis[axis] = true;
    } else if (w.size() == 6 && w[3] == "xy") {
      if (number(w[0], path, n) != 0 || number(w[1], path, n) != 0 || number(w[2], path, n) != 0)
        throw FileError(at_line(path, n) + "a tilted (triclinic) box is not a periodic cube");
    } else if (std::isalpha(static_cast<unsigned char>(w[0][0]))) {  // a section; other counts are not needed
      section = w[0];
      if (section == "Atoms") break;
    }
  }
  if (!have_count) throw FileError(path.string() + ": no 'N atoms' line in the header");
  for (int a = 0; a < 3; ++a)
    if (!have_axis[a]) throw FileError(path.string() + ": no '" + std::string(1, "xyz"[a]) + "lo " + "xyz"[a] + "hi' line");
  if (section != "Atoms") throw FileError(path.string() + ": no Atoms section");
  const double L = hi[0] - lo[0];
  for (int a = 1; a < 3; ++a)
    if (std::abs((hi[a] - lo[a]) - L) > 1e-12 * std::abs(L))
      throw FileError(path.string() + ": the box is not a cube (" + format_number(L) + " along x, " +
                      format_number(hi[a] - lo[a]) + " along " + "xyz"[a] + ")");
  std::string style;
  if (const auto hash = line.find('#'); hash != std::string::npos) {
    std::istringstream s(line.substr(hash + 1));
    s >> style;
  }
  if (!style.empty() && style != "sphere" && style != "atomic")
    throw FileError(at_line(path, n) + "atom_style '" + style + "': only sphere and atomic are read");

  std::map<long long, ImportedParticle> atoms;  // by id: the packing's order
  while (atoms.size() < count && std::getline(in, line)) {
    ++n;
    const std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    const std::size_t c = w.size();
    const bool sphere = style == "sphere" || (style.empty() && (c == 7 || c == 10));
    const bool known = sphere ? (c == 7 || c == 10) : (c == 5 || c == 6 || c == 8 || c == 9);
    if (!known)
      throw FileError(at_line(path, n) + std::to_string(c) + " columns: atom_style " + (sphere ? "sphere" : "atomic") +
                      " has " + (sphere ? "7 or 10" : "5, 6, 8 or 9") + " (docs/FORMAT.md, \"Imports\")");
    ImportedParticle q;
    q.line = n;
    const std::size_t first = sphere ? 4 : 2;
    q.x = number(w[first], path, n) - lo[0];
    q.y = number(w[first + 1], path, n) - lo[1];
    q.z = number(w[first + 2], path, n) - lo[2];
    if (sphere) q.diameter = number(w[2], path, n);
    else if (c == 6 || c == 9) q.diameter = number(w[5], path, n);
    const double id = number(w[0], path, n);
    if (id != std::floor(id)) throw FileError(at_line(path, n) + "atom id '" + w[0] + "' is not an integer");
    const auto [it, fresh] = atoms.emplace(static_cast<long long>(id), q);
    if (!fresh) throw FileError(at_line(path, n) + "atom id " + w[0] + " repeats line " + std::to_string(it->second.line));
  }
  if (atoms.size() < count)
    throw FileError(path.string() + ": the Atoms section ends after " + std::to_string(atoms.size()) + " of " +
                    std::to_string(count) + " atoms");
  std::vector<ImportedParticle> particles;
  particles.reserve(count);
  for (const auto& [id, q] : atoms) particles.push_back(q);
  return imported_packing(path, L, particles);
}

}  // namespace gp::io
