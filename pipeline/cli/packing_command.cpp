#include "cli/packing_command.hpp"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common_options.hpp"
#include "kernels/core/format.hpp"
#include "kernels/generation/random_packing.hpp"
#include "cli/parameter_flags.hpp"
#include "cli/report.hpp"
#include "io/output_path.hpp"
#include "io/packing_file.hpp"
#include "run/interrupt.hpp"
#include "workflow/packing_protocol.hpp"

namespace gp::cli {
namespace {

struct PackingOptions {
  std::string out;
  bool json = false;
  std::unique_ptr<ParameterFlags> flags;  // the packing parameters (workflow/parameters.hpp)
};

nlohmann::json packing_json(const RelaxedPacking& rp, const std::string& out) {
  const auto& s = rp.stats;
  return {{"N", rp.packing.size()},
          {"L", rp.packing.box.L},
          {"phi", rp.packing.packing_fraction()},
          {"protocol", rp.spec.protocol},
          {"dispersity", rp.spec.dispersity},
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
          {"pressure", s.pressure},
          {"delta_z", s.z_nr - z_isostatic},
          {"jammed", is_jammed(s)},
          {"mean_overlap", s.mean_overlap},
          {"max_overlap", s.max_overlap},
          {"max_force", rp.relax.final.max_force},
          {"energy", rp.relax.final.energy},
          {"iterations", rp.relax.iterations},
          {"lbfgs_steps", rp.relax.lbfgs.steps},
          {"force_evals", rp.relax.force_evals},
          {"newton_steps", rp.relax.newton.steps},
          {"cg_iterations", rp.relax.newton.cg_iterations},
          {"neighbour_builds", rp.relax.neighbour_builds},
          {"seconds", rp.relax.seconds},
          {"out", out}};
}

void run(const PackingOptions& o) {
  if (!o.out.empty()) io::check_output_path(o.out, {});
  PackingSpec spec = packing_spec(*o.flags);
  spec.fire.cancel = &interrupt_flag();
  const RelaxedPacking rp = make_relaxed_packing(spec, packing_context(spec));
  if (!o.out.empty()) io::write_packing_file(o.out, rp);
  const nlohmann::json j = packing_json(rp, o.out);
  if (o.json)
    std::cout << j.dump() << '\n';
  else
    print_table(std::cout, "packing", j);
}

}  // namespace

PackingSpec packing_spec(const ParameterFlags& flags) {
  Workflow w;
  BoxContext box;
  flags.apply(w, *accuracy_preset(w.accuracy), box);  // cells first: --remove's bound is N
  box.sites = w.packing.sites();
  flags.apply(w, *accuracy_preset(w.accuracy), box);
  if (const auto q = protocol_problem(w.packing, [&](std::string_view key) { return flags.value(key).has_value(); },
                                      {}, 0.0))
    flags.origin(q->key).fail(q->problem);
  return w.packing;
}

std::string packing_context(const PackingSpec& spec) {
  if (spec.random())
    return "random " + spec.dispersity + " N " + std::to_string(spec.particles) + ", phi " + format_number(spec.phi) +
           ", seed " + std::to_string(spec.seed);
  return "cells " + std::to_string(spec.cells) + ", remove " + std::to_string(spec.remove) + ", seed " +
         std::to_string(spec.seed);
}

void add_packing_command(CLI::App& app) {
  auto opts = std::make_shared<PackingOptions>();
  CLI::App* cmd = app.add_subcommand("packing", "Generate, defect and relax one packing");
  opts->flags = std::make_unique<ParameterFlags>(*cmd, packing_command);
  cmd->add_option("--out", opts->out, "Packing file to write (HDF5; default: none)")->check(non_empty_path());
  cmd->add_flag("--json", opts->json, "Print the statistics as one JSON object");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace gp::cli
