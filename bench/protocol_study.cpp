// protocol_study: which generation protocol reproduces the paper's Table 1?
// For every protocol given and every configuration Ci (M = 500 i sites removed from the
// n-cell FCC at phi = 0.742), prepares the packing with gp::prepare_defected, relaxes it with
// FIRE 2.0 to f_tol (default 1e-13) and prints one Markdown table row: z, z_nr, rattlers,
// f_av beside the paper's z, and the preparation and relaxation times. See docs/protocols.md.
//
//   protocol_study [--threads N] [--cells 16] [--configs 0,2,4,6,8,10,12] [--seeds 1]
//                  [--remove M1,M2,...] [--f-tol 1e-13] --protocol SPEC [--protocol SPEC ...]
// (--remove replaces the Ci by explicit numbers of removed sites; paper z is then -1.)
// SPEC is a kind followed by comma-separated key=value settings, e.g.
//   plain | jitter,a=0.2 | anneal,T=1e-3,t=200,g=0.05 | stepwise,phi0=0.64,dphi=0.005,a=0.1
// keys: a (jitter), T (temperature), t (anneal_time), g (damping), dt (md_dt), phi0, dphi, tol
// (step_f_tol), fixed (1: stepwise removal at the lattice's box, phi0 = phi N'/N).
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/interaction/contacts.hpp"
#include "kernels/minimise/fire.hpp"
#include "kernels/generation/generation.hpp"
#include "kernels/generation/lattice.hpp"

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

gp::GenerationProtocol parse_protocol(const std::string& spec) {
  const auto parts = split(spec, ',');
  if (parts.empty()) throw std::invalid_argument("empty --protocol");
  gp::GenerationProtocol g;
  g.kind = gp::parse_generation_kind(parts[0]);
  for (std::size_t k = 1; k < parts.size(); ++k) {
    const auto eq = parts[k].find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--protocol setting '" + parts[k] + "' needs key=value");
    const std::string key = parts[k].substr(0, eq);
    const double value = std::stod(parts[k].substr(eq + 1));
    if (key == "a") g.jitter = value;
    else if (key == "T") g.temperature = value;
    else if (key == "t") g.anneal_time = value;
    else if (key == "g") g.damping = value;
    else if (key == "dt") g.md_dt = value;
    else if (key == "phi0") g.phi_start = value;
    else if (key == "dphi") g.phi_step = value;
    else if (key == "tol") g.step_f_tol = value;
    else if (key == "fixed") g.fixed_box = value != 0;
    else throw std::invalid_argument("--protocol key '" + key + "' unknown");
  }
  g.validate();
  return g;
}

double paper_z(int i) {
  static const std::map<int, double> table{{0, 12}, {2, 11.85}, {4, 11.71}, {6, 11.22},
                                           {8, 10.68}, {10, 10.29}, {12, 8.92}};
  const auto it = table.find(i);
  return it == table.end() ? -1 : it->second;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0, cells = 16;
  std::vector<int> configs{0, 2, 4, 6, 8, 10, 12};
  std::vector<std::size_t> removes;  // --remove: explicit M values instead of Ci
  std::vector<std::uint64_t> seeds{1};
  std::vector<std::string> specs;
  double f_tol = 1e-13;
  try {
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      auto value = [&]() -> std::string {
        if (a + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
        return argv[++a];
      };
      if (arg == "--threads") threads = std::stoi(value());
      else if (arg == "--cells") cells = std::stoi(value());
      else if (arg == "--configs") {
        configs.clear();
        for (const auto& c : split(value(), ',')) configs.push_back(std::stoi(c));
      } else if (arg == "--seeds") {
        seeds.clear();
        for (const auto& c : split(value(), ',')) seeds.push_back(std::stoull(c));
      } else if (arg == "--remove") {
        for (const auto& c : split(value(), ',')) removes.push_back(std::stoull(c));
      } else if (arg == "--f-tol") f_tol = std::stod(value());
      else if (arg == "--protocol") specs.push_back(value());
      else throw std::invalid_argument("unknown argument " + arg);
    }
    if (specs.empty()) specs.push_back("plain");
    std::vector<gp::GenerationProtocol> protocols;
    for (const auto& s : specs) protocols.push_back(parse_protocol(s));

    std::unique_ptr<tbb::global_control> cap;
    if (threads > 0)
      cap = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(threads));
    const double phi = 0.742;
    const gp::HookeanContact contact{1.0};
    gp::FireParams fire;
    fire.f_tol = f_tol;
    const gp::Packing lattice = gp::make_fcc({cells, phi});

    std::printf("| protocol | config | M | N' | seed | z | z_nr | rattlers | f_av | paper z | prep s | relax s | FIRE steps |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::fflush(stdout);
    // Each case: (label, M, paper z or -1).
    struct Case {
      std::string name;
      std::size_t remove;
      double paper;
    };
    std::vector<Case> cases;
    if (removes.empty())
      for (int i : configs)
        cases.push_back({i == 0 ? std::string("FCC") : std::string("C").append(std::to_string(i)),
                         static_cast<std::size_t>(500 * i), paper_z(i)});
    else
      for (std::size_t m : removes) cases.push_back({std::string("M=").append(std::to_string(m)), m, -1});
    for (const auto& protocol : protocols)
      for (const Case& cs : cases)
        for (std::uint64_t seed : seeds) {
          const std::size_t remove = cs.remove;
          const auto t0 = std::chrono::steady_clock::now();
          gp::Packing p = gp::prepare_defected(lattice, remove, seed, phi, protocol, contact, fire);
          const double prep =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const gp::FireResult r = gp::minimise_fire(p, contact, fire);
          std::string status;
          if (!r.converged()) {
            status = " (";
            status += r.describe(fire);
            status += ")";
          }
          gp::NeighbourList nlist(fire.skin);
          nlist.build(p);
          const gp::ContactStats st = gp::contact_statistics(p, nlist, contact);
          std::printf("| %s | %s | %zu | %zu | %llu | %.3f | %.3f | %zu | %.3e | %.2f | %.1f | %.1f | %zu%s |\n",
                      protocol.label().c_str(), cs.name.c_str(), remove, p.size(),
                      static_cast<unsigned long long>(seed), st.z, st.z_nr, st.rattlers, st.f_av,
                      cs.paper, prep, r.seconds, r.iterations, status.c_str());
          std::fflush(stdout);
        }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protocol_study: %s\n", e.what());
    return 2;
  }
  return 0;
}
