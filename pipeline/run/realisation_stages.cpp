#include "run/realisation_stages.hpp"

#include <stdexcept>
#include <utility>

#include "io/import_workflow_packing.hpp"
#include "io/packing_file.hpp"
#include "io/response_file.hpp"
#include "kernels/core/format.hpp"
#include "kernels/generation/random_packing.hpp"
#include "stages/fit_stage.hpp"

namespace gp {
namespace {

// Readers of the two cache entries: each checks that the file was stored under the key it was
// looked up by (require_same_key), so a file of other parameters is computed again.
void read_packing(Realisation& u, const std::filesystem::path& f) {
  RelaxedPacking rp = io::read_packing_file(f);
  require_same_key(f, packing_key(rp.spec), u.packing_key);
  u.relaxed = std::move(rp);
}

void read_response(Realisation& u, const std::filesystem::path& f) {
  Workflow stored;
  ResponseResult r = io::read_response_summary(f, &stored);
  require_same_key(f, response_key(packing_key(stored.packing), stored.response), u.response_key);
  u.response = std::move(r);
}

using Reader = void (*)(Realisation&, const std::filesystem::path&);

// A random packing below isostaticity is no result: the realisation stops there as unjammed
// (the packing stays in the cache, so a rerun says the same at once) and the rest of the
// ensemble goes on. FCC packings are rigid crystals whatever their rattlers.
Outcome unless_unjammed(const Realisation& u, Outcome how) {
  const ContactStats& st = u.relaxed.stats;
  if (u.spec.random() && !is_jammed(st))
    throw std::runtime_error("unjammed (not a result): z_nr = " + format_number(st.z_nr) + " with " +
                             std::to_string(st.rattlers) + " of " + std::to_string(st.particles) +
                             " particles rattlers, pressure " + format_number(st.pressure) +
                             " k/d (jammed: z_nr >= 6 and at most half rattlers; docs/jamming.md)");
  return how;
}

bool load(StageCache& cache, Realisation& u, Entry e, Reader read) {
  return cache.load(entry_path(u, e), [&](const std::filesystem::path& f) { read(u, f); });
}

// Before a stage computes a cache entry: holds the entry's lock (taking it, unless a deferred
// realisation comes back holding it), then looks for the file once more, since another process
// may have stored it meanwhile. `deferred` if another process holds the lock, `cached` if the
// entry can be read now, nullopt if it is to be computed.
std::optional<Outcome> claim_entry(StageCache& cache, Realisation& u, const std::string& stage, Entry e, Reader read) {
  std::optional<io::FileLock>& lock = entry_lock(u, e);
  if (!lock) {
    StageCache::Claim claim = cache.claim(entry_path(u, e));
    if (claim.busy) {
      u.deferred = stage;
      return Outcome::deferred;
    }
    lock = std::move(claim.lock);
  }
  if (!load(cache, u, e, read)) return std::nullopt;
  lock.reset();
  return Outcome::cached;
}

}  // namespace

const std::filesystem::path& entry_path(const Realisation& u, Entry e) {
  if (e == Entry::none) throw std::logic_error("entry_path: no entry");
  return e == Entry::packing ? u.packing_path : u.response_path;
}

std::optional<io::FileLock>& entry_lock(Realisation& u, Entry e) {
  if (e == Entry::none) throw std::logic_error("entry_lock: no entry");
  return e == Entry::packing ? u.packing_lock : u.response_lock;
}

std::vector<Stage> realisation_stages(const Workflow& w, const ResponseSpec& response) {
  std::vector<Stage> stages;
  stages.push_back({"generate", Entry::none, [&w](Realisation& u, StageCache& cache) {
                      if (load(cache, u, Entry::packing, read_packing)) {
                        u.packing_loaded = true;
                        return Outcome::cached;
                      }
                      if (!w.packing_file.empty()) {  // packing.file: the file's particles, then relax
                        u.defected = io::read_workflow_particles(w.packing_file, u.spec.seed);
                        return Outcome::computed;
                      }
                      u.lattice = generate_lattice(u.spec);
                      return Outcome::computed;
                    }});
  stages.push_back({"defect", Entry::none, [&w](Realisation& u, StageCache&) {
                      if (u.packing_loaded) return Outcome::cached;
                      if (!w.packing_file.empty()) return Outcome::skipped;
                      u.defected = add_defects(u.lattice, u.spec);
                      u.lattice = Packing{};
                      return Outcome::computed;
                    }});
  stages.push_back({"relax", Entry::packing, [](Realisation& u, StageCache& cache) {
                      if (u.packing_loaded) return unless_unjammed(u, Outcome::cached);
                      const std::optional<Outcome> claimed =
                          claim_entry(cache, u, "relax", Entry::packing, read_packing);
                      if (claimed == Outcome::cached) u.defected = Packing{};
                      if (claimed == Outcome::cached) return unless_unjammed(u, *claimed);
                      if (claimed) return *claimed;
                      u.relaxed = relax_packing(std::move(u.defected), u.spec, u.label);
                      cache.store([&] { io::write_packing_file(u.packing_path, u.relaxed); });
                      u.packing_lock.reset();
                      return unless_unjammed(u, Outcome::computed);
                    }});
  stages.push_back({"perturb", Entry::response, [&w, &response](Realisation& u, StageCache& cache) {
                      if (!w.respond) return Outcome::skipped;
                      if (load(cache, u, Entry::response, read_response)) {
                        u.response_lock.reset();
                        return Outcome::cached;
                      }
                      const std::optional<Outcome> claimed =
                          claim_entry(cache, u, "perturb", Entry::response, read_response);
                      if (claimed) return *claimed;
                      u.response = perturb_packing(u.relaxed, response, u.label);
                      return Outcome::computed;
                    }});
  stages.push_back({"stress", Entry::none, [&w, &response](Realisation& u, StageCache& cache) {
                      if (!w.respond) return Outcome::skipped;
                      if (u.outcome.at("perturb") == Outcome::cached) return Outcome::cached;
                      map_response(u.response, u.relaxed, response);
                      cache.store([&] {
                        // Beside it in the cache: the name is the path relative to the file's folder.
                        io::write_response_file(u.response_path, u.response, response, u.relaxed,
                                                u.packing_path.filename().string());
                      });
                      u.response_lock.reset();
                      for (ResponseRun& run : u.response.runs) {  // the ensemble needs the maps only
                        run.displacement = {};
                        run.stress = {};
                      }
                      return Outcome::computed;
                    }});
  stages.push_back({"fit", Entry::none, [&w](Realisation& u, StageCache&) {
                      if (!w.respond) return Outcome::skipped;
                      u.features = fit_response(u.response, w.analysis.baseline);
                      return Outcome::computed;
                    }});
  return stages;
}

}  // namespace gp
