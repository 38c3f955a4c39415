#pragma once
// LAMMPS files for the peer comparisons (docs/benchmarks.md, docs/response-benchmarks.md),
// shared by write_start (which writes them) and bench_response (which reads LAMMPS's result
// back): data files with exact positions, pair tables of the one-sided Hookean spring, and
// `write_dump ... custom ... id type x y z` files.
//
// Positions are written with 17 significant digits, so that they read back bit for bit.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/core/packing.hpp"

namespace gp::lammps {

// atom_style atomic data file, box 0..L, positions to 17 digits. `types` (1-based LAMMPS atom
// types, one per particle) may be empty: every atom is type 1. `title` is LAMMPS's first line.
inline void write_data(const std::string& path, const Packing& p, const std::string& title,
                       const std::vector<int>& types = {}) {
  if (!types.empty() && types.size() != p.size()) throw std::invalid_argument("write_data: one type per particle");
  int ntypes = 1;
  for (int t : types) ntypes = t > ntypes ? t : ntypes;
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "%s\n\n", title.c_str());
  std::fprintf(f, "%zu atoms\n%d atom types\n\n", p.size(), ntypes);
  const double L = p.box.L;
  std::fprintf(f, "0.0 %.17g xlo xhi\n0.0 %.17g ylo yhi\n0.0 %.17g zlo zhi\n\n", L, L, L);
  std::fprintf(f, "Masses\n\n");
  for (int t = 1; t <= ntypes; ++t) std::fprintf(f, "%d 1.0\n", t);
  std::fprintf(f, "\nAtoms # atomic\n\n");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 r = p.position(i);
    std::fprintf(f, "%zu %d %.17g %.17g %.17g\n", i + 1, types.empty() ? 1 : types[i], r.x, r.y, r.z);
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

// One `pair_style table` section (keyword `name`) of the one-sided Hookean spring with contact
// distance c (the cutoff):
//
//     f(r) = k (c - r),  U(r) = k (c - r)^2 / 2   for r < c, else 0,
//
// tabulated uniformly in r ("R") from r_lo to c with the exact end slopes (FPRIME). Both
// columns are exact polynomials in r, so LAMMPS's cubic spline of the file reproduces them up
// to round-off; the only approximation is LAMMPS's own interpolation of its internal table.
// For c = 1 this is, byte for byte, the HOOKE table of docs/benchmarks.md.
inline void write_table_section(FILE* f, const std::string& name, double k, double c, double r_lo, int n) {
  if (!(r_lo > 0 && r_lo < c)) throw std::invalid_argument("table: r_lo must lie in (0, contact distance)");
  if (n < 3) throw std::invalid_argument("table: at least 3 points");
  char upper[64];
  if (c == 1.0)
    std::snprintf(upper, sizeof upper, "1.0");
  else
    std::snprintf(upper, sizeof upper, "%.17g", c);
  // FPRIME gives LAMMPS the exact end slopes df/dr = -k; without it LAMMPS estimates them by a
  // secant, and its spline tables then carry an O(h^2) error (measured: 1.7e-11 at N = 20000).
  std::fprintf(f, "%s\nN %d R %.17g %s FPRIME %.17g %.17g\n\n", name.c_str(), n, r_lo, upper, -k, -k);
  for (int i = 0; i < n; ++i) {
    // The same grid LAMMPS recomputes for an "R" table: r_lo + (c - r_lo) i / (n - 1).
    const double r = r_lo + (c - r_lo) * i / (n - 1);
    const double overlap = c - r;
    std::fprintf(f, "%d %.17g %.17g %.17g\n", i + 1, r, 0.5 * k * overlap * overlap, k * overlap);
  }
}

struct TableSection {
  std::string name;
  double contact = 1.0;  // contact distance d_ij = cutoff
};

// The table file: the HOOKE header, then each section, separated by blank lines.
inline void write_table(const std::string& path, double k, double r_lo, int n,
                        const std::vector<TableSection>& sections) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "# one-sided Hookean spring, d = 1, k = %.17g: f = k (1 - r), U = k (1 - r)^2 / 2\n", k);
  if (sections.size() > 1 || (sections.size() == 1 && sections[0].contact != 1.0))
    std::fprintf(f, "# sections with contact distance c != 1: f = k (c - r), U = k (c - r)^2 / 2\n");
  std::fprintf(f, "# written by greenpack bench/lammps/write_start\n\n");
  for (std::size_t s = 0; s < sections.size(); ++s) {
    if (s > 0) std::fprintf(f, "\n");
    write_table_section(f, sections[s].name, k, sections[s].contact, r_lo, n);
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

// Positions from a LAMMPS dump (`write_dump all custom FILE id type x y z modify sort id
// format float %.17g`, one snapshot) of n atoms with ids 1..n, wrapped into [0, L) of the
// cubic box, which must match L (relative 1e-12). Returns 3n coordinates in id order.
inline std::vector<double> read_dump_positions(const std::string& path, std::size_t n, double L) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read LAMMPS dump " + path);
  std::string line;
  std::size_t atoms = 0;
  bool have_atoms = false;
  std::vector<double> pos(3 * n, NAN);
  std::vector<bool> seen(n, false);
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      std::getline(in, line);
      atoms = std::stoul(line);
      if (atoms != n)
        throw std::runtime_error(path + ": " + std::to_string(atoms) + " atoms, expected " + std::to_string(n));
    } else if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      for (int a = 0; a < 3; ++a) {
        std::getline(in, line);
        std::istringstream s(line);
        double lo = 0, hi = 0;
        s >> lo >> hi;
        if (!(std::abs(hi - lo - L) <= 1e-12 * L))
          throw std::runtime_error(path + ": box side " + std::to_string(hi - lo) + " is not L = " + std::to_string(L));
      }
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream h(line.substr(11));
      std::vector<std::string> cols;
      for (std::string c; h >> c;) cols.push_back(c);
      if (cols.size() < 5 || cols[0] != "id" || cols[2] != "x" || cols[3] != "y" || cols[4] != "z")
        throw std::runtime_error(path + ": expected columns 'id type x y z', got '" + line + "'");
      for (std::size_t k = 0; k < atoms; ++k) {
        if (!std::getline(in, line)) throw std::runtime_error(path + ": truncated");
        std::istringstream s(line);
        std::size_t id = 0;
        int type = 0;
        double x[3];
        if (!(s >> id >> type >> x[0] >> x[1] >> x[2]) || id < 1 || id > n || seen[id - 1])
          throw std::runtime_error(path + ": bad atom line '" + line + "'");
        seen[id - 1] = true;
        for (int a = 0; a < 3; ++a) {
          double w = x[a] - L * std::floor(x[a] / L);
          if (w >= L) w -= L;
          pos[3 * (id - 1) + a] = w;
        }
      }
      have_atoms = true;
      break;
    }
  }
  if (!have_atoms) throw std::runtime_error(path + ": no ITEM: ATOMS section");
  return pos;
}

}  // namespace gp::lammps
