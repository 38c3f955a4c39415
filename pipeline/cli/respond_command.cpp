#include "cli/respond_command.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/report.hpp"
#include "io/packing_file.hpp"
#include "io/response_file.hpp"
#include "run/ensemble.hpp"
#include "workflow/accuracy.hpp"

namespace gp::cli {
namespace {

struct RespondOptions {
  std::string packing;
  std::string out;
  std::string method = "linear";
  std::string source = "inflation";
  std::string axis = "z";
  double f_tol = 0;  // 0: the packing's own f_tol, or the preset's
  bool no_precondition = false;
  std::string accuracy;  // empty: no preset (workflow/accuracy.hpp)
  // Whether the solver flags were given: they win over a preset.
  const CLI::Option* cg_tol_flag = nullptr;
  const CLI::Option* precondition_flag = nullptr;
  // The amplitude flags of the two kinds of source, to refuse the one that does not apply.
  const CLI::Option* delta_d_flag = nullptr;
  const CLI::Option* force_flag = nullptr;
  const CLI::Option* axis_flag = nullptr;
  bool json = false;
  ResponseSpec spec;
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
  ResponseSpec& spec = o.spec;
  if (o.method == "linear")
    spec.methods = {ResponseMethod::linear};
  else if (o.method == "nonlinear")
    spec.methods = {ResponseMethod::nonlinear};
  else
    spec.methods = {ResponseMethod::linear, ResponseMethod::nonlinear};
  spec.source = parse_source_kind(o.source);
  spec.axis = parse_axis(o.axis);
  if (spec.source == SourceKind::inflation && (o.force_flag->count() || o.axis_flag->count()))
    throw std::invalid_argument("--force and --axis apply to --source point or dipole, not inflation");
  if (spec.source != SourceKind::inflation && o.delta_d_flag->count())
    throw std::invalid_argument("--delta-d applies to --source inflation; a " + o.source + " source takes --force");
  spec.fire = rp.spec.fire;
  spec.cg.precondition = !o.no_precondition;
  if (!o.accuracy.empty()) {  // as in a workflow: the preset fills what the flags leave open
    const AccuracyPreset preset = *accuracy_preset(o.accuracy);
    if (o.cg_tol_flag->count() == 0) spec.cg.rel_tol = preset.cg_tol;
    if (o.precondition_flag->count() == 0) spec.cg.precondition = preset.precondition;
    spec.fire.f_tol = std::max(spec.fire.f_tol, preset.f_tol);  // never below the packing's own
    spec.fire.skin = preset.skin;
  }
  if (o.f_tol > 0) spec.fire.f_tol = o.f_tol;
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
  o->delta_d_flag = cmd->add_option("--delta-d", o->spec.delta_d, "Source inflations, comma separated")
                        ->delimiter(',')
                        ->capture_default_str();
  cmd->add_option("--method", o->method, "linear | nonlinear | both")
      ->check(CLI::IsMember({"linear", "nonlinear", "both"}))
      ->capture_default_str();
  cmd->add_option("--depths", o->spec.depths, "Map depths h, d, comma separated")->delimiter(',');
  cmd->add_option("--source", o->source, "What perturbs the packing: inflation | point | dipole")
      ->check(CLI::IsMember({"inflation", "point", "dipole"}))
      ->capture_default_str();
  o->force_flag = cmd->add_option("--force", o->spec.force, "Point or dipole forces F, k d, comma separated")
                      ->delimiter(',')
                      ->capture_default_str();
  o->axis_flag = cmd->add_option("--axis", o->axis, "Direction of the point force or dipole: x | y | z")
                     ->check(CLI::IsMember({"x", "y", "z"}))
                     ->capture_default_str();
  cmd->add_option("--radius", o->spec.radius, "Inflation: source radius, d (0: the central particle)")->capture_default_str();
  cmd->add_option("--pixel", o->spec.pixel, "Map pixel, d")->capture_default_str();
  cmd->add_option("--strip", o->spec.strip, "Central-cut strip width, d")->capture_default_str();
  cmd->add_option("--slab", o->spec.slab, "Slab thickness, d (0: a/2 for lattices, 1 otherwise)")->capture_default_str();
  cmd->add_option("--gaussian", o->spec.gaussian_width, "Gaussian coarse-graining width, d (0: none)")->capture_default_str();
  o->cg_tol_flag = cmd->add_option("--cg-tol", o->spec.cg.rel_tol, "Linear solve relative residual")->capture_default_str();
  o->precondition_flag = cmd->add_flag("--no-precondition", o->no_precondition, "Plain CG instead of block-Jacobi");
  cmd->add_option("--accuracy", o->accuracy,
                  "Solver preset as in workflows (fast, default, reference); --cg-tol, --no-precondition, --f-tol win")
      ->check(CLI::IsMember(accuracy_names()));
  cmd->add_option("--f-tol", o->f_tol, "Nonlinear FIRE tolerance (default: the packing's)");
  cmd->add_option("--out", o->out, "Response file to write (HDF5)");
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  cmd->callback([o] { run(*o); });
}

}  // namespace gp::cli
