// write_start: the LAMMPS side of the peer comparisons (docs/benchmarks.md,
// docs/response-benchmarks.md).
//
// Default: writes the UNRELAXED start of a packing, exactly the state greenpack's relax stage
// starts from (generate_lattice + add_defects, docs/protocol.md "Packings" 1-2), as a LAMMPS data file
// (atom_style atomic, box 0..L, one type of mass 1, positions to 17 digits so that they read
// back bit for bit), and the pair table of the one-sided Hookean spring
//
//     f(r) = k (1 - r),  U(r) = k (1 - r)^2 / 2   for r < 1 (d = 1), else 0,
//
// for `pair_style table`. The table is tabulated uniformly in r ("R") from r_lo to the cutoff
// 1.0, with the exact end slopes (FPRIME). Both columns are exact polynomials in r (degree 1
// and 2), so LAMMPS's cubic spline of the file values reproduces them up to round-off; the only
// approximation is LAMMPS's own interpolation of its internal table (N points uniform in r^2;
// the error measured by table_check.in is in docs/benchmarks.md).
//
//   write_start --cells 16 --remove 1000 --seed 1 --data c2.data --table hooke.table
//
// Response mode (--delta-d DD, with --packing FILE.h5 or --relaxed): writes the RELAXED packing
// (read from a greenpack packing file, or relaxed here with the spec's FIRE), with the response
// source (the non-rattler nearest the box centre, bench/response_source.hpp) as atom type 2, and
// adds to the table the sections HOOKE_12 (contact distance 1 + DD/2: the inflated source
// against a normal particle) and HOOKE_22 (1 + DD, for completeness: there is one source).
//
//   write_start --packing c2.h5 --delta-d 1e-4 --data c2-perturbed.data --table hooke.table
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

#include "../response_source.hpp"
#include "io/packing_file.hpp"
#include "lammps_io.hpp"
#include "stages/packing_stages.hpp"
#include "workflow/parameters.hpp"

namespace {

std::string start_title(const gp::PackingSpec& spec, const std::string& state) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "greenpack %s: cells %d, remove %zu, seed %llu, phi %.17g", state.c_str(),
                spec.cells, spec.remove, static_cast<unsigned long long>(spec.seed), spec.phi);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write greenpack's unrelaxed packing start (or, with --delta-d, the relaxed packing with the "
               "response source as atom type 2) as a LAMMPS data file, and the pair table"};
  gp::PackingSpec spec;
  std::string data, table, packing_file;
  double r_lo = 0.7;
  int table_n = 3001;
  double delta_d = 0;
  bool relax_here = false;
  app.add_option("--cells", spec.cells, "FCC cells a side")->capture_default_str();
  app.add_option("--phi", spec.phi, "Volume fraction")->capture_default_str();
  app.add_option("--k", spec.k, "Spring stiffness")->capture_default_str();
  app.add_option("--remove", spec.remove, "Sites removed (M)")->capture_default_str();
  app.add_option("--seed", spec.seed, "Seed for the removed sites")->capture_default_str();
  app.add_option("--data", data, "LAMMPS data file to write");
  app.add_option("--table", table, "LAMMPS pair table file to write (keyword HOOKE; with --delta-d also "
                                   "HOOKE_12 and HOOKE_22)");
  app.add_option("--table-rlo", r_lo, "Table inner cutoff, d (LAMMPS stops if a pair comes closer)")
      ->capture_default_str();
  app.add_option("--table-n", table_n, "Points in the table file")->capture_default_str();
  app.add_option("--delta-d", delta_d, "Response mode: source inflation; the data file holds the relaxed "
                                       "packing with the source as type 2");
  auto* from = app.add_option("--packing", packing_file, "Response mode: the relaxed packing (greenpack packing "
                                                         "--out); its spec replaces --cells ... --seed");
  app.add_flag("--relaxed", relax_here, "Response mode: relax the spec's packing here (FIRE 2.0, f_tol 1e-13)")
      ->excludes(from);
  CLI11_PARSE(app, argc, argv);
  try {
    gp::Workflow checked;
    checked.packing = spec;
    gp::check_stage_parameters(gp::Stage::packing, checked, {.sites = spec.sites()});
    if (!(r_lo > 0 && r_lo < 1)) throw std::invalid_argument("table-rlo must lie in (0, 1)");
    if (table_n < 3) throw std::invalid_argument("table-n must be at least 3");
    if (data.empty() && table.empty()) throw std::invalid_argument("nothing to do: give --data and/or --table");
    const bool response = delta_d != 0;
    if (response && !(delta_d > 0 && delta_d <= 5e-2)) throw std::invalid_argument("delta-d must lie in (0, 5e-2]");
    if (response != (relax_here || !packing_file.empty()))
      throw std::invalid_argument("--delta-d needs --packing FILE or --relaxed, and they need --delta-d");
    if (response) {
      const gp::RelaxedPacking rp = packing_file.empty() ? gp::make_relaxed_packing(spec, "write_start")
                                                         : gp::io::read_packing_file(packing_file);
      spec = rp.spec;
      const std::size_t source = gp::bench::response_source(rp.packing, gp::HookeanContact{rp.spec.k});
      if (!data.empty()) {
        std::vector<int> types(rp.packing.size(), 1);
        types[source] = 2;
        char extra[160];
        std::snprintf(extra, sizeof extra, ", relaxed to max|F| = %.3g; atom %zu (type 2) is the source, delta_d %.17g",
                      rp.relax.final.max_force, source + 1, delta_d);
        gp::lammps::write_data(data, rp.packing, start_title(spec, "relaxed packing") + extra, types);
      }
      std::cout << "N " << rp.packing.size() << " L " << rp.packing.box.L << " source " << source
                << " lammps_id " << source + 1 << '\n';
    } else if (!data.empty()) {
      const gp::Packing start = gp::add_defects(gp::generate_lattice(spec), spec);
      gp::validate(start);
      gp::lammps::write_data(data, start, start_title(spec, "start") + " (unrelaxed)");
      std::cout << "N " << start.size() << " L " << start.box.L << '\n';
    }
    if (!table.empty()) {
      std::vector<gp::lammps::TableSection> sections{{"HOOKE", 1.0}};
      if (response) {
        sections.push_back({"HOOKE_12", 1.0 + delta_d / 2});
        sections.push_back({"HOOKE_22", 1.0 + delta_d});
      }
      gp::lammps::write_table(table, spec.k, r_lo, table_n, sections);
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "write_start: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "write_start: failed: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
