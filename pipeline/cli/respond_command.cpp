#include "cli/respond_command.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common_options.hpp"
#include "cli/parameter_flags.hpp"
#include "cli/report.hpp"
#include "io/output_path.hpp"
#include "io/import_packing.hpp"
#include "io/packing_file.hpp"
#include "io/response_file.hpp"
#include "results/results_json.hpp"
#include "stages/ensemble_stage.hpp"
#include "run/interrupt.hpp"
#include "workflow/derived_sizes.hpp"
#include "workflow/tolerances.hpp"

namespace gp::cli {
namespace {

struct RespondOptions {
  std::string packing;
  std::string out;
  bool relax = false;  // relax the packing (to its f_tol, or a tighter --f-tol) before the response
  bool json = false;
  std::unique_ptr<ParameterFlags> flags;  // the response parameters (workflow/parameters.hpp)
};

// A depth of one run: its background, the headline cut's features and, per coarse-graining
// width, the shape and widths (the sensitivity of the verdict to w).
nlohmann::json depth_json(const DepthMaps& d, double force, Baseline baseline) {
  nlohmann::json widths = nlohmann::json::array();
  for (const WidthProfiles& wp : d.widths) {
    const CutFeatures f = cut_features(d, wp.cut, force, baseline);
    widths.push_back({{"width", wp.width},
                      {"shape", f.shape.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.shape)},
                      {"W", json_number(f.width)},
                      {"delta_r_peak", json_number(f.delta_r_peak)}});
  }
  return {{"depth", d.depth},
          {"background", d.background},
          {"central_cut", features_json(cut_features(d, d.cut, force, baseline))},
          {"coarse_graining", widths}};
}

nlohmann::json summary_json(const ResponseResult& r, const std::string& law, const std::string& out, Baseline baseline) {
  nlohmann::json runs = nlohmann::json::array();
  for (const ResponseRun& run : r.runs) {
    nlohmann::json depths = nlohmann::json::array();
    for (const DepthMaps& d : run.depths) depths.push_back(depth_json(d, run.force, baseline));
    runs.push_back({{"method", to_string(run.method)},
                    {"delta_d", run.delta_d},
                    {"F", run.force},
                    {"iterations", run.iterations},
                    {"residual", run.residual},
                    {"seconds", run.seconds},
                    {"contacts_broken", run.contacts_broken},
                    {"contacts_made", run.contacts_made},
                    {"max_displacement", run.max_displacement},
                    {"sum_rule", sum_rule_json(run.sum_rule)},
                    {"linear_difference", json_number(run.linear_difference)},
                    {"nonlinear_regime", outside_linear_regime(run)},
                    {"depths", depths}});
  }
  return {{"law", law},        {"source_kind", to_string(r.source_kind)}, {"axis", axis_name(r.axis)},
          {"source", r.centre}, {"sources", r.sources.size()},              {"slab", r.slab},
          {"runs", runs},       {"out", out}};
}

// relax: the packing is relaxed with FIRE to `target`'s f_tol unless it meets it already.
void relax_first(RelaxedPacking& rp, const PackingSpec& target, const std::string& path) {
  const double before = rp.relax.final.max_force;
  if (before < target.fire.f_tol) return;
  PackingSpec spec = target;
  spec.fire.cancel = &interrupt_flag();
  rp = relax_packing(std::move(rp.packing), spec, path + ", --relax");
  std::cerr << "greenpack: relaxed " << path << " first (--relax): max|F| " << before << " -> "
            << rp.relax.final.max_force << " in " << rp.relax.iterations << " FIRE steps\n";
}

void run(RespondOptions& o) {
  if (!o.out.empty()) io::check_output_path(o.out, {o.packing});
  if (!o.out.empty() && o.relax) io::check_output_path(relaxed_packing_path(o.out), {o.packing, o.out});
  // Without --relax, a packing out of equilibrium at its own f_tol is refused (FileError, exit 2);
  // with --law, at that law's forces (prepare_packing).
  const bool own_law = !o.flags->value("packing.law");
  RelaxedPacking rp = io::read_any_packing(o.packing, {.require_equilibrium = !o.relax && own_law});
  Workflow w = respond_workflow(*o.flags, rp, o.packing, o.relax);
  prepare_packing(rp, w.packing, o.packing, o.relax);
  ResponseSpec& spec = w.response;
  spec.fire.cancel = &interrupt_flag();
  spec.cg.cancel = &interrupt_flag();
  const ResponseResult result = compute_response(rp, spec, o.packing);
  if (!o.out.empty()) save_response(o.out, result, spec, rp, o.packing, o.relax);
  const nlohmann::json j = summary_json(result, rp.spec.law, o.out, w.analysis.baseline);
  if (o.json) {
    std::cout << j.dump() << '\n';
    return;
  }
  std::cout << "response of " << o.packing << ": source " << j["source"] << ", slab " << result.slab << " d\n";
  for (const auto& run : j["runs"]) {
    nlohmann::json flat = run;
    flat.erase("depths");
    print_table(std::cout, "run", flat);
    for (const auto& d : run["depths"]) std::cout << "  h = " << d["depth"] << ": " << d["central_cut"].dump() << '\n';
  }
}

}  // namespace

Workflow respond_workflow(const ParameterFlags& flags, const RelaxedPacking& rp, const std::string& packing_path,
                          bool relax) {
  // The response parameters by the rules of a workflow's (workflows/README.md): flags as given,
  // the others from the preset (--accuracy, default "default") or their defaults, ranges
  // relative to this packing's box, the re-relaxation tolerance by the one rule of `run`.
  Workflow w;
  w.packing = rp.spec;
  if (const auto a = flags.value("accuracy")) w.accuracy = std::get<std::string>(*a);
  const ParameterSpec& accuracy = *find_parameter("accuracy");
  check_range(accuracy, w.accuracy, {}, flags.origin("accuracy"));
  const AccuracyPreset preset = *accuracy_preset(w.accuracy);
  BoxContext box;
  box.L = rp.packing.box.L;
  box.L_of = "the packing's box";
  box.sites = rp.spec.sites();
  flags.apply(w, preset, box);
  for (std::string_view key : source_keys)  // each kind of source has its own flags
    if (flags.value(key))
      if (const std::string problem = source_key_problem(key, w.response.source); !problem.empty())
        flags.origin(key).fail(problem);
  ToleranceInputs tolerances{std::nullopt, flags.origin("perturb.f_tol"), {packing_path, "f_tol"}, "the packing's f_tol"};
  if (const auto f = flags.value("perturb.f_tol")) tolerances.rerelax = std::get<double>(*f);
  // relax relaxes the packing to a tighter --f-tol too, which then is the packing's f_tol.
  if (relax && tolerances.rerelax) w.packing.fire.f_tol = std::min(w.packing.fire.f_tol, *tolerances.rerelax);
  w.response.fire = w.packing.fire;
  w.response.fire.skin = std::get<double>(default_value(*find_parameter("relax.skin"), preset));
  resolve_response_tolerances(w, preset, tolerances);
  check_response_sizes(w.response, {rp.packing.box.L}, [&](std::string_view key) { return flags.origin(key); });
  return w;
}

std::filesystem::path relaxed_packing_path(const std::filesystem::path& out) {
  std::filesystem::path p = out;
  return p.replace_extension(".packing.h5");
}

void save_response(const std::filesystem::path& out, const ResponseResult& result, const ResponseSpec& spec,
                   const RelaxedPacking& rp, const std::string& packing_path, bool relaxed) {
  if (!relaxed) return io::write_response_file(out, result, spec, rp, packing_path);
  const std::filesystem::path packing = relaxed_packing_path(out);
  io::write_packing_file(packing, rp);
  io::write_response_file(out, result, spec, rp, packing.filename().string());
}

void prepare_packing(RelaxedPacking& rp, const PackingSpec& target, const std::string& path, bool relax) {
  io::use_contact_law(rp, target.law, !relax, path);
  if (relax) relax_first(rp, target, path);
}

void add_respond_command(CLI::App& app) {
  auto o = std::make_shared<RespondOptions>();
  CLI::App* cmd = app.add_subcommand("respond", "Stress response of a relaxed packing file");
  cmd->add_option("packing", o->packing, "Packing file: from `greenpack packing --out`, or HDF5 with /positions, /diameters and L, LAMMPS data, extended XYZ")->required();
  o->flags = std::make_unique<ParameterFlags>(*cmd, respond_command);
  o->flags->show_default("packing.law", "the packing's own");
  cmd->add_option("--out", o->out, "Response file to write (HDF5; default: none)")->check(non_empty_path());
  cmd->add_flag("--relax", o->relax,
                "Relax the packing with FIRE to its f_tol (or a tighter --f-tol) first; without it a packing out of "
                "equilibrium is refused");
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  cmd->callback([o] { run(*o); });
}

}  // namespace gp::cli
