#include "io/particle_export.hpp"

#include <cmath>

#include "io/hdf5_file.hpp"
#include "io/import_packing.hpp"
#include "kernels/interaction/contacts.hpp"
#include "kernels/core/format.hpp"
#include "kernels/stress/stress.hpp"

namespace gp::io {
namespace {

ParticleField field(std::string name, std::vector<std::string> columns, bool integer, std::string unit,
                    std::string meaning, std::vector<double> values) {
  return {std::move(name), std::move(columns), integer, std::move(unit), std::move(meaning), std::move(values)};
}

std::vector<double> flatten(const std::vector<SymTensor>& t) {
  std::vector<double> out;
  out.reserve(6 * t.size());
  for (const SymTensor& s : t) out.insert(out.end(), s.begin(), s.end());
  return out;
}

// The packing a response file was computed from: `given`, else its packing_file attribute as
// written, tried beside the response file first.
std::filesystem::path packing_of(const std::filesystem::path& response, const std::string& recorded,
                                 const std::filesystem::path& given) {
  if (!given.empty()) return given;
  const std::filesystem::path p(recorded);
  if (p.is_absolute()) return p;
  const std::filesystem::path beside = response.parent_path() / p;
  if (std::filesystem::exists(beside)) return beside;
  if (std::filesystem::exists(p)) return p;
  throw FileError(response.string() + ": its packing file '" + recorded +
                  "' is found neither beside it nor in the working directory (give it with --packing)");
}

}  // namespace

std::string ParticleField::text(std::size_t i, std::size_t c) const {
  const double v = values[width() * i + c];
  return integer ? std::to_string(std::llround(v)) : shortest_number(v);
}

ParticleTable particle_table(const RelaxedPacking& rp, const ResponseRun* run,
                             const std::vector<std::size_t>& sources, const std::string& origin) {
  const Packing& p = rp.packing;
  const std::size_t n = p.size();
  NeighbourList nlist(rp.spec.fire.skin);
  nlist.build(p);
  const ContactNetwork net = contact_network(p, nlist, rp.spec.contact_law());
  std::vector<double> contacts(net.degree.begin(), net.degree.end());
  std::vector<double> rattler(net.rattler.begin(), net.rattler.end());

  ParticleTable t;
  t.L = p.box.L;
  t.N = n;
  t.origin = origin;
  t.fields.push_back(field("position", {"x", "y", "z"}, false, "d", "centre in the box [0, L)", p.positions));
  t.fields.push_back(field("diameter", {"diameter"}, false, "d", "particle diameter", p.diameters));
  if (run) {
    if (run->displacement.size() != 3 * n || run->stress.size() != n)
      throw std::invalid_argument(origin + ": the response run has " + std::to_string(run->stress.size()) +
                                  " particles, the packing " + std::to_string(n));
    t.fields.push_back(field("displacement", {"dx", "dy", "dz"}, false, "d", "displacement by the response",
                             run->displacement));
    t.fields.push_back(field("stress", {"sxx", "syy", "szz", "sxy", "sxz", "syz"}, false, "k/d",
                             "per-particle stress change, positive in compression", flatten(run->stress)));
  } else {
    t.fields.push_back(field("stress", {"sxx", "syy", "szz", "sxy", "sxz", "syz"}, false, "k/d",
                             "per-particle stress, positive in compression",
                             flatten(per_particle_stress(p, nlist, HookeanContact{rp.spec.k}, volume_per_particle(p)))));
  }
  t.fields.push_back(field("contacts", {"contacts"}, true, "1", "contacts of the particle (r_ij < d_ij)",
                           std::move(contacts)));
  t.fields.push_back(field("rattler", {"rattler"}, true, "1", "1: rattler (fewer than 4 contacts, iteratively)",
                           std::move(rattler)));
  if (run) {
    std::vector<double> source(n, 0.0);
    for (std::size_t s : sources) {
      if (s >= n) throw std::invalid_argument(origin + ": source index " + std::to_string(s) + " is not a particle");
      source[s] = 1.0;
    }
    t.fields.push_back(field("source", {"source"}, true, "1", "1: inflated source particle", std::move(source)));
  }
  return t;
}

ParticleTable particle_table_of_file(const std::filesystem::path& file, std::size_t run,
                                     const std::filesystem::path& packing) {
  if (!is_greenpack_file(file, "response")) {  // a packing, greenpack's or from elsewhere (import_packing.hpp)
    if (run != 0) throw FileError(file.string() + ": a packing file has no response run " + std::to_string(run));
    return particle_table(read_any_packing(file), nullptr, {}, file.string());
  }
  H5::H5File f = open_for_reading(file);
  const H5::Group g = f.openGroup("response");
  const std::size_t runs = static_cast<std::size_t>(get_int(g, "runs"));
  if (run >= runs)
    throw FileError(where(g) + ": run " + std::to_string(run) + " asked for, the file has " + std::to_string(runs));
  const RelaxedPacking rp = read_any_packing(packing_of(file, get_string(g, "packing_file"), packing));
  const std::size_t n = rp.packing.size();
  if (static_cast<std::size_t>(get_int(g, "N")) != n)
    throw FileError(where(g) + ": N = " + std::to_string(get_int(g, "N")) + " but its packing has " +
                    std::to_string(n) + " particles");
  const H5::Group rg = g.openGroup("run_" + std::to_string(run));
  ResponseRun r;
  r.displacement = read_matrix(rg, "displacement", 3, nullptr);
  const std::vector<double> stress = read_matrix(rg, "stress", 6, nullptr);
  r.stress.resize(stress.size() / 6);
  for (std::size_t i = 0; i < r.stress.size(); ++i)
    for (std::size_t c = 0; c < 6; ++c) r.stress[i][c] = stress[6 * i + c];
  std::vector<std::size_t> sources;
  for (double s : read_matrix(g, "sources", 1, nullptr)) sources.push_back(static_cast<std::size_t>(s));
  try {
    return particle_table(rp, &r, sources, file.string() + " run " + std::to_string(run));
  } catch (const std::invalid_argument& e) {
    throw FileError(e.what());
  }
}

}  // namespace gp::io
