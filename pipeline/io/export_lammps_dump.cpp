#include "io/export_lammps_dump.hpp"

#include <sstream>

#include "kernels/core/format.hpp"
#include "io/atomic_file.hpp"

namespace gp::io {

void write_lammps_dump(const std::filesystem::path& path, const ParticleTable& t) {
  const std::string L = shortest_number(t.L);
  std::ostringstream s;
  s << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n" << t.N << "\nITEM: BOX BOUNDS pp pp pp\n";
  for (int axis = 0; axis < 3; ++axis) s << "0 " << L << '\n';
  s << "ITEM: ATOMS id type";
  for (const ParticleField& f : t.fields)
    for (const std::string& c : f.columns) s << ' ' << c;
  s << '\n';
  for (std::size_t i = 0; i < t.N; ++i) {
    s << i + 1 << " 1";
    for (const ParticleField& f : t.fields)
      for (std::size_t c = 0; c < f.width(); ++c) s << ' ' << f.text(i, c);
    s << '\n';
  }
  write_file_atomically(path, s.str());
}

}  // namespace gp::io
