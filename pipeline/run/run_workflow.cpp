#include "run/run_workflow.hpp"

#include <tbb/flow_graph.h>

#include <atomic>
#include <chrono>

#include "io/packing_file.hpp"
#include "io/response_file.hpp"
#include "run/ensemble.hpp"
#include "run/progress.hpp"

namespace gp {
namespace {

std::atomic<bool> interrupt_requested{false};

const std::vector<std::string> stage_names = {"generate", "defect", "relax", "perturb", "stress", "fit"};

std::vector<RealisationPtr> plan(const Workflow& w, const RunOptions& o) {
  std::vector<RealisationPtr> out;
  for (std::size_t c = 0; c < w.configs.size(); ++c)
    for (std::size_t r = 0; r < w.realisations; ++r) {
      auto u = std::make_shared<Realisation>();
      u->config = c;
      u->index = r;
      u->spec = w.packing;
      u->spec.remove = w.configs[c].removed;
      u->spec.seed = realisation_seed(w.seed, w.configs[c].removed, r);
      u->label = w.configs[c].name + ", realisation " + std::to_string(r);
      u->packing_key = packing_key(u->spec);
      u->packing_path = o.cache_dir / ("packing-" + u->packing_key.hash + ".h5");
      if (w.respond) {
        u->response_key = response_key(u->packing_key, w.response);
        u->response_path = o.cache_dir / ("response-" + u->response_key.hash + ".h5");
      }
      out.push_back(std::move(u));
    }
  return out;
}

class StageRunner {
 public:
  StageRunner(Progress& progress) : progress_(progress) {}

  // Runs body (returning "computed" or "cached") unless the realisation already failed or
  // the run was interrupted; records time and outcome; turns an exception into a failure.
  template <class Body>
  void operator()(const std::string& stage, Realisation& u, Body&& body) {
    std::string how;
    const auto t0 = std::chrono::steady_clock::now();
    if (!u.failure.empty()) {
      how = "skipped";
    } else if (interrupt_requested) {
      how = "skipped";
      u.failure = stage + " (" + u.label + "): interrupted";
    } else {
      try {
        how = body();
      } catch (const std::exception& e) {
        how = "failed";
        u.failure = std::string(e.what()).find(u.label) != std::string::npos
                        ? stage + ": " + e.what()
                        : stage + " (" + u.label + "): " + e.what();
        progress_.message("greenpack: failed: " + u.failure);
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    u.seconds[stage] += s;
    u.outcome[stage] = how;
    progress_.done(stage, u.label, how, s);
  }

 private:
  Progress& progress_;
};

}  // namespace

void request_interrupt() { interrupt_requested = true; }

RunReport run_workflow(const Workflow& w, const RunOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  interrupt_requested = false;
  std::filesystem::create_directories(o.cache_dir);
  std::filesystem::create_directories(o.out_dir);
  std::vector<RealisationPtr> units = plan(w, o);
  Progress progress(stage_names, units.size(), o.quiet);
  StageRunner stage(progress);
  auto cached = [](const std::filesystem::path& p) { return !p.empty() && std::filesystem::exists(p); };

  using Node = tbb::flow::function_node<RealisationPtr, RealisationPtr>;
  tbb::flow::graph g;
  Node generate(g, tbb::flow::unlimited, [&](RealisationPtr u) {
    stage("generate", *u, [&]() -> std::string {
      if (cached(u->packing_path)) return "cached";
      u->lattice = generate_lattice(u->spec);
      return "computed";
    });
    return u;
  });
  Node defect(g, tbb::flow::unlimited, [&](RealisationPtr u) {
    stage("defect", *u, [&]() -> std::string {
      if (cached(u->packing_path)) return "cached";
      u->defected = add_defects(u->lattice, u->spec);
      u->lattice = Packing{};
      return "computed";
    });
    return u;
  });
  Node relax(g, tbb::flow::unlimited, [&](RealisationPtr u) {
    stage("relax", *u, [&]() -> std::string {
      if (cached(u->packing_path)) {
        u->relaxed = io::read_packing_file(u->packing_path);
        return "cached";
      }
      u->relaxed = relax_packing(std::move(u->defected), u->spec, u->label);
      io::write_packing_file(u->packing_path, u->relaxed);
      return "computed";
    });
    return u;
  });
  Node perturb(g, tbb::flow::unlimited, [&](RealisationPtr u) {
    stage("perturb", *u, [&]() -> std::string {
      if (!w.respond) return "skipped";
      if (cached(u->response_path)) {
        u->response = io::read_response_summary(u->response_path);
        return "cached";
      }
      u->response = perturb_packing(u->relaxed, w.response, u->label);
      return "computed";
    });
    return u;
  });
  Node stress(g, tbb::flow::unlimited, [&](RealisationPtr u) {
    stage("stress", *u, [&]() -> std::string {
      if (!w.respond) return "skipped";
      if (u->outcome["perturb"] == "cached") return "cached";
      map_response(u->response, u->relaxed, w.response);
      io::write_response_file(u->response_path, u->response, w.response, u->relaxed, u->packing_path.string());
      for (ResponseRun& run : u->response.runs) {  // the ensemble needs the maps only
        run.displacement = {};
        run.stress = {};
      }
      return "computed";
    });
    return u;
  });
  Node fit(g, tbb::flow::unlimited, [&](RealisationPtr u) {
    stage("fit", *u, [&]() -> std::string {
      if (!w.respond) return "skipped";
      for (const ResponseRun& run : u->response.runs) {
        std::vector<CutFeatures> per_depth;
        for (const DepthMaps& d : run.depths) per_depth.push_back(cut_features(d.cut));
        u->features.push_back(std::move(per_depth));
      }
      return "computed";
    });
    return u;
  });
  // The join: realisations arrive in any order; they are kept in their planned order.
  std::size_t arrived = 0;
  tbb::flow::function_node<RealisationPtr> ensemble(g, tbb::flow::serial, [&](RealisationPtr) { ++arrived; });
  tbb::flow::make_edge(generate, defect);
  tbb::flow::make_edge(defect, relax);
  tbb::flow::make_edge(relax, perturb);
  tbb::flow::make_edge(perturb, stress);
  tbb::flow::make_edge(stress, fit);
  tbb::flow::make_edge(fit, ensemble);
  for (const RealisationPtr& u : units) generate.try_put(u);
  g.wait_for_all();
  progress.finish();
  if (arrived != units.size()) throw std::logic_error("run graph lost realisations");  // an invariant

  RunReport report;
  const auto t0 = std::chrono::steady_clock::now();
  report.results = summarise(w, units, o.out_dir);
  report.results.stage_seconds["ensemble"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const RealisationPtr& u : units) {
    report.failed += !u->failure.empty();
    for (const auto& [s, how] : u->outcome) ++report.outcomes[s][how];
  }
  report.interrupted = interrupt_requested;
  report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace gp
