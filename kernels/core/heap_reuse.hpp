#pragma once
// Process-wide allocation policy: keep freed memory for reuse instead of returning it to the
// operating system.
//
// Why: glibc serves large blocks (the 0.4 MB vectors of a 15k-particle solve, the 6 MB
// Hessian) by mmap, or from the top of its heap, and gives them back on free (munmap, or a
// trim of the heap top), so the next stage or realisation that allocates the same sizes takes
// a page fault for every 4 KB again. Measured on the 2-core VM: a fault costs ~10 us, and the
// linear response of C2 spent 7 ms of its 25-30 ms faulting in its CG vectors on about half of
// the calls (docs/response-benchmarks.md). With large blocks taken from the heap and the heap
// never trimmed, repeated calls reuse the same pages. The price: the process keeps its peak
// heap until it exits, which for a batch tool is the working set anyway.
//
// Call once, first thing in main(); it changes no result, only where memory comes from.
namespace gp {

void retain_freed_memory();

}  // namespace gp
