#include "io/import_extxyz.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "io/hdf5_file.hpp"
#include "io/particle_import.hpp"
#include "kernels/core/format.hpp"

namespace gp::io {
namespace {

// The comment line's key=value pairs; values may be "quoted" (with \" and \\ escapes).
std::map<std::string, std::string> key_values(const std::string& line, const std::filesystem::path& file) {
  std::map<std::string, std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i == line.size()) break;
    std::string key, value;
    while (i < line.size() && line[i] != '=' && !std::isspace(static_cast<unsigned char>(line[i]))) key += line[i++];
    if (i < line.size() && line[i] == '=') {
      ++i;
      if (i < line.size() && line[i] == '"') {
        for (++i; i < line.size() && line[i] != '"'; ++i) value += line[i] == '\\' && i + 1 < line.size() ? line[++i] : line[i];
        if (i == line.size()) throw FileError(at_line(file, 2) + "unterminated quote in the value of " + key);
        ++i;
      } else {
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) value += line[i++];
      }
    }
    out[key] = value;
  }
  return out;
}

std::vector<double> numbers(const std::string& text, const std::filesystem::path& file, std::size_t line,
                            const std::string& what) {
  std::istringstream s(text);
  std::vector<double> out;
  for (std::string w; s >> w;) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(w, &used));
      if (used != w.size()) throw std::invalid_argument(w);
    } catch (const std::exception&) {
      throw FileError(at_line(file, line) + what + ": '" + w + "' is not a number");
    }
  }
  return out;
}

}  // namespace

Packing read_extxyz(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw FileError(path.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw FileError(path.string() + ": empty");
  const std::vector<double> n = numbers(line, path, 1, "particle count");
  if (n.size() != 1 || !(n[0] >= 1) || n[0] != std::floor(n[0]))
    throw FileError(at_line(path, 1) + "the first line must be the particle count");
  const std::size_t count = static_cast<std::size_t>(n[0]);
  if (!std::getline(in, line)) throw FileError(path.string() + ": no comment line");
  const auto info = key_values(line, path);
  const auto lattice = info.find("Lattice");
  if (lattice == info.end()) throw FileError(at_line(path, 2) + "no Lattice: the periodic cell is needed");
  const std::vector<double> cell = numbers(lattice->second, path, 2, "Lattice");
  const double L = cell.size() == 9 ? cell[0] : NAN;
  if (cell.size() != 9 || cell[4] != L || cell[8] != L || cell[1] != 0 || cell[2] != 0 || cell[3] != 0 || cell[5] != 0 ||
      cell[6] != 0 || cell[7] != 0)
    throw FileError(at_line(path, 2) + "Lattice=\"" + lattice->second + "\" is not a cube L 0 0 0 L 0 0 0 L");
  if (const auto pbc = info.find("pbc"); pbc != info.end() && pbc->second != "T T T")
    throw FileError(at_line(path, 2) + "pbc=\"" + pbc->second + "\": every axis must be periodic (T T T)");
  std::vector<double> origin{0, 0, 0};
  if (const auto o = info.find("Origin"); o != info.end()) {
    origin = numbers(o->second, path, 2, "Origin");
    if (origin.size() != 3) throw FileError(at_line(path, 2) + "Origin needs three numbers");
  }
  // Column of each property: name -> (first column, width, type).
  const auto props = info.find("Properties");
  const std::string spec = props == info.end() ? "species:S:1:pos:R:3" : props->second;
  std::vector<std::string> parts;
  for (std::istringstream s(spec); std::getline(s, line, ':');) parts.push_back(line);
  if (parts.size() % 3 != 0) throw FileError(at_line(path, 2) + "Properties=" + spec + " is not name:type:count triples");
  std::size_t columns = 0, pos = SIZE_MAX, size_column = SIZE_MAX;
  double size_scale = 1;
  for (std::size_t k = 0; k < parts.size(); k += 3) {
    const std::string& name = parts[k];
    std::size_t width = 0;
    try {
      width = std::stoul(parts[k + 2]);
    } catch (const std::exception&) {
      throw FileError(at_line(path, 2) + "Properties: count '" + parts[k + 2] + "' of " + name + " is not a number");
    }
    if (name == "pos" && width == 3) pos = columns;
    if ((name == "diameter" || name == "radius") && width == 1) {
      size_column = columns;
      size_scale = name == "radius" ? 2 : 1;
    }
    columns += width;
  }
  if (pos == SIZE_MAX) throw FileError(at_line(path, 2) + "Properties has no pos:R:3");
  std::vector<ImportedParticle> particles;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t ln = i + 3;
    if (!std::getline(in, line))
      throw FileError(path.string() + ": the file ends after " + std::to_string(i) + " of " + std::to_string(count) + " particles");
    std::istringstream s(line);
    std::vector<std::string> w;
    for (std::string x; s >> x;) w.push_back(x);
    if (w.size() != columns)
      throw FileError(at_line(path, ln) + std::to_string(w.size()) + " columns, Properties says " + std::to_string(columns));
    ImportedParticle q;
    q.line = ln;
    const std::vector<double> r = numbers(w[pos] + " " + w[pos + 1] + " " + w[pos + 2], path, ln, "pos");
    q.x = r[0] - origin[0];
    q.y = r[1] - origin[1];
    q.z = r[2] - origin[2];
    if (size_column != SIZE_MAX) q.diameter = size_scale * numbers(w[size_column], path, ln, size_scale == 2 ? "radius" : "diameter")[0];
    particles.push_back(q);
  }
  return imported_packing(path, L, particles);
}

}  // namespace gp::io
