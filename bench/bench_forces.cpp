// Force-kernel throughput: time per evaluation and pair interactions per second for
// N = 4 n^3, n = 8..32, on 1 and 2 threads; FIRE's inner-loop variant (forces and power sums,
// BM_ForcesAndPowers) and the neighbour-list build (BM_ListBuild, skin 0.3) on the same states. The packing is a relaxed-like state: the FCC
// lattice at phi = 0.742 with every site displaced by up to 0.02 d (seeded), so the list
// holds the realistic ~12 contacts per particle plus skin pairs.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "kernels/interaction/forces.hpp"
#include "kernels/generation/lattice.hpp"
#include "kernels/generation/generation.hpp"

namespace {

gp::Packing jittered_fcc(int cells) {
  gp::Packing p = gp::make_fcc({cells, 0.742});
  gp::jitter_positions(p, 0.01, 12345);
  return p;
}

void particle_counters(benchmark::State& state, std::size_t n) {
  state.counters["N"] = static_cast<double>(n);
  state.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Forces(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const auto threads = static_cast<std::size_t>(state.range(1));
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, threads);
  const gp::Packing p = jittered_fcc(cells);
  gp::NeighbourList nlist(0.3);
  nlist.build(p);
  std::vector<double> f(p.positions.size());
  const gp::HookeanContact contact{1.0};
  for (auto _ : state) {
    auto s = gp::compute_forces(p, nlist, contact, f);
    benchmark::DoNotOptimize(s);
  }
  const double pairs = static_cast<double>(nlist.pair_entries());
  particle_counters(state, p.size());
  state.counters["list_entries_per_particle"] = pairs / static_cast<double>(p.size());
  state.counters["pair_visits_per_s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ForcesAndPowers(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(1)));
  const gp::Packing p = jittered_fcc(cells);
  gp::NeighbourList nlist(0.3);
  nlist.build(p);
  std::vector<double> f(p.positions.size()), v(p.positions.size(), 1e-3);
  for (auto _ : state) {
    auto s = gp::compute_forces_and_powers(p, nlist, gp::HookeanContact{1.0}, f, v);
    benchmark::DoNotOptimize(s);
  }
  particle_counters(state, p.size());
}

void BM_ListBuild(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(1)));
  const gp::Packing p = jittered_fcc(cells);
  gp::NeighbourList nlist(0.3);  // one list rebuilt in place, as the minimiser's is
  for (auto _ : state) {
    nlist.build(p);
    benchmark::DoNotOptimize(nlist.pairs());
  }
  particle_counters(state, p.size());
}

void args(benchmark::internal::Benchmark* b, std::vector<std::int64_t> cells) {
  b->ArgsProduct({std::move(cells), {1, 2}})->ArgNames({"cells", "threads"})->Unit(benchmark::kMicrosecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_ForcesAndPowers)->Apply([](auto* b) { args(b, {16, 24}); });
BENCHMARK(BM_ListBuild)->Apply([](auto* b) { args(b, {16, 24}); });
BENCHMARK(BM_Forces)->Apply([](auto* b) { args(b, {8, 12, 16, 24, 32}); });

BENCHMARK_MAIN();
