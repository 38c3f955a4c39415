#include "run/run_outputs.hpp"

#include <cmath>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/results_file.hpp"

namespace gp {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json estimate(const analysis::Estimate& e) {
  return {{"mean", number(e.mean)}, {"error", number(e.error)}, {"n", e.n}};
}

nlohmann::json cw_json(const std::optional<analysis::CwFit>& f) {
  if (!f) return nullptr;
  return {{"c_prime", number(f->c_prime)}, {"c_prime_error", number(f->c_prime_error)},
          {"omega", number(f->omega)},     {"omega_error", number(f->omega_error)},
          {"amplitude", number(f->amplitude)}, {"converged", f->converged},
          {"well_determined", analysis::well_determined(*f)}};
}

nlohmann::json power_json(const std::optional<analysis::PowerLawFit>& f) {
  if (!f) return nullptr;
  return {{"A", number(f->prefactor)}, {"p", number(f->exponent)}, {"p_error", number(f->exponent_error)},
          {"verdict", std::string(analysis::to_string(analysis::classify_exponent(*f)))}};
}

}  // namespace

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
    for (const ResponseSummary& s : c.responses) {
      nlohmann::json depths = nlohmann::json::array();
      for (const DepthSummary& d : s.depths)
        depths.push_back({{"depth", d.depth},
                          {"shape", d.features.shape},
                          {"double_peaked_realisations", d.double_peaked},
                          {"peak_x", d.features.peak_x},
                          {"peak_height", d.features.peak_height},
                          {"W", number(d.features.width)},
                          {"delta_r_peak", number(d.features.delta_r_peak)},
                          {"cw", cw_json(d.cw)},
                          {"boussinesq_l2", number(d.boussinesq_l2)},
                          {"boussinesq_peak_ratio", number(d.boussinesq_peak_ratio)}});
      responses.push_back({{"method", s.method},
                           {"delta_d", s.delta_d},
                           {"F", s.force},
                           {"realisations", s.realisations},
                           {"contacts_broken", s.contacts_broken},
                           {"contacts_made", s.contacts_made},
                           {"solver_seconds", s.solver_seconds},
                           {"solver_iterations", s.solver_iterations},
                           {"cw_global", cw_json(s.cw_global)},
                           {"W_power_law", power_json(s.width_power)},
                           {"delta_r_power_law", power_json(s.separation_power)},
                           {"depths", depths}});
    }
    configs.push_back({{"name", c.name},
                       {"removed", c.removed},
                       {"realisations_ok", c.realisations_ok},
                       {"realisations_failed", c.realisations_failed},
                       {"z", estimate(c.z)},
                       {"z_nr", estimate(c.z_nr)},
                       {"f_av", estimate(c.f_av)},
                       {"rattlers", estimate(c.rattlers)},
                       {"relax_seconds", estimate(c.relax_seconds)},
                       {"responses", responses},
                       {"realisations", realisations}});
  }
  nlohmann::json outcomes = report.outcomes;
  return {{"workflow", r.workflow_name},
          {"configs", configs},
          {"stage_seconds", r.stage_seconds},
          {"stage_outcomes", outcomes},
          {"wall_seconds", report.wall_seconds},
          {"failed", report.failed},
          {"failures", r.failures},
          {"interrupted", report.interrupted},
          {"ranks", report.ranks}};
}

std::string profiles_csv(const EnsembleResults& results) {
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
  return s.str();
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
