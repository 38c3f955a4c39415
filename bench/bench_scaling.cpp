// Scaling and limits: the force kernel (compute_forces_only, FIRE's inner loop) and
// the Hessian product (HessianOperator::apply, CG's inner loop), time per evaluation against
// N = 4 n^3 for n = 8, 16, 32, 64 (2048 to 2^20 sites), on 1 and 2 threads; and the memory
// per particle of the packing, the neighbour list, the force scratch and the Hessian at 2^20
// sites, from the process RSS (/proc/self/status) before and after building each.
// The Hessian rows run on both storages (argument `free`: 0 stored bonds, 1 matrix-free, the
// bonds recomputed from the positions in each product; the same bits).
//
// The state: the FCC lattice at phi = 0.742 with every coordinate displaced by up to
// +-1e-4 d (seeded). The jitter is 100x smaller than bench_forces' so that every
// nearest-neighbour pair stays in contact (overlap 6.8e-4 d > the largest change of a bond
// length, 2 sqrt2 1e-4 d): the Hessian then has the
// 12 bonds per particle of a relaxed ordered packing (C2: z = 11.2..11.9), and the neighbour
// list the same 12 entries per particle as bench_forces (the second shell at 1.41 d lies
// beyond the 1.3 d cut-off). The force kernel is branch-free, so its cost does not depend on
// how many listed pairs touch.
//
//   bench_scaling --memory        memory table only (2^20 sites), then exit
//   bench_scaling [gbench flags]  memory table, then the benchmarks
//   bench_scaling --no-memory [gbench flags]   the benchmarks only
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>

#include "kernels/interaction/contacts.hpp"
#include "kernels/minimise/fire.hpp"
#include "kernels/interaction/forces.hpp"
#include "kernels/generation/generation.hpp"
#include "kernels/interaction/hessian.hpp"
#include "kernels/core/lanes.hpp"
#include "kernels/generation/lattice.hpp"
#include "kernels/core/random.hpp"

namespace {

gp::Packing jittered_fcc(int cells) {
  gp::Packing p = gp::make_fcc({cells, 0.742});
  gp::jitter_positions(p, 0.0001, 12345);
  return p;
}

// One cached state (the largest needs ~1 GB; keep only the current size).
struct State {
  int cells = 0;
  gp::Packing p;
  std::unique_ptr<gp::NeighbourList> nlist;
  std::unique_ptr<gp::HessianOperator> hessian[2];  // stored, matrix-free
};
gp::HessianStorage storage_of(std::int64_t free) {
  return free ? gp::HessianStorage::matrix_free : gp::HessianStorage::stored;
}
State& state_for(int cells) {
  static State s;
  if (s.cells != cells) {
    for (auto& h : s.hessian) h.reset();
    s.nlist.reset();
    s.p = jittered_fcc(cells);
    s.nlist = std::make_unique<gp::NeighbourList>(0.3);
    s.nlist->build(s.p);
    for (int free : {0, 1})
      s.hessian[free] = std::make_unique<gp::HessianOperator>(
          s.p, *s.nlist, gp::HookeanContact{1.0}, std::vector<bool>(s.p.size(), true), storage_of(free));
    s.cells = cells;
  }
  return s;
}

// The C2 state of the response (n = 16, 1000 sites removed, seed 1, FIRE to 1e-13), its
// contact list (skin 0.01) and the Hessian over the non-rattlers: rows of varying length and
// empty rattler rows, unlike the jittered lattice's 12 per row.
struct C2State {
  gp::Packing p;
  gp::NeighbourList nlist{0.01};
  std::vector<bool> active;
  std::unique_ptr<gp::HessianOperator> hessian[2];  // stored, matrix-free
};
const C2State& c2_state() {
  static const C2State s = [] {
    C2State c;
    c.p = gp::remove_sites(gp::make_fcc({16, 0.742}), 1000, 1, 0.742);
    gp::minimise_fire(c.p, gp::HookeanContact{1.0}, gp::FireParams{});
    c.nlist.build(c.p);
    c.active = gp::contact_network(c.p, c.nlist, gp::HookeanContact{1.0}).non_rattlers();
    for (int free : {0, 1})
      c.hessian[free] = std::make_unique<gp::HessianOperator>(c.p, c.nlist, gp::HookeanContact{1.0}, c.active,
                                                              storage_of(free));
    return c;
  }();
  return s;
}

double process_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Per-evaluation counters. Besides wall time (real_time) they give the CPU time of the whole
// process (all threads) per evaluation: on a shared, loaded machine the wall time of a
// 2-thread run mostly measures how often the scheduler gave us both cores, whereas
// process CPU / threads is what the evaluation costs on dedicated cores (an upper estimate
// of that wall time: it also counts TBB's spin-waiting and any load imbalance).
void common_counters(benchmark::State& state, std::size_t n, double entries, double cpu_seconds) {
  const double evals = static_cast<double>(state.iterations());
  const double threads = static_cast<double>(state.range(1));
  state.counters["process_cpu_us_per_eval"] = cpu_seconds / evals * 1e6;
  state.counters["dedicated_us_per_eval"] = cpu_seconds / evals / threads * 1e6;
  state.counters["dedicated_ns_per_entry"] = cpu_seconds / evals / threads / entries * 1e9;
  state.counters["N"] = static_cast<double>(n);
  state.counters["entries_per_particle"] = entries / static_cast<double>(n);
  state.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["ns_per_entry"] = benchmark::Counter(
      entries * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_ForcesOnly(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(1)));
  State& s = state_for(cells);
  std::vector<double> f(s.p.positions.size());
  const gp::HookeanContact contact{1.0};
  gp::compute_forces_only(s.p, *s.nlist, contact, f);
  const double c0 = process_cpu_seconds();
  for (auto _ : state) {
    double m = gp::compute_forces_only(s.p, *s.nlist, contact, f);
    benchmark::DoNotOptimize(m);
    benchmark::ClobberMemory();
  }
  common_counters(state, s.p.size(), static_cast<double>(s.nlist->pair_entries()), process_cpu_seconds() - c0);
}

// Products (apply, or CG's apply_and_dot) of h on a fixed random u until the state stops;
// returns the process CPU seconds they took.
double time_products(benchmark::State& state, const gp::HessianOperator& h, bool with_dot) {
  std::vector<double> u(h.dimension()), out(u.size());
  gp::Rng rng(7);
  for (double& x : u) x = gp::uniform_unit(rng) - 0.5;
  const double c0 = process_cpu_seconds();
  for (auto _ : state) {
    if (with_dot) {
      double curvature = h.apply_and_dot(u, out);
      benchmark::DoNotOptimize(curvature);
    } else {
      h.apply(u, out);
      benchmark::DoNotOptimize(out.data());
    }
    benchmark::ClobberMemory();
  }
  return process_cpu_seconds() - c0;
}

// Constructions of the Hessian (contacts, blocks, diagonal: once per linear solve) until the
// state stops; returns the process CPU seconds.
double time_builds(benchmark::State& state, const gp::Packing& p, const gp::NeighbourList& nlist,
                   const std::vector<bool>& active, gp::HessianStorage storage) {
  const double c0 = process_cpu_seconds();
  for (auto _ : state) {
    gp::HessianOperator h(p, nlist, gp::HookeanContact{1.0}, active, storage);
    benchmark::DoNotOptimize(h);
  }
  return process_cpu_seconds() - c0;
}

// Row entries = 2 x bonds.
double row_entries(const gp::HessianOperator& h) { return 2.0 * static_cast<double>(h.bonds()); }

// Arguments (cells, threads, free); the lattice state of that size.
void BM_HessianApply(benchmark::State& state) {
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(1)));
  State& s = state_for(static_cast<int>(state.range(0)));
  const gp::HessianOperator& h = *s.hessian[state.range(2)];
  common_counters(state, s.p.size(), row_entries(h), time_products(state, h, false));
}
void BM_HessianApplyAndDot(benchmark::State& state) {
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(1)));
  State& s = state_for(static_cast<int>(state.range(0)));
  const gp::HessianOperator& h = *s.hessian[state.range(2)];
  common_counters(state, s.p.size(), row_entries(h), time_products(state, h, true));
}
void BM_HessianBuild(benchmark::State& state) {
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(1)));
  State& s = state_for(static_cast<int>(state.range(0)));
  const double cpu =
      time_builds(state, s.p, *s.nlist, std::vector<bool>(s.p.size(), true), storage_of(state.range(2)));
  common_counters(state, s.p.size(), row_entries(*s.hessian[0]), cpu);
}

// The same on the C2 state; arguments (16, threads, free).
void BM_HessianApplyAndDotC2(benchmark::State& state) {
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(1)));
  const C2State& s = c2_state();
  const gp::HessianOperator& h = *s.hessian[state.range(2)];
  common_counters(state, s.p.size(), row_entries(h), time_products(state, h, true));
  state.counters["stored_per_entry"] = static_cast<double>(h.stored_entries()) / row_entries(h);
}
void BM_HessianBuildC2(benchmark::State& state) {
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(1)));
  const C2State& s = c2_state();
  common_counters(state, s.p.size(), row_entries(*s.hessian[0]),
                  time_builds(state, s.p, s.nlist, s.active, storage_of(state.range(2))));
}

// Arguments: cells outer (so the cached state is built once per size), threads inner; the
// Hessian rows also on both storages (free, innermost).
void force_args(benchmark::internal::Benchmark* b) {
  for (int cells : {8, 16, 32, 64})
    for (int threads : {1, 2}) b->Args({cells, threads});
  b->ArgNames({"cells", "threads"});
}
void hessian_args(benchmark::internal::Benchmark* b) {
  for (int cells : {8, 16, 32, 64})
    for (int threads : {1, 2})
      for (int free : {0, 1}) b->Args({cells, threads, free});
  b->ArgNames({"cells", "threads", "free"});
}
void c2_args(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int free : {0, 1}) b->Args({16, threads, free});
  b->ArgNames({"cells", "threads", "free"});
}

BENCHMARK(BM_ForcesOnly)->Apply(force_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_HessianApply)->Apply(hessian_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_HessianApplyAndDot)->Apply(hessian_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_HessianBuild)->Apply(hessian_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_HessianApplyAndDotC2)->Apply(c2_args)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_HessianBuildC2)->Apply(c2_args)->Unit(benchmark::kMicrosecond)->UseRealTime();

// ---- memory ----

long status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while (std::getline(in, line))
    if (line.compare(0, n, key) == 0) return std::stol(line.substr(n + 1));
  return -1;
}

void memory_report(int cells) {
  const long rss0 = status_kb("VmRSS:");
  gp::Packing p = jittered_fcc(cells);
  const long rss1 = status_kb("VmRSS:");
  gp::NeighbourList nlist(0.3);
  nlist.build(p);
  const long rss2 = status_kb("VmRSS:");
  std::vector<double> f(p.positions.size());
  gp::compute_forces_only(p, nlist, gp::HookeanContact{1.0}, f);
  const long rss25 = status_kb("VmRSS:");
  gp::HessianOperator h(p, nlist, gp::HookeanContact{1.0}, std::vector<bool>(p.size(), true),
                        gp::HessianStorage::stored);
  const long rss3 = status_kb("VmRSS:");
  const long hwm = status_kb("VmHWM:");
  const double n = static_cast<double>(p.size());
  const double entries = static_cast<double>(nlist.pair_entries()) / n;
  double slice_entries = 0;  // the sliced view's neighbours, padding included
  for (std::size_t s = 0; s < nlist.slices(); ++s) slice_entries += static_cast<double>(nlist.slice_neighbours(s).size());
  slice_entries /= n;
  const double bonds_per = 2.0 * static_cast<double>(h.bonds()) / n;
  auto per = [&](long kb) { return static_cast<double>(kb) * 1024.0 / n; };
  // Bytes the data structures hold by their declarations (kernels/*.hpp), for comparison.
  const double pack_model = 3 * 8 + 8;                                  // positions, diameters
  // offsets, indices, upper_begin, the sliced view's neighbours (padded) and per-slice rows
  // and offsets, reference positions, and the build's per-block rows kept for their capacity
  const double slice_width = static_cast<double>(gp::NeighbourList::slice_width);
  const double nlist_model = 4 + 4 * entries + 4 + 4 * slice_entries + (4 + 8) / slice_width + 3 * 8 + 4 * entries;
  const double force_model = 3 * 8;                                      // the force vector
  const double stored_per = static_cast<double>(h.stored_entries()) / n;  // row entries with the slices' padding
  // active bits, row lengths, slice offsets, partner + bond (m, b) per stored entry, diagonal
  const double hess_model = 1.0 / 8 + 4 + 8.0 / static_cast<double>(gp::lane_count) +
                            stored_per * (4 + sizeof(gp::Bond)) + sizeof(gp::Block3);
  std::printf("## Memory at N = %zu sites (cells = %d), from VmRSS\n\n", p.size(), cells);
  std::printf("list entries / particle %.2f (%.2f in the sliced view, with its padding), Hessian row entries / particle "
              "%.2f (stored, with the SELL padding: %.2f)\n\n",
              entries, slice_entries, bonds_per, stored_per);
  std::printf("| structure | RSS increase (MiB) | bytes / particle (measured) | bytes / particle (from the declarations) |\n");
  std::printf("|---|---|---|---|\n");
  std::printf("| packing (positions, diameters) | %.1f | %.1f | %.1f |\n", rss1 / 1024.0 - rss0 / 1024.0, per(rss1 - rss0), pack_model);
  std::printf("| neighbour list (skin 0.3) | %.1f | %.1f | %.1f |\n", (rss2 - rss1) / 1024.0, per(rss2 - rss1), nlist_model);
  std::printf("| forces | %.1f | %.1f | %.1f |\n", (rss25 - rss2) / 1024.0, per(rss25 - rss2), force_model);
  std::printf("| Hessian (SELL-C bonds) | %.1f | %.1f | %.1f |\n", (rss3 - rss25) / 1024.0, per(rss3 - rss25), hess_model);
  std::printf("| total | %.1f | %.1f | %.1f |\n", (rss3 - rss0) / 1024.0, per(rss3 - rss0), pack_model + nlist_model + force_model + hess_model);
  std::printf("\nprocess VmRSS before %.1f MiB, after %.1f MiB, peak VmHWM %.1f MiB (peak includes the "
              "cell list and the build temporaries)\n\n", rss0 / 1024.0, rss3 / 1024.0, hwm / 1024.0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  bool memory_only = false, memory = true;
  int kept = 1;  // argv without our flags, for Google Benchmark
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--memory") memory_only = true;
    else if (arg == "--no-memory") memory = false;
    else argv[kept++] = argv[a];
  }
  argc = kept;
  if (memory || memory_only) memory_report(64);
  if (memory_only) return 0;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
