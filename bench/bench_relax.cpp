// Relaxation benchmarks: wall time of the protocol's relax stage, FIRE 2.0 from the
// unrelaxed start (generate_lattice + add_defects) to max_i |F_i| < 1e-13 k d, for C2 (remove
// 1000 of the n = 16 FCC, N' = 15384) and C12 (remove 6000, N' = 10384), seed 1, on 1 and 2
// threads, with FIRE alone (the default, lbfgs 0) or L-BFGS from the start (lbfgs 1,
// FireParams::lbfgs_below = inf). Counters: FIRE and L-BFGS steps, force evaluations,
// neighbour builds, the final residual and z.
// A relax takes seconds, so each case runs once per repetition (Iterations(1)); run with
// --benchmark_repetitions=3 for medians. Also the force kernels alone (forces only, as the
// minimiser's inner loop calls it, and with energy and virial) on the same start states.
// See docs/benchmarks.md.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <limits>
#include <string>
#include <vector>

#include "kernels/interaction/contacts.hpp"
#include "kernels/minimise/fire.hpp"
#include "kernels/interaction/forces.hpp"
#include "kernels/core/heap_reuse.hpp"
#include "stages/packing_stages.hpp"

namespace {

gp::PackingSpec spec_for(std::size_t remove) {
  gp::PackingSpec spec;  // cells 16, phi 0.742, k 1, f_tol 1e-13, FIRE defaults
  spec.remove = remove;
  spec.seed = 1;
  return spec;
}

void BM_Relax(benchmark::State& state) {
  gp::PackingSpec spec = spec_for(static_cast<std::size_t>(state.range(0)));
  const auto threads = static_cast<std::size_t>(state.range(1));
  if (state.range(2)) spec.fire.lbfgs_below = std::numeric_limits<double>::infinity();
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, threads);
  const gp::Packing start = gp::add_defects(gp::generate_lattice(spec), spec);
  const gp::HookeanContact contact{spec.k};
  gp::FireResult result;
  gp::Packing relaxed;
  for (auto _ : state) {
    state.PauseTiming();
    gp::Packing p = start;
    state.ResumeTiming();
    result = gp::minimise_fire(p, contact, spec.fire);
    state.PauseTiming();
    relaxed = std::move(p);
    state.ResumeTiming();
  }
  if (!result.converged()) {
    state.SkipWithError(result.describe(spec.fire).c_str());
    return;
  }
  gp::NeighbourList nlist(spec.fire.skin);
  nlist.build(relaxed);
  const gp::ContactStats stats = gp::contact_statistics(relaxed, nlist, contact);
  const double n = static_cast<double>(relaxed.size());
  // The force pass's work at the relaxed state: list entries (each pair twice) and the sliced
  // view's stored entries, padding included, per particle.
  std::size_t stored = 0;
  for (std::size_t s = 0; s < nlist.slices(); ++s) stored += nlist.slice_rows(s) * gp::NeighbourList::slice_width;
  state.counters["relaxed_list_entries_per_particle"] = static_cast<double>(nlist.pair_entries()) / n;
  state.counters["relaxed_view_slots_per_particle"] = static_cast<double>(stored) / n;
  state.counters["N"] = n;
  state.counters["iterations"] = static_cast<double>(result.iterations);
  state.counters["lbfgs_steps"] = static_cast<double>(result.lbfgs.steps);
  state.counters["force_evals"] = static_cast<double>(result.force_evals);
  state.counters["nlist_builds"] = static_cast<double>(result.neighbour_builds);
  state.counters["max_force"] = result.final.max_force;
  state.counters["z"] = stats.z;
  state.counters["z_nr"] = stats.z_nr;
  // Cost of one step per particle (force evaluation, neighbour-list check and rebuilds, the
  // reductions and the update; L-BFGS's two vector passes): the number to compare across codes and N.
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      n * static_cast<double>(result.force_evals) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The force kernels on the unrelaxed start (the first evaluation of the relax).
template <bool ForcesOnly>
void BM_StartForces(benchmark::State& state) {
  const gp::PackingSpec spec = spec_for(static_cast<std::size_t>(state.range(0)));
  const auto threads = static_cast<std::size_t>(state.range(1));
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, threads);
  const gp::Packing p = gp::add_defects(gp::generate_lattice(spec), spec);
  gp::NeighbourList nlist(spec.fire.skin);
  nlist.build(p);
  std::vector<double> f(p.positions.size());
  const gp::HookeanContact contact{spec.k};
  for (auto _ : state) {
    if constexpr (ForcesOnly) {
      double m = gp::compute_forces_only(p, nlist, contact, f);
      benchmark::DoNotOptimize(m);
    } else {
      auto s = gp::compute_forces(p, nlist, contact, f);
      benchmark::DoNotOptimize(s);
    }
    benchmark::ClobberMemory();
  }
  const double pairs = static_cast<double>(nlist.pair_entries());
  state.counters["N"] = static_cast<double>(p.size());
  state.counters["list_entries_per_particle"] = pairs / static_cast<double>(p.size());
  state.counters["pair_visits_per_s"] =
      benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(p.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_StartForcesOnly(benchmark::State& state) { BM_StartForces<true>(state); }
void BM_StartForcesFull(benchmark::State& state) { BM_StartForces<false>(state); }

}  // namespace

// remove = 1000 is C2, remove = 6000 is C12.
BENCHMARK(BM_Relax)
    ->ArgsProduct({{1000, 6000}, {1, 2}, {0, 1}})
    ->ArgNames({"remove", "threads", "lbfgs"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_StartForcesOnly)
    ->ArgsProduct({{1000, 6000}, {1, 2}})
    ->ArgNames({"remove", "threads"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

BENCHMARK(BM_StartForcesFull)
    ->ArgsProduct({{1000, 6000}, {1, 2}})
    ->ArgNames({"remove", "threads"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

int main(int argc, char** argv) {
  gp::retain_freed_memory();  // as the greenpack command does
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
