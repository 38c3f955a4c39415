#include "io/export_extxyz.hpp"

#include <sstream>

#include "kernels/core/format.hpp"
#include "io/atomic_file.hpp"

namespace gp::io {
namespace {

// A value of the comment line: quoted, with \ and " escaped (the extended XYZ convention).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

}  // namespace

void write_extxyz(const std::filesystem::path& path, const ParticleTable& t) {
  const std::string L = shortest_number(t.L);
  std::ostringstream s;
  s << t.N << '\n';
  s << "Lattice=" << quoted(L + " 0 0 0 " + L + " 0 0 0 " + L) << " Origin=" << quoted("0 0 0")
    << " pbc=" << quoted("T T T") << " Properties=species:S:1";
  std::string units;
  for (const ParticleField& f : t.fields) {
    // OVITO and ASE know the positions by the name "pos".
    s << ':' << (f.name == "position" ? "pos" : f.name) << ':' << (f.integer ? 'I' : 'R') << ':' << f.width();
    units += (units.empty() ? "" : " ") + f.name + ":" + f.unit;
  }
  s << " units=" << quoted(units) << " source_file=" << quoted(t.origin) << '\n';
  for (std::size_t i = 0; i < t.N; ++i) {
    s << 'X';
    for (const ParticleField& f : t.fields)
      for (std::size_t c = 0; c < f.width(); ++c) s << ' ' << f.text(i, c);
    s << '\n';
  }
  write_file_atomically(path, s.str());
}

}  // namespace gp::io
