#include "run/run_outputs.hpp"


#include "io/atomic_file.hpp"
#include "kernels/generation/random_packing.hpp"
#include "io/results_file.hpp"

#include "results/profiles_csv.hpp"
#include "results/results_json.hpp"

namespace gp {

nlohmann::json summary_json(const RunReport& report) {
  const EnsembleResults& r = report.results;
  nlohmann::json configs = nlohmann::json::array();
  for (std::size_t ci = 0; ci < r.configs.size(); ++ci) {
    const ConfigSummary& c = r.configs[ci];
    nlohmann::json realisations = nlohmann::json::array();  // which MPI rank computed each
    if (ci < report.realisation_ranks.size())
      for (std::size_t i = 0; i < report.realisation_ranks[ci].size(); ++i)
        realisations.push_back({{"index", i}, {"rank", report.realisation_ranks[ci][i]}});
    nlohmann::json responses = nlohmann::json::array();
    for (const ResponseSummary& s : c.responses) responses.push_back(response_summary_json(s));
    configs.push_back({{"name", c.name},
                       {"removed", c.removed},
                       {"realisations_ok", c.realisations_ok},
                       {"realisations_failed", c.realisations_failed},
                       {"z", estimate_json(c.z)},
                       {"z_nr", estimate_json(c.z_nr)},
                       {"f_av", estimate_json(c.f_av)},
                       {"pressure", estimate_json(c.pressure)},
                       {"delta_z", estimate_json({c.z_nr.mean - z_isostatic, c.z_nr.error, c.z_nr.n})},
                       {"rattlers", estimate_json(c.rattlers)},
                       {"relax_seconds", estimate_json(c.relax_seconds)},
                       {"responses", responses},
                       {"realisations", realisations}});
  }
  nlohmann::json outcomes = report.outcomes;
  return {{"workflow", r.workflow_name},
          {"analysis", analysis_record_json(r.analysis)},
          {"configs", configs},
          {"stage_seconds", r.stage_seconds},
          {"stage_outcomes", outcomes},
          {"wall_seconds", report.wall_seconds},
          {"failed", report.failed},
          {"failures", r.failures},
          {"interrupted", report.interrupted},
          {"ranks", report.ranks}};
}

void write_run_outputs(const std::filesystem::path& dir, const RunReport& report) {
  const std::filesystem::path results_path = dir / "results.h5";
  const std::string results = io::results_file_image(results_path, report.results);
  io::AtomicFile files[] = {io::AtomicFile(dir / "summary.json"), io::AtomicFile(dir / "profiles.csv"),
                            io::AtomicFile(results_path)};
  files[0].write(summary_json(report).dump(2) + "\n");
  files[1].write(profiles_csv(report.results));
  files[2].write(results);
  for (io::AtomicFile& f : files) f.sync();
  for (io::AtomicFile& f : files) f.commit();
}

}  // namespace gp
