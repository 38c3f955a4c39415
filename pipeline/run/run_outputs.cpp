#include "run/run_outputs.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "results/results_json.hpp"

namespace gp {

nlohmann::json summary_json(const RunReport& report) {
  const EnsembleResults& r = report.results;
  nlohmann::json configs = nlohmann::json::array();
  for (const ConfigSummary& c : r.configs) {
    nlohmann::json responses = nlohmann::json::array();
    for (const ResponseSummary& s : c.responses) responses.push_back(response_summary_json(s));
    configs.push_back({{"name", c.name},
                       {"removed", c.removed},
                       {"realisations_ok", c.realisations_ok},
                       {"realisations_failed", c.realisations_failed},
                       {"z", estimate_json(c.z)},
                       {"z_nr", estimate_json(c.z_nr)},
                       {"f_av", estimate_json(c.f_av)},
                       {"rattlers", estimate_json(c.rattlers)},
                       {"relax_seconds", estimate_json(c.relax_seconds)},
                       {"responses", responses}});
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
          {"interrupted", report.interrupted}};
}

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error(path.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

void write_summary(const std::filesystem::path& path, const RunReport& report) {
  write_text_atomically(path, summary_json(report).dump(2) + "\n");
}

void write_profiles_csv(const std::filesystem::path& path, const EnsembleResults& results) {
  std::ostringstream s;
  s.precision(17);
  s << "config,method,delta_d,profile,depth,x,value,error\n";
  for (const ConfigSummary& c : results.configs)
    for (const ResponseSummary& r : c.responses)
      for (const DepthSummary& d : r.depths)
        for (const auto& [kind, p] : {std::pair{"cut", &d.cut}, std::pair{"radial", &d.radial}})
          for (std::size_t i = 0; i < p->x.size(); ++i) {
            s << c.name << ',' << r.method << ',' << r.delta_d << ',' << kind << ',' << d.depth << ',' << p->x[i]
              << ',' << p->value[i] << ',';
            if (i < p->error.size()) s << p->error[i];
            s << '\n';
          }
  write_text_atomically(path, s.str());
}

}  // namespace gp
