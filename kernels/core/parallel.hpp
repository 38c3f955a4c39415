#pragma once
// The two loop shapes every kernel uses, over particle indices [0, n).
//
// Determinism: for_each_particle bodies write only to particle i's own slots, and
// reduce_particles uses tbb::parallel_deterministic_reduce with a fixed grain, whose split
// tree depends on n and the grain only, never on the thread count or scheduling. So every
// kernel gives bit-identical results for any number of threads. The thread count itself is
// set once per process (tbb::global_control in the CLI); kernels never create threads.
#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace gp {

// Particles per task: large enough that a task outweighs its scheduling cost (~1 us), small
// enough that 16384 particles give dozens of tasks for 2 threads to balance.
inline constexpr std::size_t particle_grain = 256;

template <class Body>  // body(std::size_t i)
void for_each_particle(std::size_t n, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, particle_grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                    });
}

// For coarse items that each outweigh a task (blocks of particle_grain particles, say):
// body(b) for b in [0, blocks), split down to single items.
template <class Body>  // body(std::size_t b)
void for_each_block(std::size_t blocks, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t b = r.begin(); b != r.end(); ++b) body(b);
                    });
}

// Accumulates acc(begin, end, T&) over fixed-order chunks [begin, end) of [0, n), then joins
// chunks with join(T&, const T&) in a fixed tree. T must be copyable; `identity` is the
// neutral element. The chunks and the tree depend on n and particle_grain only.
template <class T, class AccumulateRange, class Join>
T reduce_particle_ranges(std::size_t n, const T& identity, const AccumulateRange& acc, const Join& join) {
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, n, particle_grain), identity,
      [&](const tbb::blocked_range<std::size_t>& r, T partial) {
        acc(r.begin(), r.end(), partial);
        return partial;
      },
      [&](T a, const T& b) {
        join(a, b);
        return a;
      });
}

// The same chunks and tree, with acc(i, T&) per particle in index order.
template <class T, class Accumulate, class Join>
T reduce_particles(std::size_t n, const T& identity, const Accumulate& acc, const Join& join) {
  return reduce_particle_ranges(
      n, identity,
      [&](std::size_t begin, std::size_t end, T& partial) {
        for (std::size_t i = begin; i != end; ++i) acc(i, partial);
      },
      join);
}

}  // namespace gp
