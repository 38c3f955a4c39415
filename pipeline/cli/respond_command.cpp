#include "cli/respond_command.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common_options.hpp"
#include "cli/parameter_flags.hpp"
#include "cli/report.hpp"
#include "io/packing_file.hpp"
#include "io/response_file.hpp"
#include "run/ensemble.hpp"
#include "workflow/derived_sizes.hpp"
#include "workflow/tolerances.hpp"

namespace gp::cli {
namespace {

struct RespondOptions {
  std::string packing;
  std::string out;
  bool json = false;
  std::unique_ptr<ParameterFlags> flags;  // the response parameters (workflow/parameters.hpp)
};

nlohmann::json peaks_json(const Profile1D& cut) {
  const CutFeatures f = cut_features(cut);
  nlohmann::json j = {{"shape", f.shape}};
  if (f.shape == "undetermined") {
    j["error"] = f.note;
    return j;
  }
  nlohmann::json peaks = nlohmann::json::array();
  for (std::size_t i = 0; i < f.peak_x.size(); ++i)
    peaks.push_back({{"x", f.peak_x[i]}, {"height", f.peak_height[i]}, {"fwhm", f.peak_fwhm[i]}});
  j["peaks"] = peaks;
  j["W"] = f.width;
  if (f.shape == "double") j["delta_r_peak"] = f.delta_r_peak;
  return j;
}

nlohmann::json summary_json(const ResponseResult& r, const std::string& law, const std::string& out) {
  nlohmann::json runs = nlohmann::json::array();
  for (const ResponseRun& run : r.runs) {
    nlohmann::json depths = nlohmann::json::array();
    for (const DepthMaps& d : run.depths) depths.push_back({{"depth", d.depth}, {"central_cut", peaks_json(d.cut)}});
    runs.push_back({{"method", to_string(run.method)},
                    {"delta_d", run.delta_d},
                    {"F", run.force},
                    {"iterations", run.iterations},
                    {"residual", run.residual},
                    {"seconds", run.seconds},
                    {"contacts_broken", run.contacts_broken},
                    {"contacts_made", run.contacts_made},
                    {"max_displacement", run.max_displacement},
                    {"depths", depths}});
  }
  return {{"law", law},        {"source_kind", to_string(r.source_kind)}, {"axis", axis_name(r.axis)},
          {"source", r.centre}, {"sources", r.sources.size()},              {"slab", r.slab},
          {"runs", runs},       {"out", out}};
}

void run(RespondOptions& o) {
  const RelaxedPacking rp = io::read_packing_file(o.packing);
  // The response parameters by the rules of a workflow's (workflows/README.md): flags as given,
  // the others from the preset (--accuracy, default "default") or their defaults, ranges
  // relative to this packing's box, the re-relaxation tolerance by the one rule of `run`.
  Workflow w;
  w.packing = rp.spec;
  if (const auto a = o.flags->value("accuracy")) w.accuracy = std::get<std::string>(*a);
  const ParameterSpec& accuracy = *find_parameter("accuracy");
  check_range(accuracy, w.accuracy, {}, o.flags->origin("accuracy"));
  const AccuracyPreset preset = *accuracy_preset(w.accuracy);
  BoxContext box;
  box.L = rp.packing.box.L;
  box.L_of = "the packing's box";
  box.sites = rp.spec.sites();
  o.flags->apply(w, preset, box);
  for (std::string_view key : source_keys)  // each kind of source has its own flags
    if (o.flags->value(key))
      if (const std::string problem = source_key_problem(key, w.response.source); !problem.empty())
        o.flags->origin(key).fail(problem);
  w.response.fire = rp.spec.fire;
  w.response.fire.skin = std::get<double>(default_value(*find_parameter("relax.skin"), preset));
  ToleranceInputs tolerances{std::nullopt, o.flags->origin("perturb.f_tol"), {o.packing, "f_tol"}, "the packing's f_tol"};
  if (const auto f = o.flags->value("perturb.f_tol")) tolerances.rerelax = std::get<double>(*f);
  resolve_response_tolerances(w, preset, tolerances);
  check_response_sizes(w.response, {rp.packing.box.L}, [&](std::string_view key) { return o.flags->origin(key); });
  const ResponseSpec& spec = w.response;
  const ResponseResult result = compute_response(rp, spec, o.packing);
  if (!o.out.empty()) io::write_response_file(o.out, result, spec, rp, o.packing);
  const nlohmann::json j = summary_json(result, rp.spec.law, o.out);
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

void add_respond_command(CLI::App& app) {
  auto o = std::make_shared<RespondOptions>();
  CLI::App* cmd = app.add_subcommand("respond", "Stress response of a relaxed packing file");
  cmd->add_option("packing", o->packing, "Packing file (from `greenpack packing --out`)")->required();
  o->flags = std::make_unique<ParameterFlags>(*cmd, respond_command);
  cmd->add_option("--out", o->out, "Response file to write (HDF5; default: none)")->check(non_empty_path());
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  cmd->callback([o] { run(*o); });
}

}  // namespace gp::cli
