#include "run/run_workflow.hpp"

#include <tbb/flow_graph.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <utility>

#include <memory>

#include "io/stale_temporaries.hpp"
#include "run/interrupt.hpp"
#include "run/progress.hpp"
#include "run/rank_records.hpp"
#include "run/ranks.hpp"
#include "run/realisation_stages.hpp"
#include "run/stage_cache.hpp"
#include "stages/ensemble_stage.hpp"

namespace gp {
namespace {

// Every realisation in (config, index) order. Two configurations with the same M give their
// realisations the same seeds, so the same packings and responses: each later one is marked
// `same_as` the first and takes its results instead of computing them again.
std::vector<RealisationPtr> plan(const Workflow& w, const RunOptions& o) {
  std::vector<RealisationPtr> out;
  std::map<std::string, RealisationPtr> first_with_key;
  for (std::size_t c = 0; c < w.configs.size(); ++c)
    for (std::size_t r = 0; r < w.realisations; ++r) {
      auto u = std::make_shared<Realisation>();
      u->config = c;
      u->index = r;
      u->spec = w.packing;
      if (w.packing_file.empty()) {  // packing.file: the spec of the file (io/import_workflow_packing.hpp)
        u->spec.remove = w.configs[c].removed;
        u->spec.seed = realisation_seed(w.seed, w.configs[c].removed, r);
      }
      u->spec.fire.cancel = &interrupt_flag();
      u->label = w.configs[c].name + ", realisation " + std::to_string(r);
      u->packing_key = packing_key(u->spec);
      u->packing_path = o.cache_dir / ("packing-" + u->packing_key.hash + ".h5");
      if (w.respond) {
        u->response_key = response_key(u->packing_key, w.response);
        u->response_path = o.cache_dir / ("response-" + u->response_key.hash + ".h5");
      }
      const auto [first, fresh] = first_with_key.emplace(u->packing_key.text, u);
      if (!fresh) u->same_as = first->second;
      out.push_back(std::move(u));
    }
  return out;
}

// A copy takes its first's results; what the first computed counts as reused here.
void take_results(Realisation& u) {
  const Realisation& first = *u.same_as;
  u.relaxed = first.relaxed;
  u.response = first.response;
  u.features = first.features;
  u.seconds = first.seconds;
  u.rank = first.rank;
  for (const auto& [stage, how] : first.outcome) u.outcome[stage] = how == Outcome::computed ? Outcome::cached : how;
  if (!first.failure.empty()) u.failure = "as " + first.label + " (the same parameters): " + first.failure;
}

class StageRunner {
 public:
  StageRunner(StageCache& cache, Progress& progress) : cache_(&cache), progress_(&progress) {}
  void report_to(Progress& progress) { progress_ = &progress; }

  // Runs the stage unless the realisation already failed, was deferred, or the run was
  // interrupted; records time and outcome (not `deferred`: the stage runs again later); turns
  // an exception into a failure and an interruption into `skipped`, releasing the
  // realisation's cache locks.
  void operator()(const Stage& stage, Realisation& u) {
    if (!u.deferred.empty()) return;
    Outcome how = Outcome::skipped;
    const auto t0 = std::chrono::steady_clock::now();
    const std::string interrupted = stage.name + " (" + u.label + "): interrupted";
    if (!u.failure.empty()) {
      how = Outcome::skipped;
    } else if (interrupt_requested()) {
      u.failure = interrupted;
    } else {
      try {
        how = stage.run(u, *cache_);
      } catch (const Cancelled&) {
        how = Outcome::skipped;
        u.failure = interrupted;
      } catch (const std::exception& e) {
        how = Outcome::failed;
        u.failure = std::string(e.what()).find(u.label) != std::string::npos
                        ? stage.name + ": " + e.what()
                        : stage.name + " (" + u.label + "): " + e.what();
        progress_->message("greenpack: failed: " + u.failure);
      }
    }
    if (how == Outcome::deferred) return;
    if (!u.failure.empty()) {  // nothing of it will be stored
      u.packing_lock.reset();
      u.response_lock.reset();
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    u.seconds[stage.name] += s;
    u.outcome[stage.name] = how;
    progress_->done(stage.name, u.label, std::string(to_string(how)), s);
  }

 private:
  StageCache* cache_;
  Progress* progress_;
};

}  // namespace

RunReport run_workflow(const Workflow& w, const RunOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) throw io::WriteError(o.out_dir.string() + ": cannot create the output folder: " + ec.message());
  std::vector<RealisationPtr> units = plan(w, o);
  std::vector<RealisationPtr> firsts;
  for (const RealisationPtr& u : units)
    if (!u->same_as) firsts.push_back(u);
  // Dealt round-robin in (config, index) order (run/ranks.hpp); a copy (same_as) goes with its first.
  const RankJob job = join_job();
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < firsts.size(); ++i) {
    firsts[i]->rank = static_cast<int>(i % static_cast<std::size_t>(job.size));
    if (firsts[i]->rank == job.rank) mine.push_back(i);
  }
  // The solvers of every stage stop within an iteration of an interrupt (run/interrupt.hpp).
  ResponseSpec response = w.response;
  response.fire.cancel = &interrupt_flag();
  response.cg.cancel = &interrupt_flag();
  const std::vector<Stage> stages = realisation_stages(w, response);
  std::vector<std::string> stage_names;
  for (const Stage& s : stages) stage_names.push_back(s.name);
  Progress progress(stage_names, mine.size(), o.quiet, job.size > 1 ? "rank " + std::to_string(job.rank) + ": " : "");
  StageCache cache(o.cache_dir, [&](const std::string& line) { progress.message(line); });
  // A temporary's pid names a process on the writer's node only: with ranks on other nodes
  // sharing the cache, a live writer's file could look stale, so a multi-rank job leaves them.
  const std::size_t stale = job.size > 1 ? 0 : io::remove_stale_temporaries(o.cache_dir, false);
  if (stale && !o.quiet)
    progress.message("greenpack: removed " + std::to_string(stale) + " temporary files of ended runs from " +
                     o.cache_dir.string());
  StageRunner runner(cache, progress);

  // One node per stage, each feeding the next, in the list's order; then the join.
  using Node = tbb::flow::function_node<RealisationPtr, RealisationPtr>;
  tbb::flow::graph g;
  std::vector<std::unique_ptr<Node>> nodes;
  for (const Stage& stage : stages) {
    nodes.push_back(std::make_unique<Node>(g, tbb::flow::unlimited, [&runner, &stage](RealisationPtr u) {
      runner(stage, *u);
      return u;
    }));
    if (nodes.size() > 1) tbb::flow::make_edge(*nodes[nodes.size() - 2], *nodes.back());
  }
  // The join: realisations arrive in any order; the ensemble stage puts them in planned order.
  std::size_t arrived = 0;
  tbb::flow::function_node<RealisationPtr> join(g, tbb::flow::serial, [&](RealisationPtr u) {
    if (u->deferred.empty()) ++arrived;
  });
  tbb::flow::make_edge(*nodes.back(), join);
  auto stage_index = [&](const std::string& name) {
    for (std::size_t i = 0; i < stages.size(); ++i)
      if (stages[i].name == name) return i;
    throw std::logic_error("run graph: no stage '" + name + "'");  // an invariant
  };
  // Runs `batch` through the graph. Then realisations whose entry another process was
  // computing, one at a time, each resumed once it holds the entry's lock. This waits with no
  // lock held (every other realisation has finished), so two runs can never wait for each other.
  std::size_t sent = 0;
  auto run_batch = [&](const std::vector<RealisationPtr>& batch) {
    sent += batch.size();
    for (const RealisationPtr& u : batch) nodes.front()->try_put(u);
    g.wait_for_all();
    while (true) {
      const auto next =
          std::find_if(batch.begin(), batch.end(), [](const RealisationPtr& u) { return !u->deferred.empty(); });
      if (next == batch.end()) break;
      const RealisationPtr u = *next;
      const std::size_t at = stage_index(std::exchange(u->deferred, {}));
      const Entry entry = stages[at].claims;
      const std::filesystem::path& file = entry_path(*u, entry);
      try {
        entry_lock(*u, entry) = cache.wait_for(file, &interrupt_flag(), [&] {
          progress.message("greenpack: waiting for another greenpack run that is computing " + file.string());
        });
      } catch (const Cancelled&) {
        // the stage sees the interrupt and records it
      }
      nodes[at]->try_put(u);
      g.wait_for_all();
    }
  };
  std::vector<RealisationPtr> my_share;
  for (std::size_t i : mine) my_share.push_back(firsts[i]);
  run_batch(my_share);
  progress.finish();
  RunReport report;
  report.ranks = job.size;
  if (job.size > 1) {
    if (job.rank != 0) {  // rank 0 summarises; this rank's results are in the cache
      send_to_root(rank_records(firsts, mine, interrupt_requested()));
      mark_records_exchanged();
      report.interrupted = interrupt_requested();
      report.summarised_elsewhere = true;
      return report;
    }
    bool interrupted = false;
    for (int from = 1; from < job.size; ++from) interrupted |= apply_rank_records(receive_from(from), from, firsts);
    mark_records_exchanged();
    if (interrupted || interrupt_requested()) {
      report.interrupted = true;
      return report;
    }
    // The other ranks' results, from the cache as a rerun reads them; their own outcomes and
    // timings are kept. A failed one is not read (nothing of it was stored).
    std::vector<RealisationPtr> theirs;
    for (const RealisationPtr& u : firsts)
      if (u->rank != 0 && u->failure.empty()) theirs.push_back(u);
    std::map<const Realisation*, std::pair<decltype(Realisation::outcome), decltype(Realisation::seconds)>> told;
    for (const RealisationPtr& u : theirs) told[u.get()] = {std::exchange(u->outcome, {}), std::exchange(u->seconds, {})};
    if (!o.quiet)
      progress.message("greenpack: reading the " + std::to_string(theirs.size()) + " realisations of " +
                       (job.size == 2 ? std::string("rank 1") : "ranks 1-" + std::to_string(job.size - 1)) +
                       " from " + o.cache_dir.string());
    Progress reading(stage_names, theirs.size(), true);
    runner.report_to(reading);
    run_batch(theirs);
    reading.finish();
    for (const RealisationPtr& u : theirs) {
      const auto& [outcome, seconds] = told.at(u.get());
      u->outcome = outcome;
      u->seconds = seconds;
    }
  }
  if (arrived != sent) throw std::logic_error("run graph lost realisations");  // an invariant
  for (const RealisationPtr& u : units)
    if (u->same_as) take_results(*u);

  const auto t0 = std::chrono::steady_clock::now();
  report.results = summarise(w, units, o.out_dir);  // the ensemble stage
  report.results.cache_dir = std::filesystem::absolute(o.cache_dir).lexically_normal().string();
  report.results.stage_seconds["ensemble"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.realisation_ranks.resize(w.configs.size());
  for (const RealisationPtr& u : units) {
    report.realisation_ranks[u->config].push_back(u->rank);
    report.failed += !u->failure.empty();
    for (const auto& [s, how] : u->outcome) ++report.outcomes[s][std::string(to_string(how))];
  }
  report.interrupted = interrupt_requested();
  report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace gp
