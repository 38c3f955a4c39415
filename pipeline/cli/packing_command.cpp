#include "cli/packing_command.hpp"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/report.hpp"
#include "io/packing_file.hpp"

namespace gp::cli {
namespace {

struct PackingOptions {
  PackingSpec spec;
  std::string out;
  bool json = false;
};

nlohmann::json packing_json(const RelaxedPacking& rp, const std::string& out) {
  const auto& s = rp.stats;
  return {{"N", rp.packing.size()},
          {"L", rp.packing.box.L},
          {"phi", rp.packing.packing_fraction()},
          {"cells", rp.spec.cells},
          {"removed", rp.spec.remove},
          {"seed", rp.spec.seed},
          {"k", rp.spec.k},
          {"law", rp.spec.law},
          {"contacts", s.contacts},
          {"z", s.z},
          {"z_nr", s.z_nr},
          {"rattlers", s.rattlers},
          {"f_av", s.f_av},
          {"mean_overlap", s.mean_overlap},
          {"max_overlap", s.max_overlap},
          {"max_force", rp.relax.final.max_force},
          {"energy", rp.relax.final.energy},
          {"iterations", rp.relax.iterations},
          {"force_evals", rp.relax.force_evals},
          {"newton_steps", rp.relax.newton.steps},
          {"cg_iterations", rp.relax.newton.cg_iterations},
          {"neighbour_builds", rp.relax.neighbour_builds},
          {"seconds", rp.relax.seconds},
          {"out", out}};
}

void run(const PackingOptions& o) {
  o.spec.validate();
  const std::string context = "cells " + std::to_string(o.spec.cells) + ", remove " +
                              std::to_string(o.spec.remove) + ", seed " + std::to_string(o.spec.seed);
  const RelaxedPacking rp = make_relaxed_packing(o.spec, context);
  if (!o.out.empty()) io::write_packing_file(o.out, rp);
  const nlohmann::json j = packing_json(rp, o.out);
  if (o.json)
    std::cout << j.dump() << '\n';
  else
    print_table(std::cout, "packing", j);
}

}  // namespace

void add_packing_command(CLI::App& app) {
  auto opts = std::make_shared<PackingOptions>();
  CLI::App* cmd = app.add_subcommand("packing", "Generate, defect and relax one packing");
  // Ranges are checked by PackingSpec::validate, which names the parameter in its message.
  auto& s = opts->spec;
  cmd->add_option("--cells", s.cells, "FCC cells a side (N = 4 cells^3)")->capture_default_str();
  cmd->add_option("--phi", s.phi, "Volume fraction")->capture_default_str();
  cmd->add_option("--k", s.k, "Stiffness prefactor of the contact law")->capture_default_str();
  cmd->add_option("--law", s.law, "Contact law")->check(CLI::IsMember(contact_law_names()))->capture_default_str();
  cmd->add_option("--remove", s.remove, "Sites removed at random (M)")->capture_default_str();
  cmd->add_option("--seed", s.seed, "Seed for the removed sites")->capture_default_str();
  cmd->add_option("--f-tol", s.fire.f_tol, "FIRE tolerance on max|F|, k d")->capture_default_str();
  cmd->add_option("--max-steps", s.fire.max_steps, "FIRE step limit")->capture_default_str();
  cmd->add_option("--skin", s.fire.skin, "Neighbour-list skin, d")->capture_default_str();
  cmd->add_option("--newton-below", s.fire.newton.start_below,
                  "Newton steps once max|F| is below this, k d (0: FIRE alone)")->capture_default_str();
  cmd->add_option("--out", opts->out, "Packing file to write (HDF5)");
  cmd->add_flag("--json", opts->json, "Print the statistics as one JSON object");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace gp::cli
